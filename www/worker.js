// The segmentation worker: the wasm core runs here so the page never freezes. Messages in:
// {type: 'open', names, contents} | {type: 'sample', resolution} | {type: 'segment', faces,
// labels, classes, method}. Messages out: progress, ready, labels, error.
import init, { SegmentSession } from './pkg/lunette.js';

let session = null;
const ready = init();

function progress(stage, fraction) {
  postMessage({ type: 'progress', stage, fraction });
}

self.onmessage = async ({ data }) => {
  await ready;
  try {
    if (data.type === 'open' || data.type === 'sample') {
      session?.free();
      session = null;
      progress('spectrum', 0);
      session = data.type === 'open'
        ? SegmentSession.open(data.names, data.contents, progress)
        : SegmentSession.sample(data.resolution, progress);
      postMessage({ type: 'ready', areas: session.areas() });
    } else if (data.type === 'segment') {
      if (!session) throw new Error('the mesh is still being prepared');
      progress('labelling', 0.5);
      const labels = session.segment(Uint32Array.from(data.faces), Uint32Array.from(data.labels), data.classes, data.method);
      postMessage({ type: 'labels', labels, id: data.id });
    }
  } catch (error) {
    postMessage({ type: 'error', message: String(error.message ?? error) });
  }
};
