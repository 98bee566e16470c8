// Label colours: nine fixed, distinct colours, then hues spread by the golden angle.
const PALETTE = [[217, 95, 2], [27, 158, 119], [117, 112, 179], [231, 41, 138], [102, 166, 30], [230, 171, 2], [166, 118, 29], [31, 120, 180], [227, 26, 28]];
/** The colour of an unlabelled face. */
export const GREY = [185, 185, 185];

/** Label `label`'s colour, [r, g, b] in 0..255. */
export function labelColour(label) {
  if (label < PALETTE.length) return PALETTE[label];
  const hue = ((label - PALETTE.length) * 137.508) % 360;
  const f = (n) => { const k = (n + hue / 30) % 12; return Math.round(255 * (0.55 - 0.4 * Math.max(-1, Math.min(k - 3, 9 - k, 1)))); };
  return [f(0), f(8), f(4)];
}

/** `label`'s colour blended towards grey: `strength` 1 is the full colour, 0 grey. */
export function colourOf(label, strength) {
  const c = labelColour(label);
  return c.map((v, k) => Math.round(GREY[k] + (v - GREY[k]) * strength));
}
