// The page: the wasm core renders the mesh (wgpu on WebGL2), the user seeds faces, a worker
// segments, and the result colours the mesh. Nothing leaves the page.
import init, { open_mesh, sample_frame, View } from './pkg/lunette.js';
import * as store from './store.js';
import * as templates from './templates-panel.js';
import { GREY, labelColour, colourOf } from './colours.js';
import { SpectrumJob } from './spectrum.js';
import * as pieces from './pieces.js';
import { wireCanvas } from './canvas.js';
import * as catalogue from './catalogue.js';
import * as frames from './catalogue-panel.js';
import { uncertainMask, uncertainPercent } from './confidence.js';
import { unshownNote } from './unshown.js';

const SAMPLE_RESOLUTION = 120;
/** As many labels as the core takes (MAX_LABELS in src/segment/seeds.rs). */
const MAX_LABELS = 64;
const $ = (selector) => document.querySelector(selector);

const state = {
  view: null, mesh: null, centroids: null, areas: null,
  labels: ['tenon', 'circle', 'bridge'], current: 0,
  seeds: new Map(), result: null, worker: null, workerReady: false, source: null,
  undo: [], redo: [], dirty: false,
  // Seeds a transfer carried: Segment uses them with the user's, which win near them.
  carried: new Map(),
  // The labels that transfer gave (#F): a correction changes only the regions the user seeds.
  transferred: null,
  // The open mesh's spectrum (a SpectrumJob), computed by a second worker after open.
  spectrum: null, awaitingSpectrum: false,
  // Counts requests that wait before reaching the worker, so that Cancel can drop them.
  requests: 0,
  // The piece (#F) and named part (#F) of each face, faces per piece, faces to highlight.
  pieces: null, faceParts: null, pieceFaces: null, highlight: null,
  // Frames opened together ({frames, current}), and the labelling of all of them while it runs.
  catalogue: { frames: [], current: -1 }, labelling: null, catalogueFaults: {},
  // A library file being imported ({cancel(), done()}); the template ids the worker holds prepared.
  importing: null, workerTemplates: null,
  // Whether the segmentation worker has a Segment or transfer to answer.
  workerBusy: false,
  // The seeds the labels on screen were made from (labels follow each click from them), the
  // request whose labels the page waits for, and the faces a click just changed (flashed).
  resultSeeds: null, followTimer: null, requestId: 0, awaited: null, flash: null,
  // The helper workers of "Label from templates", and the templates started so far.
  helpers: [], carrying: null, transferWorkersWanted: undefined, helperFault: false, transferWorkers: 0,
};

/** A key that tells this mesh from others: name and welded counts. */
function fingerprint() {
  return store.fingerprintOf(state.mesh.summary());
}

function persist() {
  if (!state.mesh) return;
  store.save(fingerprint(), {
    labels: state.labels, seeds: [...state.seeds], carried: [...state.carried],
    transferred: state.transferred && [...state.transferred],
    result: state.result && [...state.result], uncertain: state.uncertain && [...state.uncertain],
    resultSeeds: state.resultSeeds && [...state.resultSeeds],
  });
}

/** What undo brings back: the seeds and the labels that were on screen with them. */
function snapshot() {
  return {
    seeds: new Map(state.seeds), carried: new Map(state.carried), labels: [...state.labels],
    result: state.result, resultSeeds: state.resultSeeds, transferred: state.transferred, uncertain: state.uncertain,
  };
}

/** Records the seeds and labels before a change, for undo. */
function checkpoint() {
  state.undo.push(snapshot());
  if (state.undo.length > 200) state.undo.shift();
  state.redo = [];
  state.dirty = true;
}

/** Undo (or redo): the seeds and exactly the labels shown with them; a labelling under way
 *  for the seeds left behind is dropped. */
function restoreSeeds(from, to) {
  if (from.length === 0) return;
  to.push(snapshot());
  const s = from.pop();
  Object.assign(state, { seeds: s.seeds, carried: s.carried, labels: s.labels, result: s.result, resultSeeds: s.resultSeeds, transferred: s.transferred, uncertain: s.uncertain });
  clearTimeout(state.followTimer);
  state.awaited = null;
  renderPalette(); renderResult(); paint(); persist();
}

