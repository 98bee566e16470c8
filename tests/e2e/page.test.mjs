// The served page, driven in headless Chromium: the sample loads, files open, errors are kept
// apart from the mesh on screen, and nothing leaves the page's origin.
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { openPage, root, shared } from './harness.mjs';
import { decodePng, drawnShare } from './png.mjs';

const require = createRequire(import.meta.url);
const core = require(path.join(root, 'www/pkg-node/lunette.js'));

let browser;
before(async () => {
  browser = await openPage();
});
after(async () => browser?.close());

const stat = (name) => browser.page.locator(`[data-stat="${name}"]`);
const number = async (name) => Number((await stat(name).textContent()).replace(/,/g, ''));

test('the sample frame is loaded and its counts are shown', async () => {
  const expected = core.sample_frame(120).summary();
  await browser.page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 30000 });
  assert.equal(await number('faces'), expected.faces);
  assert.equal(await number('vertices'), expected.vertices);
  assert.equal(await number('components'), 1);
});

test('the sample frame is drawn: the canvas shows its silhouette', async () => {
  await browser.page.waitForTimeout(500);
  const share = drawnShare(decodePng(await browser.page.locator('#view').screenshot()));
  assert.ok(share > 0.05 && share < 0.6, `frame covers ${(100 * share).toFixed(1)} % of the canvas`);
});

test('clicking faces of each part, then Segment, labels the sample like its truth', async () => {
  const { page } = browser;
  const sample = core.sample_frame(120);
  const truth = sample.truth();
  const [p, ix] = [sample.positions(), sample.indices()];
  // Faces turned towards the camera (which looks along −z, from slightly above) are visible;
  // after orbiting half a turn, those facing +z are.
  const facing = (f, side) => {
    const c = [0, 1, 2].map((k) => [0, 1, 2].map((a) => p[3 * ix[3 * f + k] + a]));
    const u = c[1].map((v, a) => v - c[0][a]), w = c[2].map((v, a) => v - c[0][a]);
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    return (side * n[2]) / Math.hypot(...n) > 0.8;
  };
  const seedVisible = async (side) => {
    for (const label of [0, 1, 2]) {
      await page.keyboard.press(String(label + 1));
      const faces = [...truth.keys()].filter((f) => truth[f] === label && facing(f, side));
      for (let k = 0; k < 6; k++) {
        const face = faces[Math.floor(((k + 0.5) * faces.length) / 6)];
        const { x, y } = await page.evaluate((f) => window.lunette.screenPointOf(f), face);
        await page.mouse.click(x, y);
      }
    }
  };
  await seedVisible(1);
  // Orbit half a turn (0.008 rad per pixel), as a user does to reach the back of the frame.
  await page.mouse.move(300, 650);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(300 + (i * Math.PI) / 0.008 / 20, 650);
  await page.mouse.up();
  await seedVisible(-1);
  await page.waitForFunction(() => window.lunette.seeds().length >= 20);
  const seeds = await page.evaluate(() => window.lunette.seeds());
  const right = seeds.filter(([f, l]) => truth[f] === l).length;
  assert.ok(right / seeds.length > 0.8, `${right} of ${seeds.length} clicked seeds on their part`);
  await page.getByRole('button', { name: 'Segment' }).click();
  await page.getByRole('status').filter({ hasText: 'Segmented' }).waitFor({ timeout: 60000 });
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export labels' }).click();
  const file = await (await download).path();
  const labels = (await import('node:fs')).readFileSync(file, 'utf8').trim().split('\n').map(Number);
  assert.equal(labels.length, truth.length);
  const accuracy = labels.filter((l, f) => l === truth[f]).length / truth.length;
  assert.ok(accuracy >= 0.97, `exported labels match the generator's truth at ${accuracy.toFixed(4)}`);
});

