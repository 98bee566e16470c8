// Transferred labels' confidence as the page shows it: faces below 0.5 are uncertain (drawn
// faded), and the panel says how much of the surface they cover.

const UNCERTAIN = 0.5;

/** 1 for each face (#F) whose confidence is below 0.5, else 0. */
export const uncertainMask = (confidence) => Uint8Array.from(confidence, (c) => (c < UNCERTAIN ? 1 : 0));

/** Share of the surface (percent, rounded) of the faces below 0.5; `areas` #F. */
export function uncertainPercent(areas, confidence) {
  if (!areas || !confidence) return 0;
  let low = 0, total = 0;
  for (let f = 0; f < confidence.length; f++) {
    total += areas[f];
    if (confidence[f] < UNCERTAIN) low += areas[f];
  }
  return total > 0 ? Math.round((100 * low) / total) : 0;
}