function say(text) { $('#status').textContent = text; }
function warn(text) { const a = $('#alert'); a.textContent = text; a.hidden = !text; }

function paint() {
  if (!state.mesh) return;
  const n = state.mesh.face_count();
  const rgb = new Uint8Array(n * 3);
  for (let f = 0; f < n; f++) {
    // Transferred labels of low confidence are drawn faded, so staff see where to check.
    const strength = state.uncertain?.[f] ? 0.2 : 0.55;
    const c = state.result ? colourOf(state.result[f], strength) : GREY;
    rgb.set(c, f * 3);
  }
  if (state.highlight) for (const f of state.highlight) rgb.set([255, 0, 200], f * 3);
  if (state.flash) for (const f of state.flash) rgb.set(rgb.subarray(f * 3, f * 3 + 3).map((v) => 255 - (255 - v) / 3), f * 3);
  for (const [face, label] of state.carried) rgb.set(labelColour(label).map((v) => Math.round(v * 0.8)), face * 3);
  for (const [face, label] of state.seeds) rgb.set(labelColour(label).map((v) => Math.round(v * 0.6)), face * 3);
  state.view.set_face_colors(rgb);
  setMarkers();
  draw();
}

/** At most this many seed markers are drawn (evenly strided): a whole part seeded stays legible. */
const MAX_MARKERS = 3000;

/** Every seed as a disc of its label's colour, visible at any zoom: the user's ringed dark, carried ones white. */
function setMarkers() {
  const seeds = [...[...state.carried].map(([f, l]) => [f, l, 160]), ...[...state.seeds].map(([f, l]) => [f, l, 255])];
  const step = Math.max(1, Math.ceil(seeds.length / MAX_MARKERS));
  const shown = seeds.filter((_, i) => i % step === 0);
  const positions = new Float32Array(shown.length * 3);
  const colors = new Uint8Array(shown.length * 4);
  shown.forEach(([f, l, alpha], i) => {
    positions.set(state.centroids.subarray(3 * f, 3 * f + 3), 3 * i);
    colors.set([...labelColour(l), alpha], 4 * i);
  });
  state.view.set_markers(positions, colors);
}

let frameRequested = false;
function draw() {
  if (frameRequested || !state.view) return;
  frameRequested = true;
  requestAnimationFrame(() => { frameRequested = false; state.view.render(); });
}

function renderPalette() {
  state.current = Math.min(state.current, state.labels.length - 1);
  const list = $('#palette');
  list.replaceChildren(...state.labels.map((name, i) => {
    const li = document.createElement('li');
    li.setAttribute('role', 'radio');
    li.setAttribute('aria-checked', String(i === state.current));
    li.tabIndex = 0;
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `rgb(${labelColour(i).join(',')})`;
    const text = document.createElement('span');
    text.className = 'name';
    text.textContent = `${i + 1}. ${name}`;
    const rename = document.createElement('button');
    rename.type = 'button'; rename.textContent = 'Rename'; rename.setAttribute('aria-label', `Rename ${name}`);
    rename.addEventListener('click', (e) => { e.stopPropagation(); renameLabel(i); });
    const remove = document.createElement('button');
    remove.type = 'button'; remove.textContent = '×'; remove.setAttribute('aria-label', `Remove ${name}`);
    remove.addEventListener('click', (e) => { e.stopPropagation(); removeLabel(i); });
    li.append(swatch, text, rename, remove);
    li.addEventListener('click', () => { state.current = i; renderPalette(); });
    return li;
  }));
}

function addLabel() {
  if (state.labels.length >= MAX_LABELS) { warn(`Lunette segments into at most ${MAX_LABELS} labels.`); return; }
  state.labels.push(`part ${state.labels.length + 1}`);
  state.current = state.labels.length - 1;
  state.result = null;
  state.uncertain = null;
  renderPalette(); renderResult(); paint(); persist();
}

