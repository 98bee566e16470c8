// A catalogue: many frames opened at once, labelled two at a time from the template library by
// workers of their own (each holds one frame and the templates at a time, never every frame's
// spectrum), reviewed one by one and exported as one zip. The list and each frame's files are
// kept in IndexedDB; each frame's labels live under its fingerprint, as a single frame's do.
import * as store from './store.js';

const KEY = 'catalogue';
/** The frames' files, kept apart: written once when opened, not at every change of status. */
const FILES = 'catalogue-files';
const MESH = /\.(gltf|glb|off|obj|stl|ply)$/i;
/** Files a mesh may refer to (glTF buffers and images, OBJ materials): they go with every frame. */
const COMPANION = /\.(bin|png|jpe?g|webp|ktx2|mtl)$/i;

/** Groups dropped files into frames: one per mesh file, each with the companion files. */
export function framesOf(names, contents) {
  const companions = names.map((n, i) => [n, i]).filter(([n]) => COMPANION.test(n) && !MESH.test(n));
  return names.map((n, i) => [n, i]).filter(([n]) => MESH.test(n)).map(([name, i]) => ({
    name,
    names: [name, ...companions.map(([n]) => n)],
    contents: [contents[i], ...companions.map(([, j]) => contents[j])],
    status: 'new',
  }));
}

/** Zip names per frame: the file's stem, made unique ("scene", "scene-2") as folders are flattened. */
export function stems(frames) {
  const seen = new Map();
  return frames.map((f) => {
    const stem = f.name.replace(/\.[^.]*$/, '') || 'mesh';
    const n = (seen.get(stem) ?? 0) + 1;
    seen.set(stem, n);
    return n === 1 ? stem : `${stem}-${n}`;
  });
}

/** What the list says of a frame. */
export function statusText(frame) {
  if (frame.status === 'labelled') return `labelled, ${frame.uncertain ?? 0} % uncertain`;
  if (frame.status === 'failed') return `failed: ${frame.message}`;
  return frame.status;
}

/** Keeps the frames' files ({names, contents} each), in the list's order. */
export const saveFiles = (frames) => store.save(FILES, frames.map(({ names, contents }) => ({ names, contents })));
/** Keeps the list ({frames, current}) without the files. */
export const save = ({ frames, current }) => store.save(KEY, { current, frames: frames.map(({ names, contents, ...rest }) => rest) });
/** The list kept, with its files; undefined if either is missing. */
export async function load() {
  const [saved, files] = await Promise.all([store.load(KEY), store.load(FILES)]);
  if (!saved?.frames || files?.length !== saved.frames.length) return undefined;
  return { current: saved.current, frames: saved.frames.map((f, i) => ({ ...f, ...files[i] })) };
}
export const clear = () => Promise.all([store.remove(KEY), store.remove(FILES)]);

/** Renders `frames` into `ul`; `current` is marked, a click calls `onSelect(index)`. */
export function render(ul, frames, current, onSelect) {
  ul.replaceChildren(...frames.map((frame, i) => {
    const li = document.createElement('li');
    li.setAttribute('aria-current', String(i === current));
    li.dataset.status = frame.status;
    const name = document.createElement('button');
    name.type = 'button';
    name.className = 'name';
    name.textContent = frame.name;
    name.addEventListener('click', () => onSelect(i));
    const status = document.createElement('span');
    status.className = 'status';
    status.textContent = statusText(frame);
    li.append(name, status);
    return li;
  }));
}

/** Frames labelled at once, each in a worker of its own: two nearly halve a catalogue's time on
 *  two cores or more (docs/transfer.md, 2026-12-20), and hold two frames' spectra at most. */
const LANES = 2;

/**
 * Labels `frames[i]` for each index of `order` from `templates`, in up to `LANES` workers
 * (fewer on a one-core machine), each taking the next frame when it is done with one.
 * `hooks`: progress(frame index, stage, fraction), labelled(frame index, result), failed(frame
 * index, message), done() once every frame is labelled or failed. A worker that dies is
 * replaced and its frame tried once more; a frame that kills it twice (too large for this
 * browser) fails and the others go on. `faults` (for tests): frame name → how many times its
 * worker is made to run out of memory first.
 * Returns {cancel()}.
 */
export function labelAll(frames, order, templates, hooks, faults = {}) {
  const exhaust = new Map(Object.entries(faults));
  const classes = templates[0].labels.length;
  const workers = new Set();
  let taken = 0;
  let running = 0;
  let cancelled = false;
  const lanes = Math.max(1, Math.min(LANES, order.length, navigator.hardwareConcurrency || 1));

  /** One worker's loop: a frame, then the next not yet taken, until none is left. */
  function lane() {
    let worker = null;
    let frame;
    let retried = false;
    running += 1;
    const send = () => {
      const { name, names, contents } = frames[frame];
      if (exhaust.get(name) > 0) { exhaust.set(name, exhaust.get(name) - 1); worker.postMessage({ type: 'exhaust-memory' }); return; }
      worker.postMessage({ type: 'label-frame', index: frame, source: { type: 'open', names, contents } });
    };
    const next = () => {
      if (cancelled) return;
      retried = false;
      if (taken >= order.length) { stop(); return; }
      frame = order[taken++];
      send();
    };
    const stop = () => {
      worker.terminate();
      workers.delete(worker);
      running -= 1;
      if (running === 0) hooks.done();
    };
    const died = (message) => {
      worker.terminate();
      workers.delete(worker);
      if (cancelled) return;
      start();
      if (!retried) { retried = true; send(); return; }
      hooks.failed(frame, `too large for this browser (${message})`);
      next();
    };
    const start = () => {
      worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
      workers.add(worker);
      worker.onmessage = ({ data }) => {
        if (data.type === 'progress') hooks.progress(frame, data.stage, data.fraction);
        else if (data.type === 'frame-labelled') Promise.resolve(hooks.labelled(data.index, data)).finally(next);
        else if (data.type === 'error' && data.fatal) died(data.message);
        else if (data.type === 'error') { hooks.failed(frame, data.message); next(); }
      };
      worker.onerror = (e) => { e.preventDefault?.(); died(e.message ?? 'the worker stopped'); };
      worker.postMessage({ type: 'catalogue-templates', templates, classes });
    };
    start();
    next();
  }

  if (order.length === 0) hooks.done();
  else for (let k = 0; k < lanes; k += 1) lane();
  return { cancel() { cancelled = true; workers.forEach((w) => w.terminate()); } };
}
