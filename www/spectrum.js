// The open mesh's spectrum, computed by a worker of its own so that the segmentation worker
// never waits for it: the default Segment does not need it, transfer does.

export class SpectrumJob {
  /** Starts computing the spectrum of `source` (a worker 'open' or 'sample' message);
   *  `onProgress(fraction)` while it runs. */
  constructor(source, onProgress) {
    this.worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    /** The mesh it is the spectrum of: a spectrum is only ever given to that mesh's worker. */
    this.source = source;
    /** {values, vectors} once computed, else null. */
    this.result = null;
    /** Settles with {values, vectors}, or with an Error naming what went wrong. */
    this.ready = new Promise((resolve, reject) => {
      const fail = (message) => { this.cancel(); reject(new Error(`the spectrum could not be computed (${message})`)); };
      this.worker.onmessage = ({ data }) => {
        if (data.type === 'progress') onProgress(data.fraction);
        else if (data.type === 'spectrum') {
          this.result = { values: data.values, vectors: data.vectors };
          this.cancel();
          resolve(this.result);
        } else if (data.type === 'error') fail(data.message);
      };
      this.worker.onerror = (e) => fail(e.message ?? 'the worker stopped');
    });
    this.ready.catch(() => {});
    this.worker.postMessage({ type: 'spectrum', source });
  }

  /** Stops the work (a new mesh was opened); a result already there stays. */
  cancel() {
    this.worker.terminate();
  }
}
