// The catalogue's panel: the list of frames opened together, selecting one, labelling all of
// them from the templates, exporting them as one zip, and the list across a reload. The page
// gives it what it shares (`connect`): its state and the helpers that show a mesh and talk.
import { open_mesh, zip_files } from './pkg/lunette.js';
import * as store from './store.js';
import * as catalogue from './catalogue.js';
import { labelColour } from './colours.js';

const $ = (selector) => document.querySelector(selector);
let state, show, say, warn, setProgress, fingerprint, usableTemplates, download;

/** The page's state and helpers: {state, show, say, warn, setProgress, fingerprint, usableTemplates, download}. */
export function connect(page) {
  ({ state, show, say, warn, setProgress, fingerprint, usableTemplates, download } = page);
}

export function renderCatalogue() {
  const { frames, current } = state.catalogue;
  $('#catalogue-section').hidden = frames.length < 2;
  const done = frames.filter((f) => f.status === 'labelled' || f.status === 'checked').length;
  $('#catalogue-title').textContent = `Frames (${done} of ${frames.length} labelled)`;
  catalogue.render($('#catalogue'), frames, current, selectFrame);
}

function saveCatalogue() {
  catalogue.save({ frames: state.catalogue.frames, current: state.catalogue.current });
}

export async function openCatalogue(frames) {
  state.labelling?.cancel();
  state.labelling = null;
  state.catalogue = { frames, current: -1 };
  renderCatalogue();
  await catalogue.saveFiles(frames);
  saveCatalogue();
  await selectFrame(0);
  say(`Opened ${frames.length} frames: "Label all from templates" labels them, Page Down / Page Up moves between them.`);
}

export function closeCatalogue() {
  if (state.catalogue.frames.length === 0) return;
  state.labelling?.cancel();
  state.labelling = null;
  state.catalogue = { frames: [], current: -1 };
  catalogue.clear();
  renderCatalogue();
}

/** Shows frame `i` of the catalogue with its seeds and labels; the frame on screen stays if it cannot be read. */
export async function selectFrame(i) {
  const frame = state.catalogue.frames[i];
  if (!frame) return;
  try {
    const mesh = open_mesh(frame.names, frame.contents);
    state.catalogue.current = i;
    await show(mesh, { type: 'open', names: frame.names, contents: frame.contents });
    frame.key = fingerprint();
    warn('');
  } catch (error) {
    Object.assign(frame, { status: 'failed', message: String(error.message ?? error) });
    warn(`Could not open ${frame.name}: ${frame.message}`);
  }
  renderCatalogue();
  saveCatalogue();
}

/** Changes frame `i`'s entry (status, …), shown and kept. */
function updateFrame(i, change) {
  const frame = state.catalogue.frames[i];
  if (!frame) return;
  Object.assign(frame, change);
  renderCatalogue();
  saveCatalogue();
}

/** Sets the shown frame's status in the catalogue, if it belongs to one. */
export function setFrameStatus(change) {
  updateFrame(state.catalogue.current, change);
}

export async function labelAll() {
  const { frames } = state.catalogue;
  const order = [...frames.keys()].filter((i) => frames[i].status === 'new' || frames[i].status === 'failed');
  if (order.length === 0) { say('Every frame is labelled already.'); return; }
  const templates = await usableTemplates();
  if (!templates) return;
  const names = [...templates[0].labels];
  let labelled = 0, failed = 0;
  // Frames labelled at once each report their own stage: the bar shows them all, and the text
  // the latest to report.
  const inFlight = new Map();
  const progress = (i, stage, fraction) => {
    if (stage === null) inFlight.delete(i); else inFlight.set(i, fraction);
    const share = (labelled + failed + [...inFlight.values()].reduce((a, b) => a + b, 0)) / order.length;
    if (stage !== null) setProgress(`${frames[i].name}: ${stage} (${labelled + failed} of ${order.length} done)`, share);
  };
  $('#cancel').hidden = false;
  state.labelling = catalogue.labelAll(frames, order, templates, {
    progress,
    labelled: async (i, data) => {
      labelled += 1;
      progress(i, null);
      const carried = [...data.seedFaces].map((f, k) => [f, data.seedLabels[k]]);
      await store.save(data.key, { labels: names, seeds: [], carried, transferred: [...data.labels], result: [...data.labels], uncertain: [...data.uncertainFaces] });
      updateFrame(i, { status: 'labelled', uncertain: data.uncertain, key: data.key });
      if (i === state.catalogue.current && state.mesh && fingerprint() === data.key) await selectFrame(i);
    },
    failed: (i, message) => {
      failed += 1;
      progress(i, null);
      updateFrame(i, { status: 'failed', message });
    },
    done: () => {
      state.labelling = null;
      setProgress(null); $('#cancel').hidden = true;
      say(`Labelled ${labelled} of ${order.length} frames from the templates${failed ? `; ${failed} could not be labelled (see the list)` : ''}.`);
    },
  }, state.catalogueFaults);
  state.catalogueFaults = {};
}

/** One zip of every labelled frame: `<name>-labelled.glb`, `<name>.seg`, and the label names. */
export async function exportAll() {
  const { frames } = state.catalogue;
  const stems = catalogue.stems(frames);
  const names = [], contents = [], labels = {}, missing = [];
  const encode = (text) => new TextEncoder().encode(text);
  for (const [i, frame] of frames.entries()) {
    const saved = frame.key && await store.load(frame.key);
    if (!saved?.result) { missing.push(frame.name); continue; }
    let mesh = null;
    try {
      mesh = open_mesh(frame.names, frame.contents);
      const result = Uint32Array.from(saved.result);
      const colors = Uint8Array.from(saved.labels.flatMap((_, k) => labelColour(k)));
      names.push(`${stems[i]}-labelled.glb`, `${stems[i]}.seg`);
      contents.push(mesh.export_glb(result, saved.labels, colors), encode(mesh.labels_to_seg(result)));
      labels[stems[i]] = saved.labels;
    } catch (error) {
      missing.push(`${frame.name} (${error.message ?? error})`);
    } finally {
      mesh?.free();
    }
  }
  if (names.length === 0) { warn('No frame is labelled yet: "Label all from templates" first.'); return; }
  names.push('labels.json');
  contents.push(encode(JSON.stringify({ frames: labels }, null, 2)));
  try {
    download(zip_files(names, contents), 'lunette-frames.zip', 'application/zip');
    state.dirty = false;
    say(`Exported ${Object.keys(labels).length} frames${missing.length ? `; not labelled yet: ${missing.join(', ')}` : ''}.`);
  } catch (error) {
    warn(`Could not export: ${error.message ?? error}`);
  }
}

/** A catalogue open before a reload comes back, on the frame that was shown. */
export async function restoreCatalogue() {
  const saved = await catalogue.load();
  if (!saved?.frames || saved.frames.length < 2) return;
  state.catalogue = { frames: saved.frames, current: -1 };
  renderCatalogue();
  await selectFrame(Math.min(Math.max(0, saved.current ?? 0), saved.frames.length - 1));
}