function renameLabel(i) {
  const name = window.prompt('Label name', state.labels[i]);
  if (name && name.trim()) { state.labels[i] = name.trim(); renderPalette(); renderResult(); persist(); }
}

function removeLabel(i) {
  if (state.labels.length <= 1) { warn('Keep at least one label.'); return; }
  checkpoint();
  state.labels.splice(i, 1);
  const without = (seeds) => new Map([...seeds].filter(([, l]) => l !== i).map(([f, l]) => [f, l > i ? l - 1 : l]));
  state.seeds = without(state.seeds);
  state.carried = without(state.carried);
  state.transferred = null;
  state.result = null;
  state.uncertain = null;
  renderPalette(); renderResult(); paint(); persist();
}

function renderResult() {
  const body = $('#result tbody');
  if (!state.result || !state.areas) { body.replaceChildren(); return; }
  const faces = new Array(state.labels.length).fill(0);
  const area = new Array(state.labels.length).fill(0);
  let total = 0;
  state.result.forEach((l, f) => { faces[l] += 1; area[l] += state.areas[f]; total += state.areas[f]; });
  body.replaceChildren(...state.labels.map((name, i) => {
    const tr = document.createElement('tr');
    for (const v of [name, faces[i].toLocaleString('en-US'), `${(100 * area[i] / total).toFixed(1)} %`]) {
      const td = document.createElement('td'); td.textContent = v; tr.append(td);
    }
    return tr;
  }));
}

function showStats(mesh) {
  const summary = mesh.summary();
  for (const cell of document.querySelectorAll('[data-stat]')) {
    const value = summary[cell.dataset.stat];
    cell.textContent = typeof value === 'number' ? value.toLocaleString('en-US') : String(value);
  }
}

function setProgress(stage, fraction) {
  const bar = $('#progress');
  bar.hidden = stage === null;
  if (stage === null) return;
  $('#progress-stage').textContent = stage;
  $('#progress-fill').style.width = `${Math.round(fraction * 100)}%`;
  bar.setAttribute('aria-valuenow', String(Math.round(fraction * 100)));
}

function startWorker() {
  state.worker?.terminate();
  // A share for the stopped worker's transfer would only delay the next one.
  state.helpers.filter((h) => h.busy).forEach((h) => h.stop());
  state.workerTemplates = null;
  state.workerReady = false;
  state.workerBusy = false;
  state.awaited = null;
  state.worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  state.worker.onmessage = ({ data }) => {
    if (data.type === 'progress') setProgress(data.stage, data.fraction);
    else if (data.type === 'carrying') templates.showCarrying(data.template, data.of);
    else if (data.type === 'transfer-rule') state.helpers.forEach((h) => h.carry(data.request, data.rule));
    else if (data.type === 'ready') { state.workerReady = true; state.areas = data.areas; setProgress(null); if (state.pending) segment(); else scheduleFollow(0); }
    if (['labels', 'transferred', 'error'].includes(data.type)) state.workerBusy = false;
    if (data.type === 'labels') {
      if (state.awaited?.id !== data.id) return;
      const { seeds } = state.awaited;
      state.awaited = null;
      flashChanges(state.result, data.labels);
      state.result = data.labels; state.resultSeeds = seeds; state.uncertain = null; setProgress(null); $('#cancel').hidden = true;
      state.lastSeconds = (performance.now() - state.started) / 1000;
      showUnseeded(); renderResult(); paint(); persist(); say(data.follow ? 'Labels follow your clicks.' : 'Segmented.');
      frames.setFrameStatus({ status: 'checked' });
      if (!sameSeeds(seeds, state.seeds)) scheduleFollow(0);
    } else if (data.type === 'transferred') {
      state.workerTemplates = data.key;
      checkpoint();
      state.labels = state.transferNames;
      state.seeds = new Map();
      state.carried = new Map([...data.seedFaces].map((f, i) => [f, data.seedLabels[i]]));
      state.transferred = Uint32Array.from(data.labels);
      state.result = data.labels; state.resultSeeds = null; setProgress(null); $('#cancel').hidden = true;
      state.lastSeconds = (performance.now() - state.started) / 1000;
      state.uncertain = data.confidence ? uncertainMask(data.confidence) : null;
      showUnseeded(); renderPalette(); renderResult(); paint(); persist();
      const uncertain = uncertainPercent(state.areas, data.confidence);
      frames.setFrameStatus({ status: 'labelled', uncertain });
      const from = data.templates === 1 ? 'the template' : `${data.templates} templates`;
      say(`Labelled from ${from}: ${uncertain} % of the surface is uncertain (drawn faded) — check it, seed where it is wrong and Segment.`);
    } else if (data.type === 'error') {
      state.awaited = null;
      setProgress(null); $('#cancel').hidden = true;
      warn(data.fatal ? `The segmentation worker failed (${data.message}); it has been restarted, your seeds are kept.` : data.message);
      if (data.fatal) startWorker();
    }
  };
  state.worker.onerror = (e) => {
    // A worker that dies (out of memory, a crash) is replaced; the seeds live here and stay.
    warn(`The segmentation worker stopped (${e.message ?? 'unknown error'}); it has been restarted, your seeds are kept.`);
    setProgress(null);
    $('#cancel').hidden = true;
    startWorker();
  };
  if (state.source) state.worker.postMessage(state.source);
  const job = state.spectrum;
  if (job?.result && job.source === state.source) state.worker.postMessage({ type: 'set-spectrum', ...job.result });
}

