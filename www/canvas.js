// The canvas: picking faces, painting seeds with the brush (or a whole piece), orbit, pan,
// zoom, pinch. `state` is the page's state.
import { facesById } from './pieces.js';

const $ = (selector) => document.querySelector(selector);
let state;

async function pickAt(event) {
  const canvas = $('#view');
  const rect = canvas.getBoundingClientRect();
  const x = Math.floor((event.clientX - rect.left) * canvas.width / rect.width);
  const y = Math.floor((event.clientY - rect.top) * canvas.height / rect.height);
  return state.view.pick(x, y);
}

/** Faces within the brush of the face under the pointer: the brush's screen radius turned
 *  into model units at the picked face's depth. */
function facesInBrush(face) {
  if ($('#piece-brush').checked) {
    state.pieceFaces ??= facesById(state.pieces);
    return state.pieceFaces.get(state.pieces[face]);
  }
  const radius = Number($('#brush').value);
  if (radius === 0) return [face];
  const c = state.centroids;
  const [x, y, z] = [c[3 * face], c[3 * face + 1], c[3 * face + 2]];
  const canvas = $('#view');
  const [u] = state.view.project(x, y, z);
  // Model units per CSS pixel here: probe a small step along x on screen.
  const step = 1e-3 * state.view.model_size();
  const [u2] = state.view.project(x + step, y, z);
  const perPixel = step / Math.max(1e-9, Math.abs(u2 - u) * canvas.clientWidth);
  const r2 = (radius * perPixel) ** 2;
  const out = [];
  for (let f = 0; f < c.length / 3; f++) {
    const dx = c[3 * f] - x, dy = c[3 * f + 1] - y, dz = c[3 * f + 2] - z;
    if (dx * dx + dy * dy + dz * dz <= r2) out.push(f);
  }
  return out;
}

/** Wires the canvas to the page: `pageState` and `pageHooks` ({paint, checkpoint, persist, draw}). */
export function wireCanvas(pageState, pageHooks) {
  state = pageState;
  const { paint, checkpoint, persist, draw } = pageHooks;
  const canvas = $('#view');
  const ring = $('#brush-ring');
  let drag = null;
  // Picks run at once but are applied in order: a stroke begins only after the previous one's
  // faces are painted, so its undo checkpoint holds all of them.
  state.painting = Promise.resolve();
  const apply = (face, erase, label) => {
    for (const f of facesInBrush(face)) { if (erase) state.seeds.delete(f); else state.seeds.set(f, label); }
    paint();
  };
  const paintAt = (e, erase, label) => {
    const pick = pickAt(e);
    state.painting = state.painting.then(async () => { const face = await pick; if (face >= 0) apply(face, erase, label); });
    return state.painting;
  };
  // Two fingers pinch to zoom and move together to pan; one finger paints or orbits like a mouse.
  const touches = new Map();
  let pinch = null;
  const spread = () => { const [a, b] = [...touches.values()]; return { d: Math.hypot(a.x - b.x, a.y - b.y), x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 }; };
  canvas.addEventListener('pointerdown', (e) => {
    if (e.pointerType !== 'touch') return;
    touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (touches.size === 2) { drag = null; pinch = spread(); }
  }, true);
  canvas.addEventListener('pointermove', (e) => {
    if (!touches.has(e.pointerId)) return;
    touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (touches.size === 2 && pinch) {
      const now = spread();
      state.view.zoom(pinch.d / Math.max(1, now.d));
      state.view.pan(now.x - pinch.x, now.y - pinch.y);
      pinch = now;
      draw();
    }
  }, true);
  const lift = (e) => { touches.delete(e.pointerId); if (touches.size < 2) pinch = null; };
  canvas.addEventListener('pointerup', lift, true);
  canvas.addEventListener('pointercancel', lift, true);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', async (e) => {
    if (pinch) return;
    canvas.setPointerCapture(e.pointerId);
    const erase = e.button === 2 || e.altKey;
    const navigate = e.button === 1 || e.shiftKey;
    drag = { x: e.clientX, y: e.clientY, mode: navigate ? (e.button === 1 ? 'pan' : 'orbit') : 'pending', erase, label: state.current };
    if (drag.mode !== 'pending') return;
    // Painting starts on the frame, orbiting off it: decided once, so neither turns into the other.
    const d = drag;
    const pick = pickAt(e);
    const picked = state.painting.then(() => pick);
    state.painting = picked.then(() => {});
    const face = await picked;
    if (drag !== d) { if (face >= 0) { checkpoint(); apply(face, d.erase, d.label); persist(); } return; }
    d.mode = face >= 0 ? 'paint' : 'orbit';
    if (d.mode === 'paint') { checkpoint(); apply(face, d.erase, d.label); }
  });
  canvas.addEventListener('pointermove', (e) => {
    const rect = canvas.getBoundingClientRect();
    const radius = Number($('#brush').value);
    ring.hidden = radius === 0;
    ring.style.left = `${e.clientX - rect.left}px`; ring.style.top = `${e.clientY - rect.top}px`;
    ring.style.width = ring.style.height = `${2 * radius}px`;
    if (!drag || pinch) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (drag.mode === 'paint') { paintAt(e, drag.erase, drag.label); return; }
    if (drag.mode === 'orbit') state.view.orbit(dx, dy);
    else if (drag.mode === 'pan') state.view.pan(dx, dy);
    drag.x = e.clientX; drag.y = e.clientY;
    draw();
  });
  canvas.addEventListener('pointerup', async () => {
    const d = drag; drag = null;
    if (d?.mode === 'paint') { await state.painting; persist(); }
  });
  canvas.addEventListener('pointerleave', () => { ring.hidden = true; });
  canvas.addEventListener('wheel', (e) => { e.preventDefault(); state.view.zoom(Math.exp(e.deltaY * 0.001)); draw(); }, { passive: false });
  const resize = () => {
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(canvas.clientWidth * dpr));
    canvas.height = Math.max(1, Math.round(canvas.clientHeight * dpr));
    state.view?.resize(canvas.width, canvas.height);
    draw();
  };
  new ResizeObserver(resize).observe(canvas);
  resize();
}

