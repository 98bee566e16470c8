// The page's workers: the wasm core runs here so the page never freezes. One worker segments;
// a second computes the spectrum in the background so that a Segment never waits for it.
// Messages in: {type: 'open', names, contents} | {type: 'sample', resolution} (prepare a mesh) |
// {type: 'spectrum', source} (the spectrum worker: prepare `source`, compute its spectrum, post
// it, done) | {type: 'set-spectrum', values, vectors} | {type: 'segment', faces, labels,
// carriedFaces, carriedLabels, transferred, classes, method, id} | {type: 'follow', faces, labels,
// beforeFaces, beforeLabels, shown, classes, method, id} (labels after a click, the rest kept) |
// {type: 'transfer', templates, key,
// classes} (templates left out: those of the last transfer, if its key is the same) |
// {type: 'exhaust-memory'} (the out-of-memory test) | {type: 'catalogue-templates', templates,
// classes} then {type: 'label-frame', index, source} per frame (a catalogue's worker) |
// {type: 'export-library', templates, labels} | {type: 'import-library', bytes} (a library file's).
// "Label from templates" on several workers: 'transfer' with helperFrom (the first template the
// helpers carry) posts transfer-rule, then waits for {type: 'carried-share', ...} (a helper's,
// forwarded) or {type: 'carry-rest', from, to} (a helper failed) until the library is covered;
// each helper gets {type: 'prepare-share', source, spectrum, templates, key, classes, first,
// total} then {type: 'carry-share', rule}.
// Messages out: progress, carrying, ready, spectrum, labels, transfer-rule, transferred,
// carried-share, frame-labelled, library-file, library-template, library-imported, error.
import init, { CarriedShare, SegmentSession, TemplateLibrary, TemplateSetFile, exhaust_memory } from './pkg/lunette.js';
import { fingerprintOf } from './store.js';
import { uncertainMask, uncertainPercent } from './confidence.js';

let prepared = null;
const ready = init();

function prepare(source) {
  return source.type === 'open' ? SegmentSession.open(source.names, source.contents) : SegmentSession.sample(source.resolution);
}

function progress(stage, fraction) {
  postMessage({ type: 'progress', stage, fraction });
}

/** A prepared mesh with its spectrum: the one given, or computed now. */
function withSpectrum(mesh, spectrum, stage) {
  if (spectrum && !mesh.has_spectrum()) mesh.set_spectrum(spectrum.values, spectrum.vectors);
  if (!mesh.has_spectrum()) mesh.compute_spectrum((_, fraction) => progress(stage, fraction));
  return mesh;
}

function spectrumOf(source) {
  const mesh = withSpectrum(prepare(source), null, 'spectrum');
  const values = Float64Array.from(mesh.spectrum_values());
  const vectors = Float64Array.from(mesh.spectrum_vectors());
  mesh.free();
  postMessage({ type: 'spectrum', values, vectors }, [values.buffer, vectors.buffer]);
}

/** A library of `templates` ({name, source, spectrum, result}), each prepared with its spectrum. */
function templateLibrary(templates, classes) {
  const library = new TemplateLibrary(classes);
  templates.forEach((t, i) => {
    const stage = `template ${i + 1} of ${templates.length} (${t.name})`;
    progress(stage, 0);
    library.add(withSpectrum(prepare(t.source), t.spectrum, stage), Uint32Array.from(t.result));
  });
  return library;
}

/** The library of the last transfer and the template ids it was made of: staff label frame
 *  after frame from one library, which is prepared once. */
let transferLibrary = null;
let transferKey = null;

function transfer({ templates, key, classes, helperFrom, request }) {
  if (!prepared) throw new Error('the mesh is still being prepared');
  if (!templates && key !== transferKey) throw new Error('the templates are no longer prepared: label from them again');
  if (templates) {
    transferLibrary?.free();
    transferLibrary = null;
    transferKey = null;
    transferLibrary = templateLibrary(templates, classes);
    transferKey = key;
  }
  withSpectrum(prepared, null, 'spectrum');
  const n = transferLibrary.len();
  const announce = announcer(n);
  if (!(helperFrom > 0 && helperFrom < n)) {
    postTransferred(prepared.transfer_from(transferLibrary, announce), key);
    return;
  }
  const rule = prepared.transfer_rule(transferLibrary);
  postMessage({ type: 'transfer-rule', rule, request });
  pending?.shares.forEach((share) => share.free());
  pending = null;
  const own = prepared.carry_share(transferLibrary, 0, helperFrom, 0, rule, announce);
  pending = { request, key, rule, shares: [own] };
  finishShared();
}