/** Starts the open mesh's spectrum in its own worker; the segmentation worker gets it when
 *  it is there. */
function startSpectrum(source) {
  if (!state.spectrum?.keep) state.spectrum?.cancel();
  const job = new SpectrumJob(source, (fraction) => { if (state.awaitingSpectrum) setProgress('spectrum', fraction); });
  state.spectrum = job;
  job.ready.then((spectrum) => { if (state.spectrum === job) state.worker?.postMessage({ type: 'set-spectrum', ...spectrum }); }, () => {});
}

/** The open mesh's spectrum, showing its progress while it is awaited. */
async function awaitSpectrum() {
  state.awaitingSpectrum = true;
  try { return await state.spectrum.ready; } finally { state.awaitingSpectrum = false; }
}

async function show(mesh, source) {
  state.mesh?.free();
  state.mesh = mesh;
  state.centroids = mesh.centroids();
  state.seeds = new Map();
  state.carried = new Map();
  state.transferred = null;
  state.result = null;
  state.resultSeeds = null;
  state.awaited = null;
  state.flash = null;
  state.uncertain = null;
  state.undo = [];
  state.redo = [];
  state.source = source;
  state.view.set_mesh(mesh);
  showStats(mesh);
  showParts(mesh);
  const saved = await store.load(fingerprint());
  if (saved && state.mesh === mesh) {
    state.labels = saved.labels;
    const fits = ([f, l]) => f < mesh.face_count() && l < saved.labels.length;
    state.seeds = new Map(saved.seeds.filter(fits));
    state.carried = new Map((saved.carried ?? []).filter(fits));
    state.transferred = saved.transferred?.length === mesh.face_count() ? Uint32Array.from(saved.transferred) : null;
    state.result = saved.result && saved.result.length === mesh.face_count() ? Uint32Array.from(saved.result) : null;
    state.uncertain = state.result && saved.uncertain?.length === mesh.face_count() ? Uint8Array.from(saved.uncertain) : null;
    state.resultSeeds = state.result && saved.resultSeeds ? new Map(saved.resultSeeds.filter(fits)) : null;
    renderPalette();
  }
  renderResult();
  paint();
  // The previous mesh's spectrum job goes first, so the new worker is never handed its result.
  startSpectrum(source);
  openInWorker();
}

/** Gives the open mesh to the segmentation worker: the same worker when it is idle, so that
 *  the templates it holds prepared (and their fits) serve the next frame too; a new one when
 *  it is busy with the previous mesh, whose answers would come too late. */
