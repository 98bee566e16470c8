// Library benchmark: a shop's template library of twelve frames (the ten PSB frames, their
// front/temple truth renumbered as the real frames' temple 0 / front 1, and two real frames)
// labelling the third real frame in one `transfer` call, native and wasm in Node; each target
// in turn. The rigid fit runs once per template, so this is where a library's size is felt.
// Accuracy is `lunette eval-transfer`'s (by area); here the two builds' labels are compared.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { REAL, psbTemplates, realFrame } from './library-frames.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const data = path.resolve(root, '../shared/data');
const out = path.join(root, 'bench/out/library');
const lunette = path.join(root, 'target/release/lunette');
const BUILDS = [['native', lunette, []], ['wasm', 'node', [path.join(root, 'scripts/lunette.mjs')]]];

function run(cmd, args) {
  const start = Date.now();
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return { ...r, wall: (Date.now() - start) / 1000 };
}

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const psb = psbTemplates(data, out).flatMap((t) => ['--source', t.mesh, '--source-labels', t.labels]);
const real = (name) => realFrame(data, name);

const lines = ['', '| build | target (faces) | templates | wall s | carry s | labels as native |', '|---|---|---:|---:|---:|---|'];
for (const [build, cmd, pre] of BUILDS) {
  for (const name of REAL) {
    const others = REAL.filter((n) => n !== name).flatMap((n) => ['--source', real(n).mesh, '--source-labels', real(n).labels]);
    const seg = path.join(out, `${build}-${name}.seg`);
    const r = run(cmd, [...pre, 'transfer', ...psb, ...others, '--target', real(name).mesh, '--out', seg, '--timings']);
    const timings = JSON.parse(r.stderr.trim().split('\n').pop());
    const labels = fs.readFileSync(seg, 'utf8');
    const same = labels === fs.readFileSync(path.join(out, `native-${name}.seg`), 'utf8') ? 'identical' : 'DIFFERENT';
    lines.push(`| ${build} | ${name} (${labels.trim().split('\n').length}) | ${timings.templates} | ${r.wall.toFixed(2)} | ${timings.stages.carry.toFixed(2)} | ${same} |`);
    console.log(lines[lines.length - 1]);
  }
}
fs.appendFileSync(path.join(root, 'bench/out/segment.md'), lines.join('\n') + '\n');
