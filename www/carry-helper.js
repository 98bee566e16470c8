// "Label from templates" on several cores: helper workers carry the library's later templates
// while the segmentation worker carries the first ones, and send their shares there to be
// joined. Helpers are kept between transfers with their templates prepared, as the segmentation
// worker keeps its own; one is stopped on Cancel and when it fails (the segmentation worker
// then carries its share too).

/** At most this many workers carry one library: each holds the open frame and its share of
 *  the templates, and a shop's library is a few dozen frames. */
const MOST_WORKERS = 4;

/** A library of `n` templates cut into one share per worker, [from, to) each, the segmentation
 *  worker's first: one per core up to `MOST_WORKERS` (or `workers`, if given), none empty. */
export function transferShares(n, workers) {
  const count = Math.max(1, Math.min(workers ?? Math.min(navigator.hardwareConcurrency ?? 1, MOST_WORKERS), n));
  return Array.from({ length: count }, (_, i) => [Math.floor((i * n) / count), Math.floor(((i + 1) * n) / count)]);
}

export class CarryHelper {
  constructor() {
    this.worker = null;
    /** The library (template ids) it holds prepared, and the transfer it works for. */
    this.key = null;
    this.request = null;
    /** Whether a share is being prepared or carried. */
    this.busy = false;
  }

  holds(key) {
    return this.worker !== null && this.key === key;
  }

  /** Prepares the frame `source` (with its `spectrum`) and the library's templates from `first`
   *  on (`templates`, or null for those it holds); `on`: {carrying(i, n), share(message),
   *  failed(message)}; `exhaust` (tests) runs it out of memory instead. */
  start({ request, source, spectrum, key, templates, classes, first, total, exhaust }, on) {
    this.worker ??= new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    Object.assign(this, { key, request, busy: true });
    const fail = (message) => { const mine = this.request === request; this.stop(); if (mine) on.failed(message); };
    this.worker.onmessage = ({ data }) => {
      if (data.request !== undefined && data.request !== this.request) return;
      if (data.type === 'carrying') on.carrying(data.template, data.of);
      else if (data.type === 'carried-share') { this.busy = false; on.share(data); }
      else if (data.type === 'error') fail(data.message);
    };
    this.worker.onerror = (e) => fail(e.message ?? 'the worker stopped');
    this.worker.postMessage({ type: 'prepare-share', request, source, spectrum, key, templates, classes, first, total, exhaust });
  }

  /** Carries the prepared share by `rule`, the one the segmentation worker resolved. */
  carry(request, rule) {
    if (request === this.request) this.worker?.postMessage({ type: 'carry-share', request, rule });
  }

  stop() {
    this.worker?.terminate();
    Object.assign(this, { worker: null, key: null, request: null, busy: false });
  }
}