function openInWorker() {
  if (!state.worker || state.workerBusy || !state.workerReady) { startWorker(); return; }
  state.workerReady = false;
  state.worker.postMessage(state.source);
}

/** Keeps the file's pieces and named parts; lists the parts when there are several. */
function showParts(mesh) {
  state.pieces = mesh.face_pieces();
  state.faceParts = mesh.face_parts();
  state.pieceFaces = null;
  state.highlight = null;
  $('#unseeded').hidden = true;
  const parts = mesh.parts();
  $('#parts-section').hidden = parts.length < 2;
  $('#parts-title').textContent = `Parts (${parts.length})`;
  pieces.renderParts($('#parts'), parts, (i) => {
    checkpoint();
    state.faceParts.forEach((p, f) => { if (p === i) state.seeds.set(f, state.current); });
    paint(); seeded();
    say(`Seeded the part ${parts[i].name} as ${state.labels[state.current]}.`);
  });
}

/** After labels: says how many pieces no seed touched (they took their mirror image's or the nearest piece's label). */
function showUnseeded() {
  const ids = new Set(pieces.unseededPieces(state.pieces, [state.seeds, state.carried]));
  const total = new Set(state.pieces).size;
  state.unseededFaces = [...state.pieces.keys()].filter((f) => ids.has(state.pieces[f]));
  state.highlight = null;
  $('#show-unseeded').setAttribute('aria-pressed', 'false');
  $('#unseeded').hidden = ids.size === 0;
  $('#unseeded-text').textContent = `${ids.size} of ${total} pieces had no seed and took the label of their mirror image or the nearest piece: check them.`;
}

function segment() {
  if (state.seeds.size === 0 && state.carried.size === 0) { warn('Seed at least one face of each part first.'); return; }
  warn('');
  if (!state.workerReady) { state.pending = true; setProgress('spectrum', 0); $('#cancel').hidden = false; return; }
  state.pending = false;
  $('#cancel').hidden = false;
  state.started = performance.now();
  const faces = [...state.seeds.keys()];
  const carriedFaces = [...state.carried.keys()];
  state.workerBusy = true;
  const id = ++state.requestId;
  state.awaited = { id, seeds: new Map(state.seeds) };
  state.worker.postMessage({
    type: 'segment', id, faces, labels: faces.map((f) => state.seeds.get(f)), classes: state.labels.length, method: $('#method').value,
    carriedFaces, carriedLabels: carriedFaces.map((f) => state.carried.get(f)),
    transferred: state.transferred ?? [],
  });
}

/** How long the page waits after a click before labelling: clicks in quick succession, and
 *  the strokes of a drag, go together. */
const FOLLOW_DELAY_MS = 120;

/** Labels follow the seeds: after each change, once the clicks pause. */
function scheduleFollow(delay = FOLLOW_DELAY_MS) {
  clearTimeout(state.followTimer);
  state.followTimer = setTimeout(follow, delay);
}

/** Labels again after the seeds changed: only what the change contests is decided again, the
 *  labels on screen stay elsewhere (a transfer's correction goes through Segment's path). */
function follow() {
  if (!state.mesh || state.seeds.size === 0 || !state.workerReady) return;
  if (state.awaited) return; // its answer schedules the next one
  if (state.workerBusy) { scheduleFollow(); return; } // a transfer or Segment first
  if (state.carried.size > 0) { segment(); return; }
  if (state.result && state.resultSeeds && sameSeeds(state.resultSeeds, state.seeds)) return;
  state.started = performance.now();
  const faces = [...state.seeds.keys()];
  const shown = state.result && state.resultSeeds ? state.result : [];
  const before = shown.length ? [...state.resultSeeds.keys()] : [];
  state.workerBusy = true;
  const id = ++state.requestId;
  state.awaited = { id, seeds: new Map(state.seeds) };
  state.worker.postMessage({
    type: 'follow', id, faces, labels: faces.map((f) => state.seeds.get(f)),
    beforeFaces: before, beforeLabels: before.map((f) => state.resultSeeds.get(f)),
    shown: Uint32Array.from(shown), classes: state.labels.length, method: $('#method').value,
  });
}

