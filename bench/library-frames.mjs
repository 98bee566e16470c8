// The shop's library the library benchmarks use: the ten PSB frames, their front/temple truth
// renumbered as the real frames' classes (temple 0, front 1), and the real frames but a target.
import fs from 'node:fs';
import path from 'node:path';

export const REAL = ['eyeglasses', 'plastic-sunglasses', 'sport-b307'];

const readSeg = (file) => fs.readFileSync(file, 'utf8').trim().split('\n').map(Number);

/** A real frame's mesh and truth under `data` (the shared data folder). */
export const realFrame = (data, name) => ({ mesh: path.join(data, `real-frames/${name}/scene.gltf`), labels: path.join(data, `real-frames/${name}/truth.seg`) });

/** The ten PSB frames as templates ({mesh, labels}), their renumbered truth written into `out`. */
export function psbTemplates(data, out) {
  return Array.from({ length: 10 }, (_, i) => {
    const id = 41 + i;
    const labels = path.join(out, `psb${id}.seg`);
    // PSB's front/temple truth is front 0, temple 1: the real frames' temple is 0, front 1.
    fs.writeFileSync(labels, readSeg(path.join(data, `psb-glasses/semantic/${id}.lab`)).map((l) => 1 - l).join('\n') + '\n');
    return { mesh: path.join(data, `psb-glasses/off/${id}.off`), labels };
  });
}
