// Seeds and labels of each mesh, and the template library, kept in IndexedDB so a reload (or a
// crash) loses nothing.
const DB = 'lunette';
const STORE = 'work';

function open() {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

async function run(mode, action) {
  const db = await open();
  return new Promise((resolve, reject) => {
    const tx = db.transaction(STORE, mode);
    const request = action(tx.objectStore(STORE));
    tx.oncomplete = () => resolve(request?.result);
    tx.onerror = () => reject(tx.error);
  });
}

/** The key that tells a mesh from others, from its summary: file name and welded counts. */
export const fingerprintOf = (summary) => `${summary.file}|${summary.faces}|${summary.vertices}`;

/** Saves `value` under `key` (a mesh fingerprint). */
export const save = (key, value) => run('readwrite', (s) => s.put(value, key)).catch(() => {});
/** As `save`, but a failure (storage full, say) rejects, for callers that must say so. */
export const put = (key, value) => run('readwrite', (s) => s.put(value, key));
/** Forgets `key`. */
export const remove = (key) => run('readwrite', (s) => s.delete(key)).catch(() => {});
/** The value saved under `key`, or undefined. */
export const load = (key) => run('readonly', (s) => s.get(key)).catch(() => undefined);