function sameSeedsAsShown() {
  return state.resultSeeds && sameSeeds(state.resultSeeds, state.seeds);
}

function sameSeeds(a, b) {
  if (a.size !== b.size) return false;
  for (const [f, l] of a) if (b.get(f) !== l) return false;
  return true;
}

/** How long the faces a click changed stay lit. */
const FLASH_MS = 600;

/** Lights the faces whose label changed from `before` to `after` (#F each) for a moment. */
function flashChanges(before, after) {
  if (!before || before.length !== after.length) return;
  const changed = [];
  for (let f = 0; f < after.length; f++) if (before[f] !== after[f]) changed.push(f);
  if (changed.length === 0) return;
  state.flash = changed;
  state.lastFlash = changed.length;
  clearTimeout(state.flashTimer);
  state.flashTimer = setTimeout(() => { state.flash = null; paint(); }, FLASH_MS);
}

/** After the user's seeds changed: kept, and the labels follow. */
function seeded() {
  persist();
  scheduleFollow();
}

function exportLabels() {
  if (!state.result) { warn('Segment first: there are no labels to export yet.'); return; }
  download(state.mesh.labels_to_seg(state.result), `${baseName()}.seg`, 'text/plain');
  download(JSON.stringify({ labels: state.labels }, null, 2), `${baseName()}-labels.json`, 'application/json');
  state.dirty = false;
}

function download(bytes, name, type) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([bytes], { type }));
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

const baseName = () => (state.mesh.summary().file || 'mesh').replace(/\.[^.]*$/, '');

function exportGltf() {
  if (!state.result) { warn('Segment first: there are no labels to export yet.'); return; }
  const colors = Uint8Array.from(state.labels.flatMap((_, i) => labelColour(i)));
  download(state.mesh.export_glb(state.result, state.labels, colors), `${baseName()}-labelled.glb`, 'model/gltf-binary');
  state.dirty = false;
}

/** Seeds as the CLI's JSON, with input (file-order) face indices. */
function saveSeeds() {
  const faces = [...state.seeds.keys()];
  const input = state.mesh.input_faces_of(Uint32Array.from(faces));
  const seeds = faces.map((f, i) => ({ face: input[i], label: state.seeds.get(f) }));
  download(JSON.stringify({ labels: state.labels, seeds }, null, 2), `${baseName()}-seeds.json`, 'application/json');
}

function loadSeeds(text) {
  try {
    const data = JSON.parse(text);
    if (!Array.isArray(data.labels) || !Array.isArray(data.seeds) || data.labels.length < 1 || data.labels.length > MAX_LABELS) throw new Error(`expected {"labels": [...], "seeds": [{"face", "label"}]} with 1 to ${MAX_LABELS} labels`);
    const welded = state.mesh.welded_faces_of(Uint32Array.from(data.seeds.map((s) => s.face >>> 0)));
    const seeds = new Map();
    data.seeds.forEach((s, i) => { if (welded[i] !== 0xffffffff && s.label >= 0 && s.label < data.labels.length) seeds.set(welded[i], s.label); });
    if (seeds.size < data.seeds.length) warn(`${data.seeds.length - seeds.size} seeds refer to faces this mesh does not have and were skipped.`);
    checkpoint();
    state.labels = data.labels.map(String);
    state.seeds = seeds;
    state.result = null; state.resultSeeds = null;
    renderPalette(); renderResult(); paint(); seeded();
    say(`Loaded ${seeds.size} seeds.`);
  } catch (error) {
    warn(`Could not load the seeds: ${error.message}`);
  }
}

