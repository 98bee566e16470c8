// Frames as try-on sites ship them, opened in the page: Draco-compressed geometry, materials
// and textures stored in extensions, and a geometry extension that is refused by name.
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { openPage, root, shared, statusWaiter } from './harness.mjs';
import { decodePng, drawnShare } from './png.mjs';

const require = createRequire(import.meta.url);
const core = require(path.join(root, 'www/pkg-node/lunette.js'));

let browser;
before(async () => {
  browser = await openPage();
  await statusWaiter(browser.page)('Sample frame loaded', 60000);
});
after(async () => browser?.close());

const faces = async () => Number((await browser.page.locator('[data-stat="faces"]').textContent()).replace(/,/g, ''));

/** How much of the canvas the drawn frame covers, once it has been drawn. */
async function coverage() {
  await browser.page.waitForTimeout(300);
  return drawnShare(decodePng(await browser.page.locator('#view').screenshot()));
}

/** Opens the shared real frame `dir` (its model.glb) and returns the page's status text. */
async function openFrame(dir) {
  const file = path.join(shared, 'real-frames', dir, 'model.glb');
  await browser.page.locator('#file').setInputFiles(file);
  await statusWaiter(browser.page)('Opened model.glb');
  const expected = core.open_mesh(['model.glb'], [new Uint8Array(fs.readFileSync(file))]).summary();
  assert.equal(await faces(), expected.faces);
  return browser.page.getByRole('status').textContent();
}

test('a Draco-compressed frame opens with every face and is drawn', async () => {
  const status = await openFrame('dcsngr-white-gold-sunglass');
  assert.doesNotMatch(status, /Not shown/);
  const share = await coverage();
  assert.ok(share > 0.02, `the frame covers ${(100 * share).toFixed(1)} % of the canvas`);
});

test('a frame whose materials need spec-gloss opens, drawn, and says once what is not shown', async () => {
  const status = await openFrame('jigglesticks-sun-glasses-lowpoly');
  assert.match(status, /Not shown: its KHR_materials_pbrSpecularGlossiness/);
  assert.equal(status.split('Not shown').length, 2);
  const share = await coverage();
  assert.ok(share > 0.02, `the frame covers ${(100 * share).toFixed(1)} % of the canvas`);
});

/** A tetrahedron as a .gltf with its buffer embedded; `patch` is set over the top level. */
function tetraGltf(patch) {
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const indices = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
  const bytes = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(indices.buffer)]);
  const file = {
    asset: { version: '2.0' },
    scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 0 }] }],
    materials: [{ pbrMetallicRoughness: { baseColorFactor: [0.8, 0.6, 0.2, 1] } }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5125, count: 12, type: 'SCALAR' },
    ],
    bufferViews: [{ buffer: 0, byteLength: 48 }, { buffer: 0, byteOffset: 48, byteLength: 48 }],
    buffers: [{ byteLength: 96, uri: `data:application/octet-stream;base64,${bytes.toString('base64')}` }],
    ...patch,
  };
  return Buffer.from(JSON.stringify(file));
}

test('a frame with WebP-only textures opens and names what is not shown', async () => {
  const { page } = browser;
  const webp = tetraGltf({
    extensionsUsed: ['EXT_texture_webp'], extensionsRequired: ['EXT_texture_webp'],
    images: [{ uri: 'data:image/webp;base64,UklGRg==', mimeType: 'image/webp' }],
    textures: [{ extensions: { EXT_texture_webp: { source: 0 } } }],
    materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }],
  });
  await page.locator('#file').setInputFiles({ name: 'webp.gltf', mimeType: 'model/gltf+json', buffer: webp });
  await statusWaiter(page)('Opened webp.gltf');
  assert.match(await page.getByRole('status').textContent(), /Not shown: its EXT_texture_webp/);
  assert.equal(await faces(), 4);
});

test('a frame that needs meshopt geometry is refused by name and the frame on screen stays', async () => {
  const { page } = browser;
  const before = await faces();
  const meshopt = tetraGltf({ extensionsUsed: ['EXT_meshopt_compression'], extensionsRequired: ['EXT_meshopt_compression'] });
  await page.locator('#file').setInputFiles({ name: 'meshopt.gltf', mimeType: 'model/gltf+json', buffer: meshopt });
  const alert = page.getByRole('alert').filter({ hasText: 'EXT_meshopt_compression' });
  await alert.waitFor();
  assert.match(await alert.textContent(), /meshopt\.gltf/);
  assert.equal(await faces(), before);
  assert.ok((await coverage()) > 0.005, 'the previous frame is still drawn');
});

test('nothing threw', async () => {
  assert.deepEqual(browser.errors, [], browser.errors.join('\n'));
});