/** Tells the page, before template i of `of` is carried, that it is. */
const announcer = (of, request) => (i) => postMessage({ type: 'carrying', template: i, of, request });

function postTransferred(out, key) {
  postMessage({ type: 'transferred', labels: out.labels, confidence: out.confidence, seedFaces: out.seedFaces, seedLabels: out.seedLabels, templates: transferLibrary.len(), key });
}

/** "Label from templates" on several workers: this one's share of the library and the helpers'
 *  as they arrive (or as this worker carries a failed helper's), joined once they cover it. */
let pending = null;

function addShare(request, first, carry) {
  if (pending?.request !== request || pending.shares.some((s) => s.first() === first)) return;
  pending.shares.push(carry());
  finishShared();
}

function carriedShare({ request, first, count, rule, classes, sums }) {
  addShare(request, first, () => new CarriedShare(first, count, rule, classes, sums));
}

function carryRest({ request, from, to }) {
  const n = transferLibrary.len();
  addShare(request, from, () => prepared.carry_share(transferLibrary, from, to, 0, pending.rule, announcer(n)));
}

function finishShared() {
  const carried = pending?.shares.reduce((sum, s) => sum + s.count(), 0);
  if (carried !== transferLibrary.len()) return;
  const { shares, key } = pending;
  pending = null;
  shares.sort((a, b) => a.first() - b.first());
  const [own, ...rest] = shares;
  postTransferred(prepared.transfer_carried(transferLibrary, rest.reduce((all, share) => all.join(share), own)), key);
}

/** The helper's side: the open frame and the library's templates from `first` on, prepared
 *  while the segmentation worker prepares its own; carried once that worker names the rule. */
let helper = { key: null, library: null, mesh: null, request: null, first: 0, total: 0, classes: 0 };

function prepareShare({ request, source, spectrum, templates, key, classes, first, total, exhaust }) {
  if (exhaust) exhaust_memory();
  helper.mesh?.free();
  helper.mesh = null;
  helper.request = null;
  if (templates) {
    helper.library?.free();
    helper.library = null;
    helper.key = null;
    helper.library = templateLibrary(templates, classes);
    helper.key = key;
  }
  if (key !== helper.key) throw new Error('the helper lost its templates');
  helper.mesh = withSpectrum(prepare(source), spectrum, 'spectrum');
  Object.assign(helper, { request, first, total, classes });
}

function carryShare({ request, rule }) {
  if (helper.request !== request) return;
  const announce = announcer(helper.total, request);
  const share = helper.mesh.carry_share(helper.library, 0, helper.library.len(), helper.first, rule, announce);
  const sums = Float64Array.from(share.sums());
  const message = { type: 'carried-share', request, first: share.first(), count: share.count(), rule: share.rule(), classes: helper.classes, sums };
  share.free();
  postMessage(message, [sums.buffer]);
}

/** The catalogue's templates, prepared once for every frame it labels. */
let catalogueLibrary = null;

function catalogueTemplates({ templates, classes }) {
  catalogueLibrary?.free();
  catalogueLibrary = null;
  catalogueLibrary = templateLibrary(templates, classes);
}

/** Labels one frame of a catalogue from its templates; the previous frame is freed first. */
function labelFrame({ index, source }) {
  prepared?.free();
  prepared = null;
  progress('reading', 0);
  prepared = prepare(source);
  const out = prepared.transfer_from(catalogueLibrary, (i, n) => progress(`labelling: template ${i + 1} of ${n}`, i / n));
  postMessage({
    type: 'frame-labelled', index, key: fingerprintOf(prepared.summary()), labels: out.labels,
    uncertainFaces: uncertainMask(out.confidence), seedFaces: out.seedFaces, seedLabels: out.seedLabels,
    uncertain: uncertainPercent(prepared.areas(), out.confidence),
  });
}