test('a drag on the frame paints with the brush, right-drag erases, Ctrl+Z undoes', async () => {
  const { page } = browser;
  const count = () => page.evaluate(() => window.lunette.seeds().length);
  await page.evaluate(() => window.lunette.brushSettled());
  const before = await count();
  for (let i = 0; i < 5; i++) await page.keyboard.press(']');
  const target = core.sample_frame(120).truth().findIndex((l) => l === 1);
  const start = await page.evaluate((f) => window.lunette.screenPointOf(f), target);
  const stroke = async (button) => {
    await page.mouse.move(start.x, start.y);
    await page.mouse.down({ button });
    await page.mouse.move(start.x + 6, start.y + 2, { steps: 4 });
    await page.mouse.up({ button });
    await page.waitForTimeout(100);
    await page.evaluate(() => window.lunette.brushSettled());
  };
  await stroke('left');
  const painted = await count();
  assert.ok(painted > before + 5, `the brush painted ${painted - before} faces`);
  await stroke('right');
  assert.ok((await count()) < painted, 'right-drag erased');
  await page.keyboard.press('Control+z');
  assert.equal(await count(), painted, 'undo brings the erased seeds back');
  await page.keyboard.press('Control+z');
  assert.equal(await count(), before, 'a second undo removes the stroke');
  for (let i = 0; i < 5; i++) await page.keyboard.press('[');
});

test('seeds are drawn as markers that stay visible when zoomed far out', async () => {
  const { page } = browser;
  const sample = core.sample_frame(120);
  const [p, ix, truth] = [sample.positions(), sample.indices(), sample.truth()];
  const facingViewer = (f) => {
    const c = [0, 1, 2].map((k) => [0, 1, 2].map((a) => p[3 * ix[3 * f + k] + a]));
    const u = c[1].map((v, a) => v - c[0][a]), w = c[2].map((v, a) => v - c[0][a]);
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    return n[2] / Math.hypot(...n) > 0.9;
  };
  const candidates = [...truth.keys()].filter((f) => truth[f] === 1 && facingViewer(f));
  const faces = [0.1, 0.3, 0.5, 0.7, 0.9].map((q) => candidates[Math.floor(q * candidates.length)]);
  const seeds = { labels: ['tenon', 'circle', 'bridge'], seeds: faces.map((face) => ({ face, label: 1 })) };
  await page.locator('#seeds-file').setInputFiles({ name: 'five.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(seeds)) });
  await page.getByRole('status').filter({ hasText: 'Loaded 5 seeds' }).waitFor();
  await page.getByRole('button', { name: 'Frame model' }).click();
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 1600); // five times farther: a face is a pixel or less
  await page.waitForTimeout(300);
  const shot = decodePng(await page.locator('#view').screenshot());
  // The markers' dark ring, counted in a small window around each seed's face.
  const ringPixels = async (face) => {
    const at = await page.evaluate((f) => window.lunette.screenPointOf(f), face);
    const [cx, cy] = [Math.round((at.x - box.x) * shot.width / box.width), Math.round((at.y - box.y) * shot.height / box.height)];
    let n = 0;
    for (let y = cy - 8; y <= cy + 8; y++) for (let x = cx - 8; x <= cx + 8; x++) {
      const i = 4 * (y * shot.width + x);
      if ([0, 1, 2].every((k) => shot.pixels[i + k] < 45)) n += 1;
    }
    return n;
  };
  const counts = [];
  for (const face of faces) counts.push(await ringPixels(face));
  assert.ok(counts.filter((n) => n >= 12).length >= 4, `dark ring pixels around each seed: ${counts.join(', ')}`);
  await page.keyboard.press('Control+z'); // the seeds before this test come back
  await page.getByRole('button', { name: 'Frame model' }).click();
});

test('Export glTF writes a GLB with one named material per label', async () => {
  const download = browser.page.waitForEvent('download');
  await browser.page.getByRole('button', { name: 'Export glTF' }).click();
  const bytes = (await import('node:fs')).readFileSync(await (await download).path());
  const json = JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString('utf8'));
  assert.deepEqual(json.materials.map((m) => m.name), ['tenon', 'circle', 'bridge']);
  assert.equal(json.meshes[0].primitives.length, 3);
  assert.ok(json.meshes[0].primitives.every((p) => 'COLOR_0' in p.attributes && '_FEATURE_ID_0' in p.attributes));
  const reread = core.open_mesh(['labelled.glb'], [new Uint8Array(bytes)]).summary();
  assert.equal(reread.input_faces, core.sample_frame(120).summary().faces);
});

test('reloading the page restores the seeds', async () => {
  const { page } = browser;
  const before = await page.evaluate(() => window.lunette.seeds());
  assert.ok(before.length > 10);
  page.once('dialog', (d) => d.accept());
  await page.reload();
  await page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 30000 });
  await page.waitForFunction((n) => window.lunette.seeds().length === n, before.length);
  assert.deepEqual(await page.evaluate(() => window.lunette.seeds()), before);
});

