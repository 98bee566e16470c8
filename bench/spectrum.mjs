// Spectrum benchmark: the 50 smallest eigenpairs of L x = λ M x on every shared PSB glasses
// model and on a 153k-vertex mesh made by subdividing one, by the native build, the wasm build
// in Node, and scipy's eigsh(L, k=50, M=M, sigma=-0.01) on the very same L and M.
// Seconds are factorisation + iteration (what eigsh's call does), not reading or building L, M.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const shared = path.resolve(root, '../shared/data/psb-glasses/off');
const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const python = path.join(root, 'bench/.venv/bin/python');
const K = 50;

function run(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return r;
}

function timed(cmd, args) {
  const r = run(cmd, args);
  const timing = JSON.parse(r.stderr.trim().split('\n').pop());
  const values = r.stdout.trim().split('\n').map(Number);
  return { seconds: timing.factorise + timing.iterate, memory: timing.peak_memory_bytes, values, timing };
}

function scipy(prefix, k = K) {
  if (!fs.existsSync(python)) return null;
  return JSON.parse(run(python, [path.join(root, 'bench/scipy_eigs.py'), prefix, String(k)]).stdout);
}

/** Largest relative difference over the nonzero eigenvalues: a null eigenvalue (one per piece)
 *  is 0 up to rounding in both, so its relative difference says nothing. */
function maxRelativeDifference(a, b) {
  const scale = Math.abs(a[a.length - 1]);
  return Math.max(0, ...a.flatMap((x, i) => (Math.abs(x) > 1e-8 * scale ? [Math.abs(x - b[i]) / Math.abs(x)] : [])));
}

const big = path.join(out, 'psb46-subdivided-x3.off');
if (!fs.existsSync(big)) run(lunette, ['subdivide', path.join(shared, '46.off'), '--times', '3', '--out', big]);
const meshes = fs.readdirSync(shared).filter((f) => f.endsWith('.off')).sort().map((f) => path.join(shared, f));
meshes.push(big);

const rows = [];
/** One row: `mesh` by the three solvers, k eigenpairs; `matrices` also writes L and M for scipy. */
function measure(mesh, k) {
  const prefix = path.join(out, path.basename(mesh, '.off'));
  const native = timed(lunette, ['spectrum', mesh, '--k', String(k), '--timings', '--matrices', prefix]);
  const wasm = timed('node', [path.join(root, 'scripts/lunette.mjs'), 'spectrum', mesh, '--k', String(k), '--timings']);
  const reference = scipy(prefix, k);
  const row = {
    mesh: path.basename(mesh) + (k === K ? '' : `, k = ${k}`),
    vertices: native.timing.vertices,
    native: native.seconds,
    wasm: wasm.seconds,
    scipy: reference?.seconds ?? null,
    agreement: reference ? maxRelativeDifference(reference.values, native.values) : null,
    nativeMemory: native.memory,
    wasmMemory: wasm.memory,
  };
  rows.push(row);
  console.error(JSON.stringify(row));
}
for (const mesh of meshes) measure(mesh, K);
// The goal for twice the eigenpairs, on the large mesh only (about a minute per solver).
measure(big, 2 * K);

const f = (x, d = 2) => (x === null ? '—' : x.toFixed(d));
const mb = (b) => `${Math.round(b / 2 ** 20)}`;
const lines = [
  `Machine: ${os.cpus()[0].model}, ${os.cpus().length} cores, ${Math.round(os.totalmem() / 2 ** 30)} GiB; k = ${K} unless said, shift −0.01.`,
  '',
  '| mesh | vertices | native s | wasm s | scipy s | wasm / scipy | native / scipy | max rel. diff vs scipy | native MiB | wasm MiB |',
  '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ...rows.map((r) => `| ${r.mesh} | ${r.vertices} | ${f(r.native)} | ${f(r.wasm)} | ${f(r.scipy)} | ${r.scipy ? f(r.wasm / r.scipy) : '—'} | ${r.scipy ? f(r.native / r.scipy) : '—'} | ${r.agreement === null ? '—' : r.agreement.toExponential(1)} | ${mb(r.nativeMemory)} | ${mb(r.wasmMemory)} |`),
];
if (!fs.existsSync(python)) lines.push('', 'scipy column skipped: pip or venv was unavailable.');
fs.writeFileSync(path.join(out, 'spectrum.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));
