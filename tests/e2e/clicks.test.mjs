// Labels follow each click in the page: no Segment needed, a corrective click changes the
// region it lands in (the faces it changed flash), and Ctrl+Z brings the labels before it back
// exactly.
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { openPage, root } from './harness.mjs';

const require = createRequire(import.meta.url);
const core = require(path.join(root, 'www/pkg-node/lunette.js'));

let browser;
before(async () => {
  browser = await openPage();
  await browser.page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 60000 });
});
after(async () => browser?.close());

test('one click per part labels the frame, a click where it is wrong corrects it, undo restores the labels', async () => {
  const { page } = browser;
  const sample = core.sample_frame(120);
  const truth = sample.truth();
  const [p, ix] = [sample.positions(), sample.indices()];
  // Faces turned towards the camera (which looks along −z) are the ones a user can click.
  const visible = (f) => {
    const c = [0, 1, 2].map((k) => [0, 1, 2].map((a) => p[3 * ix[3 * f + k] + a]));
    const u = c[1].map((v, a) => v - c[0][a]), w = c[2].map((v, a) => v - c[0][a]);
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    return n[2] / Math.hypot(...n) > 0.9;
  };
  const click = async (face, label) => {
    await page.keyboard.press(String(label + 1));
    const { x, y } = await page.evaluate((f) => window.lunette.screenPointOf(f), face);
    await page.mouse.click(x, y);
  };
  const accuracy = (labels) => labels.filter((l, f) => l === truth[f]).length / truth.length;
  const settled = (previous) => page.waitForFunction((prev) => {
    const r = window.lunette.result();
    return r && window.lunette.following() === false && JSON.stringify(r) !== prev;
  }, JSON.stringify(previous), { timeout: 60000 });
  const labels = [...new Set(truth)].sort();
  for (const label of labels) {
    const faces = [...truth.keys()].filter((f) => truth[f] === label && visible(f));
    await click(faces[Math.floor(faces.length / 2)], label);
  }
  await settled(null);
  assert.equal(await page.getByRole('button', { name: 'Segment' }).count(), 1);
  const first = await page.evaluate(() => window.lunette.result());
  const firstAccuracy = accuracy(first);
  assert.ok(firstAccuracy > 0.5, `one click per part: ${firstAccuracy.toFixed(4)}`);
  // A visible face labelled wrong, clicked with its true label.
  const wrong = [...truth.keys()].filter((f) => first[f] !== truth[f] && visible(f));
  assert.ok(wrong.length > 0, 'something to correct');
  const target = wrong[Math.floor(wrong.length / 2)];
  await click(target, truth[target]);
  await settled(first);
  const second = await page.evaluate(() => window.lunette.result());
  assert.equal(second[target], truth[target], 'the clicked face takes its label');
  assert.ok(accuracy(second) >= firstAccuracy - 0.02, `${firstAccuracy.toFixed(4)} → ${accuracy(second).toFixed(4)}`);
  const changed = second.filter((l, f) => l !== first[f]).length;
  assert.ok(changed > 0 && (await page.evaluate(() => window.lunette.flashed())) === changed, `${changed} faces changed and flash`);
  await page.keyboard.press('Control+z');
  assert.deepEqual(await page.evaluate(() => window.lunette.result()), first, 'undo brings the labels before the click back');
  await page.keyboard.press('Control+y');
  assert.deepEqual(await page.evaluate(() => window.lunette.result()), second, 'redo brings them again');
});