test('a posed copy of the sample is labelled from the saved template', async () => {
  const { page } = browser;
  await page.getByRole('button', { name: 'Save as template' }).click();
  await page.getByRole('status').filter({ hasText: 'as a template (1 in the library)' }).waitFor({ timeout: 60000 });
  // The sample at another resolution, turned, mirrored and scaled, written as OFF.
  const other = core.sample_frame(100);
  const [p, ix, truth] = [other.positions(), other.indices(), other.truth()];
  const [c, s] = [Math.cos(2.1), Math.sin(2.1)];
  let off = `OFF\n${p.length / 3} ${ix.length / 3} 0\n`;
  for (let i = 0; i < p.length; i += 3) off += `${-3 * (c * p[i] - s * p[i + 2])} ${3 * p[i + 1]} ${3 * (s * p[i] + c * p[i + 2])}\n`;
  for (let i = 0; i < ix.length; i += 3) off += `3 ${ix[i]} ${ix[i + 1]} ${ix[i + 2]}\n`;
  await page.locator('#file').setInputFiles({ name: 'posed.off', mimeType: 'text/plain', buffer: Buffer.from(off) });
  await page.getByRole('status').filter({ hasText: 'Opened posed.off' }).waitFor();
  await page.getByRole('button', { name: 'Label from templates' }).click();
  await page.getByRole('status').filter({ hasText: 'Labelled from the template' }).waitFor({ timeout: 60000 });
  const labels = await page.evaluate(() => window.lunette.result());
  const accuracy = labels.filter((l, f) => l === truth[f]).length / truth.length;
  assert.ok(accuracy >= 0.97, `transferred labels match the truth at ${accuracy.toFixed(4)}`);
  const status = await page.getByRole('status').textContent();
  const uncertain = Number(/(\d+) % of the surface is uncertain/.exec(status)?.[1]);
  assert.ok(uncertain >= 0 && uncertain <= 20, `the page says how much is uncertain: ${status}`);
});

/** Opens PSB model `id`, seeds it from its front/temple truth (12 faces a label, from a
 *  seeds file as "Load seeds" reads it), segments it and saves it as a template. */
