// Segmentation benchmark: a generated frame of about 57k faces, 10 seeds per part, labelled
// by the native build and the wasm build in Node. "spectrum" is what a first Segment costs on
// top of reading; "labelling" is what every later Segment costs (the spectrum is reused).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const RESOLUTION = 260;

function run(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return r;
}

fs.mkdirSync(out, { recursive: true });
const mesh = path.join(out, `frame-${RESOLUTION}.glb`);
const truthFile = path.join(out, `frame-${RESOLUTION}.seg`);
run(lunette, ['generate', '--resolution', String(RESOLUTION), '--out', mesh, '--labels-out', truthFile]);
const truth = fs.readFileSync(truthFile, 'utf8').trim().split('\n').map(Number);
const seeds = [];
for (const label of [0, 1, 2]) {
  const faces = truth.flatMap((l, f) => (l === label ? [f] : []));
  for (let k = 0; k < 10; k++) seeds.push({ face: faces[Math.floor((k * faces.length) / 10)], label });
}
const seedsFile = path.join(out, 'frame-seeds.json');
fs.writeFileSync(seedsFile, JSON.stringify({ labels: ['tenon', 'circle', 'bridge'], seeds }));

const BUILDS = [['native', lunette, []], ['wasm', 'node', [path.join(root, 'scripts/lunette.mjs')]]];

/** Runs a labelling command on both builds: its --timings JSON and face accuracy per build. */
function onBothBuilds(name, args) {
  return BUILDS.map(([build, cmd, prefix]) => {
    const labels = path.join(out, `${name}-${build}.seg`);
    const r = run(cmd, [...prefix, ...args, '--out', labels, '--timings']);
    const t = JSON.parse(r.stderr.trim().split('\n').pop());
    const got = fs.readFileSync(labels, 'utf8').trim().split('\n').map(Number);
    return { build, ...t, accuracy: got.filter((l, f) => l === truth[f]).length / truth.length };
  });
}

/** A Markdown table under `title`: `header` names the columns after "build", `cells` gives a row's. */
function table(title, header, rows, cells) {
  return [title, '', `| build | ${header.join(' | ')} |`, `|---|${'---:|'.repeat(header.length)}`, ...rows.map((r) => `| ${r.build} | ${cells(r).join(' | ')} |`)];
}

const rows = onBothBuilds('frame', ['segment', mesh, '--seeds', seedsFile]);
const lines = table(
  `Generated frame, resolution ${RESOLUTION}: ${truth.length} faces, ${seeds.length} seeds.`,
  ['read s', 'spectrum s', 'labelling (each re-segment) s', 'total s', 'face accuracy'],
  rows,
  (r) => [r.read.toFixed(2), r.spectrum.toFixed(2), r.segment.toFixed(3), r.total.toFixed(2), r.accuracy.toFixed(4)],
);
fs.writeFileSync(path.join(out, 'segment.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));

// Transfer: a resolution-150 frame with its true labels as the template, the 56k-face frame as
// the target (native and wasm): align, carry seeds, segment.
const template = path.join(out, 'frame-150.glb');
const templateLabels = path.join(out, 'frame-150.seg');
run(lunette, ['generate', '--resolution', '150', '--out', template, '--labels-out', templateLabels]);
const transferRows = onBothBuilds('transfer', ['transfer', '--source', template, '--source-labels', templateLabels, '--target', mesh]);
const transferLines = ['', ...table(
  `Transfer: template frame at resolution 150 with its true labels → the ${truth.length}-face frame.`,
  ['template s', 'target spectrum s', 'align + carry + segment s', 'total s', 'face accuracy'],
  transferRows,
  (r) => [r.source.toFixed(2), r.target_spectrum.toFixed(2), r.transfer_and_segment.toFixed(2), r.total.toFixed(2), r.accuracy.toFixed(4)],
)];
fs.appendFileSync(path.join(out, 'segment.md'), transferLines.join('\n') + '\n');
console.log(transferLines.join('\n'));
