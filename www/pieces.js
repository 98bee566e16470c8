// A frame's pieces (connected parts of the welded mesh) and the file's named parts: the faces
// of each, which of them no seed touches, and the panel's list of named parts.
import { listItem } from './list.js';

/** Faces grouped by id: `ids` (#F) → Map(id → [faces]). */
export function facesById(ids) {
  const groups = new Map();
  ids.forEach((id, f) => { if (!groups.has(id)) groups.set(id, []); groups.get(id).push(f); });
  return groups;
}

/** The pieces (ids of `pieces`, #F) none of whose faces is a key of any map in `seeded`. */
export function unseededPieces(pieces, seeded) {
  const touched = new Set();
  for (const seeds of seeded) for (const f of seeds.keys()) touched.add(pieces[f]);
  return [...new Set(pieces)].filter((p) => !touched.has(p));
}

/** Renders the named parts into `ul` with a button each that calls `onSeed(part index)`. */
export function renderParts(ul, parts, onSeed) {
  ul.replaceChildren(...parts.map((part, i) => listItem(part.name, part.faces, [
    { text: 'Seed', label: `Seed part ${part.name} with the current label`, onClick: () => onSeed(i) },
  ])));
}