async function saveTemplateOf(page, id) {
  await openPsb(page, id);
  const truth = psbTruth(id);
  const seeds = [0, 1].flatMap((label) => {
    const faces = truth.flatMap((l, f) => (l === label ? [f] : []));
    return Array.from({ length: 12 }, (_, i) => ({ face: faces[Math.floor(((i + 0.5) * faces.length) / 12)], label }));
  });
  await page.locator('#seeds-file').setInputFiles({ name: 'seeds.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ labels: ['front', 'temple'], seeds })) });
  await page.getByRole('status').filter({ hasText: 'Loaded 24 seeds' }).waitFor();
  await page.getByRole('button', { name: 'Segment' }).click();
  await page.getByRole('status').filter({ hasText: 'Segmented' }).waitFor({ timeout: 60000 });
  await page.getByRole('button', { name: 'Save as template' }).click();
  await page.getByRole('status').filter({ hasText: `Saved ${id}.off as a template` }).waitFor({ timeout: 60000 });
}

async function openPsb(page, id) {
  await page.locator('#file').setInputFiles(path.join(shared, `psb-glasses/off/${id}.off`));
  await page.getByRole('status').filter({ hasText: `Opened ${id}.off` }).waitFor();
}

const psbTruth = (id) => fs.readFileSync(path.join(shared, `psb-glasses/semantic/${id}.lab`), 'utf8').trim().split(/\s+/).map(Number);
const agreement = (labels, truth) => labels.filter((l, f) => l === truth[f]).length / truth.length;

/** Exports the library (two PSB frames, front/temple) as one file, empties it, imports the
 *  file back (a file that is no library refused first): the same templates, by name. */
async function throughLibraryFile(page, list) {
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export library' }).click();
  const file = await (await download).path();
  await page.getByRole('status').filter({ hasText: 'Exported 2 templates' }).waitFor();
  const manifest = JSON.parse(unzip(fs.readFileSync(file))['templates.json']);
  assert.deepEqual([manifest.format, manifest.labels, manifest.templates.map((t) => t.name)], ['lunette-templates', ['front', 'temple'], ['41.off', 'round frame']]);
  assert.equal(manifest.templates[0].labels.length, psbTruth(41).length, 'a label per input face');
  for (const name of ['41.off', 'round frame']) {
    await page.getByRole('button', { name: `Remove template ${name}` }).click();
    await page.getByRole('status').filter({ hasText: `Removed the template ${name}` }).waitFor();
  }
  assert.equal(await list.count(), 0);
  await page.locator('#library-file').setInputFiles(path.join(shared, 'psb-glasses/off/41.off'));
  await page.getByRole('alert').filter({ hasText: '41.off: the file is not a template set' }).waitFor();
  await page.locator('#library-file').setInputFiles({ name: 'shop.zip', mimeType: 'application/zip', buffer: fs.readFileSync(file) });
  await page.getByRole('status').filter({ hasText: 'Imported 2 templates from shop.zip (2 in the library)' }).waitFor({ timeout: 60000 });
  assert.deepEqual(await list.allTextContents().then((t) => t.map((x) => x.startsWith('41.off') || x.startsWith('round frame'))), [true, true]);
  await page.locator('#library-file').setInputFiles({ name: 'again.zip', mimeType: 'application/zip', buffer: fs.readFileSync(file) });
  await page.getByRole('status').filter({ hasText: 'Imported 0 templates from again.zip (2 in the library; 2 already there, kept once)' }).waitFor({ timeout: 60000 });
}

test('a library of two PSB frames labels a third; a click where it is wrong corrects it', async () => {
  const { page } = browser;
  // Prompts (rename) get a name, confirmations (remove, leave with unsaved work) a yes.
  const answer = (d) => d.accept(d.type() === 'prompt' ? 'round frame' : undefined);
  page.removeAllListeners('dialog');
  page.on('dialog', answer);
  await saveTemplateOf(page, 41);
  await saveTemplateOf(page, 42);
  const list = page.getByRole('list', { name: 'Template library' }).getByRole('listitem');
  await page.getByRole('button', { name: 'Rename template 42.off' }).click();
  await list.filter({ hasText: 'round frame' }).waitFor();
  // The sample's template, two PSB frames: the first names other labels and is refused.
  await openPsb(page, 48);
  await page.getByRole('button', { name: 'Label from templates' }).click();
  await page.getByRole('alert').filter({ hasText: 'must name the same labels' }).waitFor();
  await page.getByRole('button', { name: 'Remove template sample-frame.glb' }).click();
  await page.getByRole('status').filter({ hasText: 'Removed the template' }).waitFor();
  assert.equal(await list.count(), 2);
  await throughLibraryFile(page, list);
  // Every text the progress bar shows while labelling: it counts the templates carried from.
  await page.evaluate(() => {
    window.stages = [];
    const stage = document.querySelector('#progress-stage');
    const seen = (records) => records.forEach((r) => r.addedNodes.forEach((n) => window.stages.push(n.textContent)));
    new MutationObserver(seen).observe(stage, { childList: true });
  });
  await page.getByRole('button', { name: 'Label from templates' }).click();
  await page.getByRole('status').filter({ hasText: 'Labelled from 2 templates' }).waitFor({ timeout: 120000 });
  const stages = await page.evaluate(() => window.stages);
  for (const k of [1, 2]) assert.ok(stages.includes(`transfer: template ${k} of 2`), `progress shown: ${stages.join(' | ')}`);
  const truth = psbTruth(48);
  const transferred = agreement(await page.evaluate(() => window.lunette.seg()), truth);
  assert.ok(transferred >= 0.95, `front/temple of 48 from 41 and 42: ${transferred.toFixed(4)}`);
  // One seed with the true label on a wrong face, then Segment: the carried seeds give way.
  const labels = await page.evaluate(() => window.lunette.seg());
  const wrong = labels.flatMap((l, f) => (l !== truth[f] ? [f] : []));
  const face = wrong[Math.floor(wrong.length / 2)];
  const correction = { labels: ['front', 'temple'], seeds: [{ face, label: truth[face] }] };
  await page.locator('#seeds-file').setInputFiles({ name: 'fix.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(correction)) });
  await page.getByRole('status').filter({ hasText: 'Loaded 1 seeds' }).waitFor();
  assert.ok((await page.evaluate(() => window.lunette.carried())).length >= 20, 'the carried seeds stay');
  await page.getByRole('button', { name: 'Segment' }).click();
  await page.getByRole('status').filter({ hasText: 'Segmented' }).waitFor({ timeout: 60000 });
  const corrected = agreement(await page.evaluate(() => window.lunette.seg()), truth);
  console.log(`48 from 41 and 42: ${transferred.toFixed(4)}, after one correction ${corrected.toFixed(4)} (${wrong.length} wrong faces before)`);
  assert.ok(corrected > transferred, `one correction: ${transferred.toFixed(4)} → ${corrected.toFixed(4)}`);
  // Labelled again, from the templates the worker kept prepared: the same labels.
  await page.getByRole('button', { name: 'Label from templates' }).click();
  await page.getByRole('status').filter({ hasText: 'Labelled from 2 templates' }).waitFor({ timeout: 120000 });
  assert.deepEqual(await page.evaluate(() => window.lunette.seg()), labels);
  // Two cores: a second worker carried one of the two templates. The same labels from one
  // worker, and when the second runs out of memory (the first then carries its share too).
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  assert.equal(await page.evaluate(() => window.lunette.transferWorkers()), cores >= 2 ? 2 : 1);
  for (const setup of [() => window.lunette.exhaustHelperMemory(), () => window.lunette.shareTransfer(1)]) {
    const before = await page.evaluate(() => window.lunette.lastSeconds());
    await page.evaluate(setup);
    await page.getByRole('button', { name: 'Label from templates' }).click();
    await page.waitForFunction((b) => window.lunette.lastSeconds() !== b, before, { timeout: 120000 });
    await page.getByRole('status').filter({ hasText: 'Labelled from 2 templates' }).waitFor();
    assert.deepEqual(await page.evaluate(() => window.lunette.seg()), labels);
  }
  assert.equal(await page.evaluate(() => window.lunette.transferWorkers()), 1);
  await page.evaluate(() => window.lunette.shareTransfer());
  // The next frame goes to the same idle worker, its templates still prepared: labelled as a
  // fresh worker labels it.
  await openPsb(page, 45);
  const labelled = async () => {
    const before = await page.evaluate(() => window.lunette.lastSeconds());
    await page.getByRole('button', { name: 'Label from templates' }).click();
    await page.waitForFunction((b) => window.lunette.lastSeconds() !== b, before, { timeout: 120000 });
    await page.getByRole('status').filter({ hasText: 'Labelled from 2 templates' }).waitFor();
    return page.evaluate(() => window.lunette.seg());
  };
  const next = await labelled();
  assert.ok(agreement(next, psbTruth(45)) >= 0.9, `front/temple of 45 from 41 and 42: ${agreement(next, psbTruth(45)).toFixed(4)}`);
  await page.evaluate(() => window.lunette.restartWorker());
  assert.deepEqual(await labelled(), next);
  // The library survives a reload.
  await page.reload();
  await page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 30000 });
  assert.equal(await list.count(), 2);
  await list.filter({ hasText: 'round frame' }).waitFor();
  page.off('dialog', answer);
});

test('a real frame in many pieces: parts listed by name, seeded, segmented like its truth', async () => {
  const { page } = browser;
  const dir = path.join(shared, 'real-frames/plastic-sunglasses');
  await page.locator('#file').setInputFiles(['scene.gltf', 'scene.bin'].map((f) => path.join(dir, f)));
  await page.getByRole('status').filter({ hasText: 'Opened scene.gltf' }).waitFor();
  const parts = page.getByRole('list', { name: 'Named parts' }).getByRole('listitem');
  assert.equal(await parts.count(), 6);
  await parts.filter({ hasText: 'Circle_0' }).waitFor();
  const truth = fs.readFileSync(path.join(dir, 'truth.seg'), 'utf8').trim().split(/\s+/).map(Number);
  const names = ['temple', 'front', 'lens', 'nose pad', 'hardware'];
  const classes = Math.max(...truth) + 1;
  const seeds = [...Array(classes).keys()].flatMap((label) => {
    const faces = truth.flatMap((l, f) => (l === label ? [f] : []));
    return Array.from({ length: Math.min(3, faces.length) }, (_, i) => ({ face: faces[Math.floor(((i + 0.5) * faces.length) / 3)], label }));
  });
  const segmentFrom = async (list) => {
    const file = { labels: names.slice(0, classes), seeds: list };
    await page.locator('#seeds-file').setInputFiles({ name: 'seeds.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
    await page.getByRole('status').filter({ hasText: `Loaded ${list.length} seeds` }).waitFor();
    await page.getByRole('button', { name: 'Segment' }).click();
    await page.getByRole('status').filter({ hasText: 'Segmented' }).waitFor({ timeout: 60000 });
    return agreement(await page.evaluate(() => window.lunette.seg()), truth);
  };
  // Three seeds a class leave pieces untouched: they are counted, and shown on request.
  await segmentFrom(seeds);
  const note = page.locator('#unseeded-text');
  await note.waitFor();
  const [unseeded, total] = /(\d+) of (\d+) pieces/.exec(await note.textContent()).slice(1).map(Number);
  assert.ok(unseeded > 0 && total > unseeded, await note.textContent());
  const show = page.getByRole('button', { name: 'Show them' });
  const magenta = async () => { const { pixels } = decodePng(await page.locator('#view').screenshot()); let n = 0; for (let i = 0; i < pixels.length; i += 4) if (pixels[i] > 150 && pixels[i + 1] < 90 && pixels[i + 2] > 110) n++; return n; };
  const plain = await magenta();
  await show.click();
  assert.equal(await show.getAttribute('aria-pressed'), 'true');
  assert.ok((await page.evaluate(() => window.lunette.highlighted())) > 0);
  // The unseeded pieces are the hinges, inside the frame's corners: seen from above and behind.
  await page.mouse.move(20, 700); await page.mouse.down(); await page.mouse.move(400, 500, { steps: 10 }); await page.mouse.up();
  await page.waitForTimeout(300);
  assert.ok((await magenta()) > plain + 100, 'the unseeded pieces are highlighted on screen');
  // As a user would: a click on each piece of each part (its middle face).
  const piece = await page.evaluate(() => window.lunette.inputPieces());
  const groups = new Map();
  truth.forEach((l, f) => { const key = `${piece[f]}:${l}`; if (!groups.has(key)) groups.set(key, []); groups.get(key).push(f); });
  const everyPiece = [...groups.values()].map((faces) => ({ face: faces[faces.length >> 1], label: truth[faces[0]] }));
  const accuracy = await segmentFrom(everyPiece);
  assert.ok(accuracy >= 0.95, `a seed on each piece of each part (${everyPiece.length}): ${accuracy.toFixed(4)}`);
  assert.ok(await page.locator('#unseeded').isHidden(), 'every piece has a seed');
  // "Seed" on a named part seeds its every face.
  const before = (await page.evaluate(() => window.lunette.seeds())).length;
  await page.getByRole('button', { name: 'Seed part Circle_0 with the current label' }).click();
  await page.getByRole('status').filter({ hasText: 'Seeded the part Circle_0' }).waitFor();
  assert.ok((await page.evaluate(() => window.lunette.seeds())).length > before + 100);
});

test('opening 41.glb shows its counts, and the frame from the front', async () => {
  await browser.page.locator('#file').setInputFiles(path.join(shared, 'psb-glasses/gltf/41.glb'));
  await browser.page.getByRole('status').filter({ hasText: 'Opened 41.glb' }).waitFor();
  assert.equal(await number('faces'), 14028);
  assert.equal(await number('vertices'), 7016);
  // PSB 41 is stored temples along −y, top up +z: seen from the front, its silhouette is a
  // wide band (from above, open temples make it about square).
  await browser.page.waitForTimeout(300);
  const { width, height, pixels } = decodePng(await browser.page.locator('#view').screenshot());
  const [bg] = [[pixels[0], pixels[1], pixels[2]]];
  let [x0, x1, y0, y1] = [width, 0, height, 0];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = 4 * (y * width + x);
      if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1]) + Math.abs(pixels[i + 2] - bg[2]) > 30) {
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      }
    }
  }
  const aspect = (x1 - x0) / Math.max(1, y1 - y0);
  assert.ok(aspect > 2, `silhouette ${x1 - x0}×${y1 - y0} px`);
});

