// Page benchmark: opens a generated frame of about 100k faces in headless Chromium (WebGL2
// through SwiftShader, i.e. on the CPU: a real GPU is much faster) and times orbit + redraw.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { openPage, root } from '../tests/e2e/harness.mjs';

const out = path.join(root, 'bench/out');
const mesh = path.join(out, 'frame-380.glb');
if (!fs.existsSync(mesh)) spawnSync(path.join(root, 'target/release/lunette'), ['generate', '--resolution', '380', '--out', mesh], { stdio: 'inherit' });
const browser = await openPage();
try {
  const { page } = browser;
  await page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 60000 });
  const opened = Date.now();
  await page.locator('#file').setInputFiles(mesh);
  await page.getByRole('status').filter({ hasText: 'Opened' }).waitFor({ timeout: 120000 });
  const openSeconds = (Date.now() - opened) / 1000;
  const faces = await page.locator('[data-stat="faces"]').textContent();
  await page.evaluate(() => window.lunette.benchFrames(5));
  const ms = await page.evaluate(() => window.lunette.benchFrames(30));
  const lines = [
    '',
    `Page (headless Chromium, SwiftShader WebGL2 on the CPU): ${faces} faces opened in ${openSeconds.toFixed(1)} s;`,
    `orbit + redraw ${ms.toFixed(1)} ms per frame (${(1000 / ms).toFixed(1)} frames/s).`,
  ];
  fs.appendFileSync(path.join(out, 'segment.md'), lines.join('\n') + '\n');
  console.log(lines.join('\n'));
} finally {
  await browser.close();
}
