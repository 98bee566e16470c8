// The template library: labelled frames kept in IndexedDB, each with what transfer needs (the
// files, the labels per welded face, the label names and the spectrum) so that labelling a new
// frame never recomputes a template. The list (names only) is kept apart from the entries,
// whose spectra are large.
import * as store from './store.js';
import { listItem } from './list.js';

const LIST = 'templates';
const entryKey = (id) => `template:${id}`;

/** The library's templates: [{id, name, file, faces, labels}], oldest first. */
export async function list() {
  const saved = (await store.load(LIST)) ?? [];
  const legacy = await store.load('template');
  if (legacy && saved.length === 0) {
    // A single template saved by an earlier page: kept, its spectrum computed when it is used.
    await store.remove('template');
    return [await add({ ...legacy, name: legacy.file, faces: legacy.result.length, spectrum: null })];
  }
  return saved;
}

/** Adds `template` ({name, file, faces, labels, result, source, spectrum}); returns its entry. */
export async function add(template) {
  const id = `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;
  const { name, file, faces, labels } = template;
  const entry = { id, name, file, faces, labels };
  await store.put(entryKey(id), { ...template, id });
  await store.put(LIST, [...(await store.load(LIST) ?? []), entry]);
  return entry;
}

export async function rename(id, name) {
  const entries = (await store.load(LIST)) ?? [];
  await store.save(LIST, entries.map((e) => (e.id === id ? { ...e, name } : e)));
}

export async function remove(id) {
  const entries = (await store.load(LIST)) ?? [];
  await store.save(LIST, entries.filter((e) => e.id !== id));
  await store.remove(entryKey(id));
}

/** Whether the library already holds `template` ({file, faces, labels, result}): the same
 *  file's faces with the same labels, whatever it is named. */
export async function holds(template) {
  const entries = ((await store.load(LIST)) ?? []).filter((e) => e.file === template.file && e.faces === template.faces);
  const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
  for (const e of entries) {
    const full = await store.load(entryKey(e.id));
    if (full && same(full.labels, template.labels) && same(full.result, template.result)) return true;
  }
  return false;
}

/** Every template whole (files, labels, spectrum), for a transfer. */
export async function loadAll() {
  const entries = (await store.load(LIST)) ?? [];
  const full = await Promise.all(entries.map((e) => store.load(entryKey(e.id))));
  return full.map((t, i) => t && { ...t, name: entries[i].name }).filter(Boolean);
}

/** Renders the library into `ul`: each template's name, faces, Rename and remove buttons. */
export function render(ul, entries, { onRename, onRemove }) {
  ul.replaceChildren(...entries.map((e) => listItem(e.name, e.faces, [
    { text: 'Rename', label: `Rename template ${e.name}`, onClick: () => onRename(e) },
    { text: '×', label: `Remove template ${e.name}`, onClick: () => onRemove(e) },
  ])));
}