test('a .gltf opened with its two buffers loads', async () => {
  const dir = path.join(shared, 'psb-glasses/gltf');
  await browser.page.locator('#file').setInputFiles(['43.gltf', 'gltf_buffer_0.bin', 'gltf_buffer_1.bin'].map((f) => path.join(dir, f)));
  await browser.page.getByRole('status').filter({ hasText: 'Opened 43.gltf' }).waitFor();
  assert.equal(await number('faces'), 6824);
});

test('a broken file shows an error and keeps the mesh on screen', async () => {
  const before = await number('faces');
  await browser.page.locator('#file').setInputFiles({ name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('glTF\x02\0\0\0garbage') });
  const alert = browser.page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.textContent(), /broken\.glb/);
  assert.equal(await number('faces'), before);
  await browser.page.locator('#file').setInputFiles({ name: 'empty.off', mimeType: 'text/plain', buffer: Buffer.alloc(0) });
  await browser.page.getByRole('alert').filter({ hasText: 'empty' }).waitFor();
  assert.equal(await number('faces'), before);
});

test('a worker that runs out of memory is reported and replaced; seeds survive, Segment works', async () => {
  const { page } = browser;
  const faces = await number('faces');
  for (let k = 0; k < 12; k++) {
    await page.keyboard.press(String(1 + (k % 2)));
    const { x, y } = await page.evaluate((f) => window.lunette.screenPointOf(f), Math.floor(((k + 0.5) * faces) / 12));
    await page.mouse.click(x, y);
  }
  await page.waitForFunction(() => new Set(window.lunette.seeds().map(([, l]) => l)).size >= 2);
  // Picks resolve a few frames after their click: wait until the last one has landed.
  for (let last = -1, still = 0; still < 5; await page.waitForTimeout(200)) {
    const n = await page.evaluate(() => window.lunette.seeds().length);
    still = n === last ? still + 1 : 0;
    last = n;
  }
  const before = await page.evaluate(() => window.lunette.seeds());
  await page.evaluate(() => window.lunette.exhaustWorkerMemory());
  await page.getByRole('alert').filter({ hasText: 'restarted, your seeds are kept' }).waitFor({ timeout: 120000 });
  assert.deepEqual(await page.evaluate(() => window.lunette.seeds()), before);
  await page.getByRole('button', { name: 'Segment' }).click();
  await page.getByRole('status').filter({ hasText: 'Segmented' }).waitFor({ timeout: 120000 });
  const result = await page.evaluate(() => window.lunette.result());
  assert.equal(result.length, faces);
  for (const [f, l] of before) assert.equal(result[f], l, `seed face ${f} keeps label ${l}`);
});

