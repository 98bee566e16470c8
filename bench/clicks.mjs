// Click benchmark: the clicking user of `lunette eval --clicks` (one click per true part, then
// one in the largest wrong region each time) on a generated frame of about 106k faces and on the
// shared real frames, natively and in wasm under Node: the milliseconds each corrective click
// took to label (median and slowest per frame), beside the clicks it took.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const BUILDS = [['native', lunette, []], ['wasm', 'node', [path.join(root, 'scripts/lunette.mjs')]]];

function run(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return r;
}

/** A folder holding one generated frame (one piece, four labels) at `resolution`. */
function generatedFolder(resolution) {
  const dir = path.join(out, `clicks-${resolution}`, `generated-${resolution}`);
  fs.mkdirSync(dir, { recursive: true });
  run(lunette, ['generate', '--resolution', String(resolution), '--temples', '--out', path.join(dir, 'scene.glb'), '--labels-out', path.join(dir, 'truth.seg')]);
  return path.dirname(dir);
}

/** Per frame: parts, clicks to 98 %, and the corrective clicks' milliseconds. */
function sessions(cmd, prefix, dir) {
  const r = run(cmd, [...prefix, 'eval', dir, '--clicks', '--methods', 'default']);
  return r.stderr.split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l)).map((s) => ({ model: s.model, ...s.default }));
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[s.length >> 1] : NaN; };
const folders = [generatedFolder(300), path.resolve(root, '../shared/data/real-frames')];
const lines = ['Clicks (`lunette eval --clicks`): milliseconds per corrective click, median / slowest, per build.', '',
  '| frame | faces | parts | clicks to 98 % | native ms | wasm ms |', '|---|---:|---:|---:|---:|---:|'];
for (const dir of folders) {
  const byBuild = Object.fromEntries(BUILDS.map(([build, cmd, prefix]) => [build, sessions(cmd, prefix, dir)]));
  for (const s of byBuild.native) {
    const w = byBuild.wasm.find((x) => x.model === s.model);
    if (s.ms.length === 0) continue;
    const faces = JSON.parse(run(lunette, ['info', path.join(dir, s.model, fs.readdirSync(path.join(dir, s.model)).find((f) => /\.(glb|gltf)$/.test(f)))]).stdout).faces;
    const cell = (ms) => `${median(ms).toFixed(0)} / ${Math.max(...ms).toFixed(0)}`;
    lines.push(`| ${s.model} | ${faces} | ${s.parts} | ${s.to98 ?? '> 20'} | ${cell(s.ms)} | ${w ? cell(w.ms) : '—'} |`);
  }
}
fs.writeFileSync(path.join(out, 'clicks.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));
