// The template library's panel: saving the open frame as a template, the list (rename, remove),
// labelling the open frame from the library, and the library as one file (export, import). The
// page gives it what it shares (`connect`): its state and the helpers that talk and download.
import * as library from './templates.js';
import { exportLibrary, importLibrary } from './library-file.js';
import { CarryHelper, transferShares } from './carry-helper.js';

const $ = (selector) => document.querySelector(selector);
let state, say, warn, setProgress, download, awaitSpectrum;

/** The page's state and helpers: {state, say, warn, setProgress, download, awaitSpectrum}. */
export function connect(page) {
  ({ state, say, warn, setProgress, download, awaitSpectrum } = page);
}

export async function saveTemplate() {
  if (!state.result) { warn('Segment first: a template needs labels.'); return; }
  const { mesh, result, labels, source } = state;
  const file = mesh.summary().file;
  // The save goes on if another mesh is opened meanwhile: its spectrum job is kept for it.
  const job = state.spectrum;
  job.keep = true;
  try {
    say(`Saving ${file} as a template…`);
    state.awaitingSpectrum = true;
    const spectrum = await job.ready.finally(() => { state.awaitingSpectrum = false; });
    setProgress(null);
    await library.add({ name: file, file, faces: result.length, labels: [...labels], result: [...result], source, spectrum });
    await renderTemplates();
    say(`Saved ${file} as a template (${$('#templates').children.length} in the library).`);
  } catch (error) {
    setProgress(null);
    warn(`Could not save the template: ${error.message ?? error}`);
  }
}

/** The library's templates whole, or null (and a message) when there are none or they disagree. */
export async function usableTemplates() {
  return (await usableEntries()) ? library.loadAll() : null;
}

/** The library's list, or null (and a message) when it is empty or its labels disagree. */
export async function usableEntries() {
  const templates = await library.list();
  if (templates.length === 0) { warn('No template yet: segment a frame and press "Save as template" first.'); return null; }
  const names = JSON.stringify(templates[0].labels);
  const odd = templates.filter((t) => JSON.stringify(t.labels) !== names);
  if (odd.length > 0) {
    warn(`The templates must name the same labels: ${templates[0].name} has ${templates[0].labels.join(', ')}, but ${odd.map((t) => `${t.name} has ${t.labels.join(', ')}`).join('; ')}. Remove or relabel one.`);
    return null;
  }
  warn('');
  return templates;
}

export async function labelFromTemplates() {
  const entries = await usableEntries();
  if (!entries) return;
  $('#cancel').hidden = false;
  state.started = performance.now();
  const request = ++state.requests;
  try {
    await awaitSpectrum();
  } catch (error) {
    setProgress(null); $('#cancel').hidden = true; warn(error.message); return;
  }
  if (request !== state.requests) return;
  state.transferNames = [...entries[0].labels];
  setProgress('templates', 0);
  // The workers keep the templates of their last transfer prepared: they are sent only when
  // the library changed since, or the worker is new.
  const key = entries.map((e) => e.id).join(' ');
  const shares = transferShares(entries.length, state.transferWorkersWanted);
  const helpers = shares.slice(1).map(([from, to], i) => ({ from, to, key: `${key} @${from}-${to}`, helper: (state.helpers[i] ??= new CarryHelper()) }));
  state.helpers.splice(helpers.length).forEach((h) => h.stop());
  const workerHolds = state.workerTemplates === key;
  const needed = !workerHolds || helpers.some((h) => !h.helper.holds(h.key));
  const templates = needed ? await library.loadAll() : null;
  if (request !== state.requests) return;
  const classes = entries[0].labels.length;
  state.carrying = new Set();
  state.transferWorkers = shares.length;
  state.workerTemplates = null;
  state.workerBusy = true;
  const helperFrom = shares.length > 1 ? shares[1][0] : 0;
  state.worker.postMessage({ type: 'transfer', templates: workerHolds ? null : templates, key, classes, helperFrom, request });
  const exhaust = state.helperFault;
  state.helperFault = false;
  for (const { from, to, key: shareKey, helper } of helpers) {
    helper.start({
      request, source: state.source, spectrum: state.spectrum.result, key: shareKey, classes, first: from, total: entries.length,
      templates: helper.holds(shareKey) ? null : templates.slice(from, to), exhaust,
    }, {
      carrying: showCarrying,
      share: (share) => state.worker.postMessage({ ...share, type: 'carried-share' }, [share.sums.buffer]),
      failed: () => state.worker.postMessage({ type: 'carry-rest', request, from, to }),
    });
  }
}

/** The bar while templates are carried: how many of the library's have been started, by
 *  any worker. */
export function showCarrying(template, of) {
  state.carrying?.add(template);
  const started = state.carrying?.size ?? template + 1;
  setProgress(`transfer: template ${started} of ${of}`, (started - 1) / of);
}

/** "Export library": the library's templates as one file, downloaded. */
export async function exportTemplates() {
  const templates = await usableTemplates();
  if (!templates) return;
  try {
    say(`Writing ${templates.length} templates to one file…`);
    const bytes = await exportLibrary(templates, setProgress);
    setProgress(null);
    download(bytes, 'lunette-templates.zip', 'application/zip');
    say(`Exported ${templates.length} templates as lunette-templates.zip ("Import library" reads it, as does lunette transfer --templates).`);
  } catch (error) {
    setProgress(null);
    warn(`Could not export the library: ${error.message ?? error}`);
  }
}

/** "Import library": adds each template of a library file, its spectrum computed once. */
export async function importTemplates(file) {
  const bytes = await file.arrayBuffer();
  let count = 0, held = 0;
  const finish = () => { state.importing = null; setProgress(null); $('#cancel').hidden = true; };
  $('#cancel').hidden = false;
  say(`Importing the templates of ${file.name}…`);
  state.importing = importLibrary(bytes, {
    progress: setProgress,
    async template(t) {
      // Importing the same file twice keeps each template once.
      if (await library.holds(t)) { held += 1; return; }
      await library.add(t); count += 1; await renderTemplates();
    },
    done() {
      finish();
      const already = held ? `; ${held} already there, kept once` : '';
      say(`Imported ${count} templates from ${file.name} (${$('#templates').children.length} in the library${already}).`);
    },
    failed(message) { finish(); warn(`${file.name}: ${message}${count ? ` (the ${count} templates before it were imported)` : ''}`); },
  });
  state.importing.done = () => count;
}

export function cancelImport() {
  const count = state.importing.done();
  state.importing.cancel();
  state.importing = null;
  setProgress(null);
  $('#cancel').hidden = true;
  say(`Import cancelled: ${count} templates were imported.`);
}

export async function renderTemplates() {
  const entries = await library.list();
  $('#templates-title').textContent = entries.length ? `Templates (${entries.length})` : 'Templates';
  library.render($('#templates'), entries, {
    onRename: async (e) => {
      const name = window.prompt('Template name', e.name);
      if (name && name.trim()) { await library.rename(e.id, name.trim()); await renderTemplates(); }
    },
    onRemove: async (e) => {
      if (!window.confirm(`Remove the template ${e.name} from this browser?`)) return;
      await library.remove(e.id);
      await renderTemplates();
      say(`Removed the template ${e.name}.`);
    },
  });
}
