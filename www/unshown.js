// What the view cannot show of a frame, said once when it opens.

/** A sentence naming the required glTF extensions the frame opened without, which concern only
 *  how it looks (materials, textures, lights); '' when there are none. The view draws every
 *  frame's faces grey or by label, never by material or texture. */
export function unshownNote(summary) {
  const names = summary.looks_unread ?? [];
  if (names.length === 0) return '';
  return ` Not shown: its ${names.join(', ')} (the view colours faces by label, not by material or texture).`;
}
