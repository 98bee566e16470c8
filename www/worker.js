// The segmentation worker: the wasm core runs here so the page never freezes. Messages in:
// {type: 'open', names, contents} | {type: 'sample', resolution} | {type: 'segment', faces,
// labels, classes, method} | {type: 'transfer', template} | {type: 'exhaust-memory'} (the
// out-of-memory test). Messages out: progress, ready, labels, transferred, error.
import init, { SegmentSession, exhaust_memory } from './pkg/lunette.js';

let prepared = null;

function prepare(source) {
  return source.type === 'open'
    ? SegmentSession.open(source.names, source.contents, progress)
    : SegmentSession.sample(source.resolution, progress);
}
const ready = init();

function progress(stage, fraction) {
  postMessage({ type: 'progress', stage, fraction });
}

self.onmessage = async ({ data }) => {
  await ready;
  try {
    if (data.type === 'open' || data.type === 'sample') {
      prepared?.free();
      prepared = null;
      progress('spectrum', 0);
      prepared = prepare(data);
      postMessage({ type: 'ready', areas: prepared.areas() });
    } else if (data.type === 'transfer') {
      if (!prepared) throw new Error('the mesh is still being prepared');
      progress('template', 0);
      const template = prepare(data.template.source);
      progress('transfer', 0.5);
      const out = prepared.transfer_from(template, Uint32Array.from(data.template.result), data.template.labels.length);
      template.free();
      postMessage({ type: 'transferred', labels: out.labels, confidence: out.confidence, seedFaces: out.seedFaces, seedLabels: out.seedLabels, names: data.template.labels });
    } else if (data.type === 'exhaust-memory') {
      exhaust_memory();
    } else if (data.type === 'segment') {
      if (!prepared) throw new Error('the mesh is still being prepared');
      progress('labelling', 0.5);
      const labels = prepared.segment(Uint32Array.from(data.faces), Uint32Array.from(data.labels), data.classes, data.method);
      postMessage({ type: 'labels', labels, id: data.id });
    }
  } catch (error) {
    // A trap leaves the wasm instance unusable: say so and let the page start a fresh worker.
    const fatal = error instanceof WebAssembly.RuntimeError;
    postMessage({ type: 'error', message: String(error.message ?? error), fatal });
    if (fatal) self.close();
  }
};
