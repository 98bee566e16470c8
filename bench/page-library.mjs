// Page benchmark of a shop's library: twelve templates (the ten PSB frames, their front/temple
// truth renumbered as the real frames' temple 0 / front 1, and two real frames) imported from
// one library file, then "Label from templates" on the third real frame, in headless Chromium:
// the first time (templates prepared in the workers) and again; then on the next frame opened
// (the workers keep the templates prepared), again on three workers and on one (the page
// carries a library on one worker per core, up to four), the labels compared (accuracy is
// `lunette eval-transfer`'s).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { openPage, root, shared, statusWaiter } from '../tests/e2e/harness.mjs';
import { REAL, psbTemplates, realFrame } from './library-frames.mjs';

const out = path.join(root, 'bench/out/page-library');
const lunette = path.join(root, 'target/release/lunette');
const TARGET = 'plastic-sunglasses';

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const templates = [...psbTemplates(shared, out), ...REAL.filter((n) => n !== TARGET).map((n) => realFrame(shared, n))];
const args = templates.flatMap((t) => ['--mesh', t.mesh, '--labels', t.labels]);
const library = path.join(out, 'library.zip');
const made = spawnSync(lunette, ['train', ...args, '--names', 'temple,front,lens,nose pad,hardware', '--out', library], { encoding: 'utf8' });
if (made.status !== 0) throw new Error(`lunette train failed:\n${made.stderr}`);

const browser = await openPage();
const { page } = browser;
/** Waits for the status to say `text`; fails with the page's alert if it says something else. */
const status = statusWaiter(page);
/** "Label from templates" once: the page's own seconds from the click to the labels, and the labels. */
async function label() {
  const before = await page.evaluate(() => window.lunette.lastSeconds());
  await page.getByRole('button', { name: 'Label from templates' }).click();
  await page.waitForFunction((b) => window.lunette.lastSeconds() !== b, before, { timeout: 600000 });
  await status('Labelled from 12 templates');
  return page.evaluate(() => ({ seconds: window.lunette.lastSeconds(), workers: window.lunette.transferWorkers(), labels: window.lunette.seg() }));
}
try {
  await status('Sample frame loaded', 60000);
  const start = Date.now();
  await page.locator('#library-file').setInputFiles(library);
  await status('Imported 12 templates');
  const importSeconds = (Date.now() - start) / 1000;
  const dir = path.join(shared, `real-frames/${TARGET}`);
  await page.locator('#file').setInputFiles(['scene.gltf', 'scene.bin'].map((f) => path.join(dir, f)));
  await status(`Opened scene.gltf`);
  const faces = await page.locator('[data-stat="input_faces"]').textContent();
  const first = await label();
  const again = await label();
  // The next frame of the day, opened after this one: the workers still hold the templates.
  const next = path.join(out, 'aviator.glb');
  spawnSync(lunette, ['generate', '--pieces', 'aviator', '--out', next, '--labels-out', path.join(out, 'aviator.seg')], { stdio: 'inherit' });
  await page.locator('#file').setInputFiles(next);
  await status('Opened aviator.glb');
  const nextFaces = await page.locator('[data-stat="input_faces"]').textContent();
  const nextFrame = await label();
  await page.evaluate(() => window.lunette.shareTransfer(3));
  const three = await label();
  await page.evaluate(() => window.lunette.shareTransfer(1));
  const one = await label();
  await page.evaluate(() => window.lunette.shareTransfer());
  const same = (a, b) => (a.labels.every((l, f) => l === b.labels[f]) ? 'identical' : 'DIFFERENT');
  const lines = [
    '',
    `Page, a library of twelve templates (ten PSB, two real frames) onto ${TARGET} (${faces} faces), then onto the next frame opened, a generated aviator in pieces (${nextFaces} faces):`,
    '',
    '| step | workers | seconds | labels |',
    '|---|---:|---:|---|',
    `| import the library file (each template's spectrum computed) | | ${importSeconds.toFixed(2)} | |`,
    `| ${TARGET}: "Label from templates", first time (the templates prepared) | ${first.workers} | ${first.seconds.toFixed(2)} | |`,
    `| ${TARGET}: again | ${again.workers} | ${again.seconds.toFixed(2)} | ${same(again, first)} to the first |`,
    `| the aviator, opened next | ${nextFrame.workers} | ${nextFrame.seconds.toFixed(2)} | ${same(nextFrame, one)} to one worker's |`,
    `| the aviator, three workers (more than this machine may have cores) | ${three.workers} | ${three.seconds.toFixed(2)} | ${same(three, one)} to one worker's |`,
    `| the aviator, one worker | ${one.workers} | ${one.seconds.toFixed(2)} | |`,
  ];
  fs.appendFileSync(path.join(root, 'bench/out/segment.md'), lines.join('\n') + '\n');
  console.log(lines.join('\n'));
} finally {
  await browser.close();
}
