// Spectrum benchmark: the 50 smallest eigenpairs of L x = λ M x by the native build, the wasm
// build in Node and scipy's eigsh(L, k=50, M=M, sigma=-0.01) on the very same L and M, on
// meshes of different kinds (a PSB frame subdivided to 130k and to 266k vertices, the 153k one
// of the measured history, a generated frame, a try-on frame in 22 pieces) and on every PSB model.
// Seconds are factorisation + iteration (what eigsh's call does), not reading or building L, M.
// Each solver runs REPS times (env BENCH_REPS, default 3) in turn on each mesh and the least
// time is kept: the machine is shared, so only side-by-side times are compared. With
// BENCH_BASELINE=BIN (a native build) and BENCH_BASELINE_WASM=DIR (a wasm-bindgen Node package),
// a previous build runs in the same turns and its ratios are printed beside.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const shared = path.resolve(root, '../shared/data');
const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const python = path.join(root, 'bench/.venv/bin/python');
const K = 50;
const REPS = Number(process.env.BENCH_REPS ?? 3);

function run(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return r;
}

/** One `spectrum` run of `[cmd, prefixArgs]`: factorise + iterate seconds and the eigenvalues. */
function timed([cmd, prefix], mesh, k, extra = []) {
  const r = run(cmd, [...prefix, 'spectrum', mesh, '--k', String(k), '--timings', ...extra]);
  const timing = JSON.parse(r.stderr.trim().split('\n').pop());
  const values = r.stdout.trim().split('\n').map(Number);
  return { seconds: timing.factorise + timing.iterate, memory: timing.peak_memory_bytes, values, timing };
}

function scipy(prefix, k) {
  if (!fs.existsSync(python)) return null;
  return JSON.parse(run(python, [path.join(root, 'bench/scipy_eigs.py'), prefix, String(k)]).stdout);
}

/** Largest relative difference over the nonzero eigenvalues: a null eigenvalue (one per piece)
 *  is 0 up to rounding in both, so its relative difference says nothing. */
function maxRelativeDifference(a, b) {
  const scale = Math.abs(a[a.length - 1]);
  return Math.max(0, ...a.flatMap((x, i) => (Math.abs(x) > 1e-8 * scale ? [Math.abs(x - b[i]) / Math.abs(x)] : [])));
}

fs.mkdirSync(out, { recursive: true });
/** The wasm CLI over another wasm-bindgen Node package: scripts/lunette.mjs and the package
 *  copied side by side under bench/out/NAME, as the CLI finds its own. */
function wasmFrom(pkg, name) {
  const dir = path.join(out, name);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(path.join(dir, 'scripts'), { recursive: true });
  fs.copyFileSync(path.join(root, 'scripts/lunette.mjs'), path.join(dir, 'scripts/lunette.mjs'));
  fs.cpSync(pkg, path.join(dir, 'www/pkg-node'), { recursive: true });
  return ['node', [path.join(dir, 'scripts/lunette.mjs')]];
}
const psb = path.join(shared, 'psb-glasses/off');
function subdivided(id, times) {
  const file = path.join(out, `psb${id}-subdivided-x${times}.off`);
  if (!fs.existsSync(file)) run(lunette, ['subdivide', path.join(psb, `${id}.off`), '--times', String(times), '--out', file]);
  return file;
}
const generated = path.join(out, 'frame-260.glb');
if (!fs.existsSync(generated)) run(lunette, ['generate', '--resolution', '260', '--out', generated]);
const kinds = [
  ['PSB 47 subdivided ×3', subdivided(47, 3)],
  ['PSB 42 subdivided ×3', subdivided(42, 3)],
  ['PSB 46 subdivided ×3', subdivided(46, 3)],
  ['generated, resolution 260', generated],
  ['try-on frame (ahmadtaj), 22 pieces', path.join(shared, 'real-frames/ahmadtaj-transparent-glasses/model.glb')],
];
const small = fs.readdirSync(psb).filter((f) => f.endsWith('.off')).sort().map((f) => [`PSB ${f}`, path.join(psb, f)]);

const solvers = [['native', [lunette, []]], ['wasm', ['node', [path.join(root, 'scripts/lunette.mjs')]]]];
if (process.env.BENCH_BASELINE) solvers.push(['baseline native', [path.resolve(process.env.BENCH_BASELINE), []]]);
if (process.env.BENCH_BASELINE_WASM) solvers.push(['baseline wasm', wasmFrom(path.resolve(process.env.BENCH_BASELINE_WASM), 'baseline-wasm')]);

const rows = [];
/** One row: `mesh` by every solver and scipy, `reps` turns each, the least time of each kept. */
function measure(name, mesh, k, reps) {
  const prefix = path.join(out, path.basename(mesh).replace(/\.[^.]+$/, ''));
  run(lunette, ['spectrum', mesh, '--k', String(k), '--matrices', prefix]);
  const best = {};
  let reference = null;
  for (let rep = 0; rep < reps; rep++) {
    for (const [label, solver] of solvers) {
      const r = timed(solver, mesh, k);
      if (!best[label] || r.seconds < best[label].seconds) best[label] = r;
    }
    const s = scipy(prefix, k);
    if (s && (!reference || s.seconds < reference.seconds)) reference = s;
  }
  const row = { mesh: name + (k === K ? '' : `, k = ${k}`), vertices: best.native.timing.vertices, best, scipy: reference };
  row.agreement = reference ? maxRelativeDifference(reference.values, best.native.values) : null;
  rows.push(row);
  console.error(JSON.stringify({ mesh: row.mesh, ...Object.fromEntries(Object.entries(best).map(([l, r]) => [l, r.seconds])), scipy: reference?.seconds }));
}
for (const [name, mesh] of kinds) measure(name, mesh, K, REPS);
for (const [name, mesh] of small) measure(name, mesh, K, 1);
// Twice the eigenpairs, on the history's large mesh only (about a minute per solver).
measure(kinds[2][0], kinds[2][1], 2 * K, 1);

const f = (x, d = 2) => (x === null || x === undefined ? '—' : x.toFixed(d));
const mb = (b) => `${Math.round(b / 2 ** 20)}`;
const ratio = (r, label) => (r.scipy && r.best[label] ? f(r.best[label].seconds / r.scipy.seconds) : '—');
const labels = solvers.map(([l]) => l);
const lines = [
  `Machine: ${os.cpus()[0].model}, ${os.cpus().length} cores, ${Math.round(os.totalmem() / 2 ** 30)} GiB; k = ${K} unless said, shift −0.01; least of ${REPS} turns on the first ${kinds.length} meshes, one turn on the rest.`,
  '',
  `| mesh | vertices | ${labels.map((l) => `${l} s`).join(' | ')} | scipy s | ${labels.map((l) => `${l} / scipy`).join(' | ')} | max rel. diff vs scipy | native MiB | wasm MiB |`,
  `|---|---:|${labels.map(() => '---:|').join('')}---:|${labels.map(() => '---:|').join('')}---:|---:|---:|`,
  ...rows.map((r) => `| ${r.mesh} | ${r.vertices} | ${labels.map((l) => f(r.best[l]?.seconds)).join(' | ')} | ${f(r.scipy?.seconds)} | ${labels.map((l) => ratio(r, l)).join(' | ')} | ${r.agreement === null ? '—' : r.agreement.toExponential(1)} | ${mb(r.best.native.memory)} | ${mb(r.best.wasm.memory)} |`),
];
if (!fs.existsSync(python)) lines.push('', 'scipy column skipped: pip or venv was unavailable.');
fs.writeFileSync(path.join(out, 'spectrum.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));
