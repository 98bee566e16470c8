// The template library as one file: "Export library" writes the library's templates as a
// template set (the file `lunette train` makes and `lunette transfer --templates` reads);
// "Import library" reads one, each template's spectrum computed once. Each runs in a worker of
// its own, so the page and its segmentation worker go on meanwhile.

/** Runs `message` in a fresh worker; `hooks.message(data)` gets what it posts back (true when it
 *  is done), `hooks.failed(message)` an error. Returns {cancel()}. */
function inWorker(message, hooks, transfer = []) {
  const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  const stop = () => worker.terminate();
  worker.onmessage = ({ data }) => {
    if (data.type === 'error') { stop(); hooks.failed(data.message); } else if (hooks.message(data)) stop();
  };
  worker.onerror = (e) => { e.preventDefault?.(); stop(); hooks.failed(e.message ?? 'the worker stopped'); };
  worker.postMessage(message, transfer);
  return { cancel: stop };
}

/** The template set of `templates` (the library's, sharing their label names): a promise of its
 *  bytes. `progress(stage, fraction)`. */
export function exportLibrary(templates, progress) {
  return new Promise((resolve, reject) => {
    const message = { type: 'export-library', labels: templates[0].labels, templates: templates.map(({ name, source, result }) => ({ name, source, result })) };
    inWorker(message, {
      message(data) {
        if (data.type === 'progress') progress(data.stage, data.fraction);
        else if (data.type === 'library-file') { resolve(data.bytes); return true; }
        return false;
      },
      failed: (m) => reject(new Error(m)),
    });
  });
}

/** Reads the set file `bytes`: `hooks.template(t)` for each template as the library keeps it
 *  ({name, file, faces, labels, result, source, spectrum}, awaited in order), then
 *  `hooks.done(count)`; `hooks.progress(stage, fraction)`, `hooks.failed(message)`.
 *  Returns {cancel()}: the templates read so far stay. */
export function importLibrary(bytes, hooks) {
  let saved = Promise.resolve();
  return inWorker({ type: 'import-library', bytes }, {
    message(data) {
      if (data.type === 'progress') hooks.progress(data.stage, data.fraction);
      else if (data.type === 'library-template') saved = saved.then(() => hooks.template(data.template));
      else if (data.type === 'library-imported') { saved.then(() => hooks.done(data.count), (e) => hooks.failed(e.message ?? String(e))); return true; }
      return false;
    },
    failed: hooks.failed,
  }, [bytes]);
}
