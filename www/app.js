// The page: loads the wasm core, opens the sample frame, and opens whatever the user drops.
import init, { open_mesh, sample_frame } from './pkg/lunette.js';

const SAMPLE_RESOLUTION = 120;
const $ = (selector) => document.querySelector(selector);
let current = null;

function say(text) {
  $('#status').textContent = text;
}

function warn(text) {
  const alert = $('#alert');
  alert.textContent = text;
  alert.hidden = !text;
}

function show(mesh) {
  current?.free();
  current = mesh;
  const summary = mesh.summary();
  for (const cell of document.querySelectorAll('[data-stat]')) {
    const value = summary[cell.dataset.stat];
    cell.textContent = typeof value === 'number' ? value.toLocaleString('en-US') : String(value);
  }
}

async function openFiles(fileList) {
  const files = [...fileList];
  if (files.length === 0) return;
  say(`Reading ${files.map((f) => f.name).join(', ')}…`);
  try {
    const contents = await Promise.all(files.map(async (f) => new Uint8Array(await f.arrayBuffer())));
    show(open_mesh(files.map((f) => f.name), contents));
    warn('');
    say(`Opened ${files[0].name}.`);
  } catch (error) {
    // The mesh already on screen stays: a bad file must not cost the user their work.
    warn(`Could not open the file: ${error.message ?? error}`);
    say('');
  }
}

function wireFileInputs() {
  const input = $('#file');
  $('#open').addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    openFiles(input.files);
    input.value = '';
  });
  window.addEventListener('dragover', (e) => {
    e.preventDefault();
    document.body.classList.add('dragging');
  });
  window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dragging');
    openFiles(e.dataTransfer.files);
  });
}

async function main() {
  wireFileInputs();
  say('Loading…');
  try {
    await init();
    show(sample_frame(SAMPLE_RESOLUTION));
    say('Sample frame loaded.');
  } catch (error) {
    warn(`Lunette could not start: ${error.message ?? error}`);
  }
}

main();