/** The files of a zip archive: {name: bytes}, read from its central directory. */
function unzip(buffer) {
  const zlib = require('node:zlib');
  let end = buffer.length - 22;
  while (end >= 0 && buffer.readUInt32LE(end) !== 0x06054b50) end -= 1;
  assert.ok(end >= 0, 'a zip archive');
  const files = {};
  let at = buffer.readUInt32LE(end + 16);
  for (let i = 0; i < buffer.readUInt16LE(end + 10); i++) {
    assert.equal(buffer.readUInt32LE(at), 0x02014b50);
    const [method, size] = [buffer.readUInt16LE(at + 10), buffer.readUInt32LE(at + 20)];
    const [nameLength, extra, comment] = [buffer.readUInt16LE(at + 28), buffer.readUInt16LE(at + 30), buffer.readUInt16LE(at + 32)];
    const name = buffer.toString('utf8', at + 46, at + 46 + nameLength);
    const local = buffer.readUInt32LE(at + 42);
    const start = local + 30 + buffer.readUInt16LE(local + 26) + buffer.readUInt16LE(local + 28);
    const data = buffer.subarray(start, start + size);
    files[name] = method === 8 ? zlib.inflateRawSync(data) : data;
    at += 46 + nameLength + extra + comment;
  }
  return files;
}

