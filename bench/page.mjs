// Page benchmark, in headless Chromium (WebGL2 through SwiftShader, i.e. on the CPU: a real GPU
// is much faster): first labels after Segment on a freshly opened 56k-face frame, a re-segment,
// labelling that frame from a one-frame template library (spectrum included), a catalogue of
// three frames labelled from it, and orbit +
// redraw on a frame of about 100k faces. Run after bench/segment.mjs (its frames and seeds).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { openPage, root, statusWaiter } from '../tests/e2e/harness.mjs';

const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const generated = (resolution) => {
  const mesh = path.join(out, `frame-${resolution}.glb`);
  if (!fs.existsSync(mesh)) spawnSync(lunette, ['generate', '--resolution', String(resolution), '--out', mesh, '--labels-out', path.join(out, `frame-${resolution}.seg`)], { stdio: 'inherit' });
  return mesh;
};
/** A seeds file for the frame at `resolution`: 10 faces of each true label. */
function seedsOf(resolution) {
  const truth = fs.readFileSync(path.join(out, `frame-${resolution}.seg`), 'utf8').trim().split('\n').map(Number);
  const seeds = [0, 1, 2].flatMap((label) => {
    const faces = truth.flatMap((l, f) => (l === label ? [f] : []));
    return Array.from({ length: 10 }, (_, k) => ({ face: faces[Math.floor((k * faces.length) / 10)], label }));
  });
  return { name: 'seeds.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ labels: ['tenon', 'circle', 'bridge'], seeds })) };
}

const browser = await openPage();
const { page } = browser;
/** Waits for the status to say `text`; fails with the page's alert if it says something else. */
const status = statusWaiter(page);
/** Seconds from `action` until `done`, as seen from here. */
async function seconds(action, done) {
  const start = Date.now();
  await action();
  await done();
  return (Date.now() - start) / 1000;
}
/** As `seconds`, but as the page measured it: from the click to the labels (no polling). */
async function pageSeconds(action, done) {
  await seconds(action, done);
  return page.evaluate(() => window.lunette.lastSeconds());
}
const open = (mesh) => seconds(() => page.locator('#file').setInputFiles(mesh), () => status(`Opened ${path.basename(mesh)}`));
const loadSeeds = async (resolution) => { await page.locator('#seeds-file').setInputFiles(seedsOf(resolution)); await status('Loaded 30 seeds'); };
const segment = () => pageSeconds(() => page.getByRole('button', { name: 'Segment' }).click(), () => status('Segmented'));
try {
  await status('Sample frame loaded', 60000);
  // The template: a resolution-150 frame seeded and segmented, saved to the library.
  await open(generated(150));
  await loadSeeds(150);
  await segment();
  const saveSeconds = await seconds(() => page.getByRole('button', { name: 'Save as template' }).click(), () => status('as a template ('));
  const target = generated(260);
  const openSeconds = await open(target);
  const faces = await page.locator('[data-stat="faces"]').textContent();
  await loadSeeds(260);
  const firstSeconds = await segment();
  const againSeconds = await segment();
  const transferSeconds = await pageSeconds(() => page.getByRole('button', { name: 'Label from templates' }).click(), () => status('Labelled from the template'));
  await loadSeeds(260);
  const correctedSeconds = await segment();
  // A second frame labelled from the same library, its spectrum done (staff check one frame, then the next).
  const againTransferSeconds = await pageSeconds(() => page.getByRole('button', { name: 'Label from templates' }).click(), () => status('Labelled from the template'));
  // A catalogue: three frames opened at once, labelled from the same template.
  const catalogue = [170, 200, 230].map(generated);
  await seconds(() => page.locator('#file').setInputFiles(catalogue), () => status('Opened 3 frames'));
  const catalogueSeconds = await seconds(() => page.getByRole('button', { name: 'Label all from templates' }).click(), () => status('Labelled 3 of 3 frames'));
  await open(generated(380));
  const bigFaces = await page.locator('[data-stat="faces"]').textContent();
  await page.evaluate(() => window.lunette.benchFrames(5));
  const ms = await page.evaluate(() => window.lunette.benchFrames(30));
  const lines = [
    '',
    'Page (headless Chromium, SwiftShader WebGL2 on the CPU):',
    '',
    '| step | seconds |',
    '|---|---:|',
    `| open the ${faces}-face frame | ${openSeconds.toFixed(2)} |`,
    `| first Segment after open (10 seeds a part) | ${firstSeconds.toFixed(2)} |`,
    `| Segment again | ${againSeconds.toFixed(2)} |`,
    `| save a 150-resolution frame as template (waits for its spectrum) | ${saveSeconds.toFixed(2)} |`,
    `| label the ${faces}-face frame from that template, right after the re-segment | ${transferSeconds.toFixed(2)} |`,
    `| Segment with 30 seeds and the carried ones | ${correctedSeconds.toFixed(2)} |`,
    `| label from the template again, the frame's spectrum done | ${againTransferSeconds.toFixed(2)} |`,
    `| open three frames (resolution 170, 200, 230) at once, then "Label all from templates" | ${catalogueSeconds.toFixed(2)} |`,
    '',
    `Orbit + redraw of the ${bigFaces}-face frame: ${ms.toFixed(1)} ms per frame (${(1000 / ms).toFixed(1)} frames/s).`,
  ];
  fs.appendFileSync(path.join(out, 'segment.md'), lines.join('\n') + '\n');
  console.log(lines.join('\n'));
} finally {
  await browser.close();
}