async function openFiles(fileList) {
  const files = [...fileList];
  if (files.length === 0) return;
  say(`Reading ${files.map((f) => f.name).join(', ')}…`);
  try {
    const contents = await Promise.all(files.map(async (f) => new Uint8Array(await f.arrayBuffer())));
    const names = files.map((f) => f.name);
    const opened = catalogue.framesOf(names, contents);
    if (opened.length > 1) { await frames.openCatalogue(opened); return; }
    const mesh = open_mesh(names, contents);
    await show(mesh, { type: 'open', names, contents });
    warn('');
    say(`Opened ${mesh.summary().file}.${unshownNote(mesh.summary())}`);
    frames.closeCatalogue();
  } catch (error) {
    // The mesh already on screen stays: a bad file must not cost the user their work.
    warn(`Could not open the file: ${error.message ?? error}`);
    say('');
  }
}

function wireControls() {
  const input = $('#file');
  $('#open').addEventListener('click', () => input.click());
  input.addEventListener('change', () => { openFiles(input.files); input.value = ''; });
  $('#frame').addEventListener('click', () => { state.view.frame_model(); draw(); });
  $('#segment').addEventListener('click', segment);
  $('#cancel').addEventListener('click', () => {
    if (state.importing) { templates.cancelImport(); return; }
    if (state.labelling) { state.labelling.cancel(); state.labelling = null; setProgress(null); $('#cancel').hidden = true; say('Cancelled: the frames labelled so far keep their labels.'); return; }
    state.requests++; startWorker(); setProgress(null); $('#cancel').hidden = true; say('Cancelled.');
  });
  $('#label-all').addEventListener('click', frames.labelAll);
  $('#export-all').addEventListener('click', frames.exportAll);
  $('#export-labels').addEventListener('click', exportLabels);
  $('#clear').addEventListener('click', () => { checkpoint(); state.seeds.clear(); state.carried.clear(); state.transferred = null; paint(); persist(); });
  $('#export-gltf').addEventListener('click', exportGltf);
  $('#save-template').addEventListener('click', templates.saveTemplate);
  $('#export-library').addEventListener('click', templates.exportTemplates);
  $('#import-library').addEventListener('click', () => $('#library-file').click());
  $('#library-file').addEventListener('change', () => { const f = $('#library-file').files[0]; $('#library-file').value = ''; if (f) templates.importTemplates(f); });
  $('#add-label').addEventListener('click', addLabel);
  const brush = $('#brush');
  const showBrush = () => { $('#brush-value').textContent = `${brush.value} px`; };
  brush.addEventListener('input', showBrush);
  $('#transfer').addEventListener('click', templates.labelFromTemplates);
  $('#show-unseeded').addEventListener('click', (e) => {
    const on = e.currentTarget.getAttribute('aria-pressed') !== 'true';
    e.currentTarget.setAttribute('aria-pressed', String(on));
    state.highlight = on ? state.unseededFaces : null;
    paint();
  });
  $('#save-seeds').addEventListener('click', saveSeeds);
  $('#load-seeds').addEventListener('click', () => $('#seeds-file').click());
  $('#seeds-file').addEventListener('change', async () => { const f = $('#seeds-file').files[0]; $('#seeds-file').value = ''; if (f) loadSeeds(await f.text()); });
  window.addEventListener('beforeunload', (e) => { if (state.dirty) { e.preventDefault(); e.returnValue = ''; } });
  window.addEventListener('keydown', (e) => {
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') { e.preventDefault(); if (e.shiftKey) restoreSeeds(state.redo, state.undo); else restoreSeeds(state.undo, state.redo); return; }
    if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y') { e.preventDefault(); restoreSeeds(state.redo, state.undo); return; }
    if ((e.key === 'PageDown' || e.key === 'PageUp') && state.catalogue.frames.length > 1) {
      e.preventDefault();
      const n = state.catalogue.frames.length;
      frames.selectFrame((state.catalogue.current + (e.key === 'PageDown' ? 1 : n - 1)) % n);
      return;
    }
    if (e.key === '[' || e.key === ']') {
      const brush = $('#brush');
      brush.value = String(Math.max(0, Math.min(60, Number(brush.value) + (e.key === ']' ? 2 : -2))));
      $('#brush-value').textContent = `${brush.value} px`;
      return;
    }
    const n = Number(e.key);
    if (n >= 1 && n <= state.labels.length && !e.target.closest('input, select')) { state.current = n - 1; renderPalette(); }
  });
  window.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
  window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
  window.addEventListener('drop', (e) => { e.preventDefault(); document.body.classList.remove('dragging'); openFiles(e.dataTransfer.files); });
}

