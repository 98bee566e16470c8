// Screenshots read back as pixels, for tests that check what the canvas shows.
import zlib from 'node:zlib';

/** Decodes the RGBA pixels of a PNG screenshot (8-bit RGBA or RGB, non-interlaced). */
export function decodePng(buffer) {
  let offset = 8;
  let width = 0, height = 0, channels = 4;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const type = buffer.toString('ascii', offset + 4, offset + 8);
    const data = buffer.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') { width = data.readUInt32BE(0); height = data.readUInt32BE(4); channels = data[9] === 6 ? 4 : 3; }
    if (type === 'IDAT') idat.push(data);
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = new Uint8Array(width * height * 4);
  const previous = new Uint8Array(stride);
  const line = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    for (let i = 0; i < stride; i++) {
      const x = raw[y * (stride + 1) + 1 + i];
      const a = i >= channels ? line[i - channels] : 0, b = previous[i], c = i >= channels ? previous[i - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const predictor = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      line[i] = (x + predictor) & 255;
    }
    for (let i = 0; i < width; i++) {
      for (let k = 0; k < 3; k++) pixels[4 * (y * width + i) + k] = line[i * channels + k];
      pixels[4 * (y * width + i) + 3] = 255;
    }
    previous.set(line);
  }
  return { width, height, pixels };
}

/** The share of an image's pixels that differ from its first one (the background): how much
 *  of the canvas the drawn frame covers. */
export function drawnShare({ width, height, pixels }) {
  const background = pixels.slice(0, 3);
  let differing = 0;
  for (let i = 0; i < width * height; i++) {
    const d = Math.abs(pixels[4 * i] - background[0]) + Math.abs(pixels[4 * i + 1] - background[1]) + Math.abs(pixels[4 * i + 2] - background[2]);
    if (d > 30) differing++;
  }
  return differing / (width * height);
}