test('three frames opened at once are labelled from a one-frame library and exported as one zip', async () => {
  const { page } = browser;
  page.removeAllListeners('dialog');
  page.on('dialog', (d) => d.accept());
  // The library keeps 41 alone: its other template goes.
  await page.getByRole('button', { name: 'Remove template round frame' }).click();
  await page.getByRole('status').filter({ hasText: 'Removed the template' }).waitFor();
  const gltf = path.join(shared, 'psb-glasses/gltf');
  await page.locator('#file').setInputFiles(['42-split.glb', '43.gltf', 'gltf_buffer_0.bin', 'gltf_buffer_1.bin', '46.glb'].map((f) => path.join(gltf, f)));
  const frames = page.getByRole('list', { name: 'Frames' }).getByRole('listitem');
  await page.getByRole('status').filter({ hasText: 'Opened 3 frames' }).waitFor({ timeout: 30000 });
  assert.deepEqual(await frames.locator('.name').allTextContents(), ['42-split.glb', '43.gltf', '46.glb']);
  await page.getByRole('button', { name: 'Label all from templates' }).click();
  await page.getByRole('status').filter({ hasText: 'Labelled 3 of 3 frames' }).waitFor({ timeout: 180000 });
  assert.deepEqual((await frames.locator('.status').allTextContents()).map((t) => t.replace(/\d+ %/, 'N %')), Array(3).fill('labelled, N % uncertain'));
  // The shown frame has its labels; Page Down shows the next one with its own.
  assert.ok((await page.evaluate(() => window.lunette.seg()))?.length > 0, 'the first frame is shown labelled');
  await page.keyboard.press('PageDown');
  await frames.nth(1).and(page.locator('[aria-current="true"]')).waitFor();
  await page.locator('[data-stat="file"]').filter({ hasText: '43.gltf' }).waitFor();
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export all' }).click();
  const zip = unzip(fs.readFileSync(await (await download).path()));
  assert.deepEqual(Object.keys(zip).sort(), ['42-split-labelled.glb', '42-split.seg', '43-labelled.glb', '43.seg', '46-labelled.glb', '46.seg', 'labels.json']);
  assert.deepEqual(JSON.parse(zip['labels.json']).frames['46'], ['front', 'temple']);
  for (const [stem, id] of [['42-split', 42], ['43', 43], ['46', 46]]) {
    assert.equal(zip[`${stem}-labelled.glb`].toString('ascii', 0, 4), 'glTF');
    const accuracy = agreement(zip[`${stem}.seg`].toString().trim().split('\n').map(Number), psbTruth(id));
    console.log(`${stem} from 41 alone: ${accuracy.toFixed(4)}`);
    assert.ok(accuracy >= 0.9, `${stem}: front/temple ${accuracy.toFixed(4)}`);
  }
  // After a reload: the list, its statuses and the frame that was shown, with its labels.
  const seg43 = await page.evaluate(() => window.lunette.seg());
  await page.reload();
  await page.locator('[data-stat="file"]').filter({ hasText: '43.gltf' }).waitFor({ timeout: 30000 });
  await frames.nth(1).and(page.locator('[aria-current="true"]')).waitFor();
  assert.equal(await frames.count(), 3);
  assert.deepEqual(await page.evaluate(() => window.lunette.seg()), seg43);
  page.removeAllListeners('dialog');
});