/** The library's `templates` ({name, source, result}) over `labels` as one template set file. */
function exportLibrary({ templates, labels }) {
  const set = new TemplateSetFile(labels);
  try {
    templates.forEach((t, i) => {
      progress(`template ${i + 1} of ${templates.length} (${t.name})`, i / templates.length);
      const result = Uint32Array.from(t.result);
      if (t.source.type === 'sample') set.add_sample(t.name, t.source.resolution, result);
      else set.add(t.name, t.source.names, t.source.contents, result);
    });
    const bytes = set.to_zip();
    postMessage({ type: 'library-file', bytes }, [bytes.buffer]);
  } finally {
    set.free();
  }
}

/** Each template of a set file, as the library keeps it (its spectrum computed here, once). */
function importLibrary({ bytes }) {
  const set = TemplateSetFile.read(new Uint8Array(bytes));
  try {
    const labels = set.labels();
    for (let i = 0; i < set.len(); i++) {
      const name = set.name(i);
      const names = set.file_names(i);
      const { mesh, labels: result } = set.open(i);
      try {
        const stage = `template ${i + 1} of ${set.len()} (${name})`;
        withSpectrum(mesh, null, stage);
        const spectrum = { values: Float64Array.from(mesh.spectrum_values()), vectors: Float64Array.from(mesh.spectrum_vectors()) };
        const source = { type: 'open', names, contents: set.file_contents(i) };
        postMessage({ type: 'library-template', template: { name, file: names[0], faces: result.length, labels, result: Array.from(result), source, spectrum } });
      } finally {
        mesh.free();
      }
    }
    postMessage({ type: 'library-imported', count: set.len() });
  } finally {
    set.free();
  }
}

function segment(data) {
  if (!prepared) throw new Error('the mesh is still being prepared');
  progress('labelling', 0.5);
  const u32 = (a) => Uint32Array.from(a ?? []);
  const labels = prepared.segment(u32(data.faces), u32(data.labels), data.classes, data.method, u32(data.carriedFaces), u32(data.carriedLabels), u32(data.transferred));
  postMessage({ type: 'labels', labels, id: data.id });
}

/** Labels after a click: only what the changed seeds contest is decided again (`follow`). */
function follow(data) {
  if (!prepared) throw new Error('the mesh is still being prepared');
  const u32 = (a) => Uint32Array.from(a ?? []);
  const labels = prepared.follow(u32(data.faces), u32(data.labels), u32(data.beforeFaces), u32(data.beforeLabels), u32(data.shown), data.classes, data.method);
  postMessage({ type: 'labels', labels, id: data.id, follow: true });
}

self.onmessage = async ({ data }) => {
  await ready;
  try {
    if (data.type === 'open' || data.type === 'sample') {
      prepared?.free();
      prepared = null;
      prepared = prepare(data);
      postMessage({ type: 'ready', areas: prepared.areas() });
    } else if (data.type === 'spectrum') spectrumOf(data.source);
    else if (data.type === 'set-spectrum') {
      if (prepared && !prepared.has_spectrum()) prepared.set_spectrum(data.values, data.vectors);
    } else if (data.type === 'transfer') transfer(data);
    else if (data.type === 'carried-share') carriedShare(data);
    else if (data.type === 'carry-rest') carryRest(data);
    else if (data.type === 'prepare-share') prepareShare(data);
    else if (data.type === 'carry-share') carryShare(data);
    else if (data.type === 'segment') segment(data);
    else if (data.type === 'follow') follow(data);
    else if (data.type === 'exhaust-memory') exhaust_memory();
    else if (data.type === 'catalogue-templates') catalogueTemplates(data);
    else if (data.type === 'label-frame') labelFrame(data);
    else if (data.type === 'export-library') exportLibrary(data);
    else if (data.type === 'import-library') importLibrary(data);
  } catch (error) {
    // A trap leaves the wasm instance unusable: say so and let the page start a fresh worker.
    const fatal = error instanceof WebAssembly.RuntimeError;
    postMessage({ type: 'error', message: String(error.message ?? error), fatal, during: data.type });
    if (fatal) self.close();
  }
};
