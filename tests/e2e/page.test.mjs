// The served page, driven in headless Chromium: the sample loads, files open, errors are kept
// apart from the mesh on screen, and nothing leaves the page's origin.
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { openPage, root, shared } from './harness.mjs';

const require = createRequire(import.meta.url);
const core = require(path.join(root, 'www/pkg-node/lunette.js'));

let session;
before(async () => {
  session = await openPage();
});
after(async () => session?.close());

const stat = (name) => session.page.locator(`[data-stat="${name}"]`);
const number = async (name) => Number((await stat(name).textContent()).replace(/,/g, ''));

test('the sample frame is loaded and its counts are shown', async () => {
  const expected = core.sample_frame(120).summary();
  await session.page.getByRole('status').filter({ hasText: 'Sample frame loaded' }).waitFor({ timeout: 30000 });
  assert.equal(await number('faces'), expected.faces);
  assert.equal(await number('vertices'), expected.vertices);
  assert.equal(await number('components'), 1);
});

test('opening 41.glb shows its counts', async () => {
  await session.page.locator('#file').setInputFiles(path.join(shared, 'psb-glasses/gltf/41.glb'));
  await session.page.getByRole('status').filter({ hasText: 'Opened 41.glb' }).waitFor();
  assert.equal(await number('faces'), 14028);
  assert.equal(await number('vertices'), 7016);
});

test('a .gltf opened with its two buffers loads', async () => {
  const dir = path.join(shared, 'psb-glasses/gltf');
  await session.page.locator('#file').setInputFiles(['43.gltf', 'gltf_buffer_0.bin', 'gltf_buffer_1.bin'].map((f) => path.join(dir, f)));
  await session.page.getByRole('status').filter({ hasText: 'Opened 43.gltf' }).waitFor();
  assert.equal(await number('faces'), 6824);
});

test('a broken file shows an error and keeps the mesh on screen', async () => {
  const before = await number('faces');
  await session.page.locator('#file').setInputFiles({ name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('glTF\x02\0\0\0garbage') });
  const alert = session.page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.textContent(), /broken\.glb/);
  assert.equal(await number('faces'), before);
  await session.page.locator('#file').setInputFiles({ name: 'empty.off', mimeType: 'text/plain', buffer: Buffer.alloc(0) });
  await session.page.getByRole('alert').filter({ hasText: 'empty' }).waitFor();
  assert.equal(await number('faces'), before);
});

test('no request left the page origin and nothing threw', async () => {
  const foreign = session.requests.filter((u) => !u.startsWith(session.url) && !u.startsWith('data:') && !u.startsWith('blob:'));
  assert.deepEqual(foreign, []);
  assert.deepEqual(session.errors, []);
});