test('a catalogue worker that dies is replaced and resumes; a frame that kills it twice is named and skipped', async () => {
  const { page } = browser;
  const gltf = path.join(shared, 'psb-glasses/gltf');
  await page.locator('#file').setInputFiles(['41.glb', '46.glb', '42-split.glb'].map((f) => path.join(gltf, f)));
  await page.getByRole('status').filter({ hasText: 'Opened 3 frames' }).waitFor({ timeout: 30000 });
  // 41 runs its worker out of memory once (as a passing fault would), 46 every time (as a frame
  // too large for the browser would).
  await page.evaluate(() => window.lunette.exhaustCatalogueWorker('41.glb', 1));
  await page.evaluate(() => window.lunette.exhaustCatalogueWorker('46.glb', 2));
  await page.getByRole('button', { name: 'Label all from templates' }).click();
  await page.getByRole('status').filter({ hasText: 'Labelled 2 of 3 frames' }).waitFor({ timeout: 180000 });
  const statuses = await page.getByRole('list', { name: 'Frames' }).getByRole('listitem').locator('.status').allTextContents();
  assert.match(statuses[0], /^labelled/);
  assert.match(statuses[1], /^failed: too large for this browser/);
  assert.match(statuses[2], /^labelled/);
});

test('no request left the page origin and nothing threw', async () => {
  const foreign = browser.requests.filter((u) => !u.startsWith(browser.url) && !u.startsWith('data:') && !u.startsWith('blob:'));
  assert.deepEqual(foreign, []);
  assert.deepEqual(browser.errors, [], browser.errors.join('\n'));
});