frames.connect({ state, show, say, warn, setProgress, fingerprint, usableTemplates: templates.usableTemplates, download });
templates.connect({ state, say, warn, setProgress, download, awaitSpectrum });

async function main() {
  wireControls();
  renderPalette();
  templates.renderTemplates();
  say('Loading…');
  try {
    await init();
    const canvas = $('#view');
    canvas.width = Math.max(1, canvas.clientWidth * (window.devicePixelRatio || 1));
    canvas.height = Math.max(1, canvas.clientHeight * (window.devicePixelRatio || 1));
    state.view = await View.create(canvas);
    wireCanvas(state, { paint, checkpoint, persist: seeded, draw });
    await show(sample_frame(SAMPLE_RESOLUTION), { type: 'sample', resolution: SAMPLE_RESOLUTION });
    say('Sample frame loaded.');
    await frames.restoreCatalogue();
  } catch (error) {
    warn(`Lunette could not start: ${error.message ?? error}`);
  }
}

// For tests and scripts: where a face is on screen (CSS pixels), and the current state.
window.lunette = {
  screenPointOf(face) {
    const c = state.centroids, canvas = $('#view'), rect = canvas.getBoundingClientRect();
    const [u, v] = state.view.project(c[3 * face], c[3 * face + 1], c[3 * face + 2]);
    return { x: rect.left + u * rect.width, y: rect.top + v * rect.height };
  },
  seeds: () => [...state.seeds.entries()],
  /** Settles once every brush stroke so far is painted. */
  brushSettled: () => state.painting,
  result: () => state.result && [...state.result],
  /** The labels per input face, as "Export labels" writes them. */
  seg: () => state.result && state.mesh.labels_to_seg(state.result).trim().split('\n').map(Number),
  carried: () => [...state.carried.entries()],
  /** How many faces are highlighted (the pieces no seed touched, on request). */
  highlighted: () => state.highlight?.length ?? 0,
  /** The piece of each input face. */
  inputPieces: () => state.mesh.labels_to_seg(state.pieces).trim().split('\n').map(Number),
  /** Whether labels for the latest seeds are still to come. */
  following: () => state.awaited !== null || (state.resultSeeds !== null && !sameSeedsAsShown()),
  /** How many faces the last click changed (lit for a moment). */
  flashed: () => state.lastFlash ?? 0,
  /** Seconds from the last Segment or Label from templates to its labels. */
  lastSeconds: () => state.lastSeconds,
  /** Makes the worker run out of memory, as a mesh too large for this browser would. */
  exhaustWorkerMemory: () => state.worker.postMessage({ type: 'exhaust-memory' }),
  /** Replaces the segmentation worker by a fresh one, as Cancel does. */
  restartWorker: () => startWorker(),
  /** How many workers the last "Label from templates" carried templates on. */
  transferWorkers: () => state.transferWorkers,
  /** How many workers "Label from templates" carries on (undefined: one per core, up to four;
   *  the bench compares them). */
  shareTransfer: (workers) => { state.transferWorkersWanted = workers; },
  /** The next "Label from templates" runs its helper workers out of memory. */
  exhaustHelperMemory: () => { state.helperFault = true; },
  /** The next "Label all" runs frame `name`'s worker out of memory `times` times first. */
  exhaustCatalogueWorker: (name, times) => { state.catalogueFaults = { ...state.catalogueFaults, [name]: times }; },
  /** Milliseconds per orbit step and redraw, over `n` frames (ends with a GPU readback). */
  async benchFrames(n) {
    const start = performance.now();
    for (let i = 0; i < n; i++) { state.view.orbit(4, 0); state.view.render(); }
    await state.view.pick(1, 1);
    return (performance.now() - start) / n;
  },
};

main();
