// "Label from templates" on two cores: a second worker carries the library's later templates
// while the segmentation worker carries the first ones, and sends its share there to be joined.
// The helper is kept between transfers with its templates prepared, as the segmentation worker
// keeps its own; it is stopped on Cancel and when it fails (the segmentation worker then
// carries its share too).

/** The first template a helper carries for a library of `n`: 0 (none) on one core or for one
 *  template. */
export function helperFrom(n) {
  const cores = navigator.hardwareConcurrency ?? 1;
  return cores >= 2 && n >= 2 ? Math.ceil(n / 2) : 0;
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
