// Segmentation benchmark: generated frames of about 56k and 150k faces, 10 seeds per part,
// labelled by the native build and the wasm build in Node, each whole `segment` process timed
// against the whole `spectrum --k 50` process on the same mesh (the default method never reads
// the spectrum). Then transfer from a small frame onto the 56k one.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const out = path.join(root, 'bench/out');
const lunette = path.join(root, 'target/release/lunette');
const RESOLUTIONS = [260, 425];

function run(cmd, args) {
  const start = Date.now();
  const r = spawnSync(cmd, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed:\n${r.stderr}`);
  return { ...r, wall: (Date.now() - start) / 1000 };
}

fs.mkdirSync(out, { recursive: true });
/** A generated frame at `resolution`: its file, true labels, and a seeds file of 10 a part. */
function frame(resolution) {
  const mesh = path.join(out, `frame-${resolution}.glb`);
  const truthFile = path.join(out, `frame-${resolution}.seg`);
  run(lunette, ['generate', '--resolution', String(resolution), '--out', mesh, '--labels-out', truthFile]);
  const truth = fs.readFileSync(truthFile, 'utf8').trim().split('\n').map(Number);
  const seeds = [];
  for (const label of [0, 1, 2]) {
    const faces = truth.flatMap((l, f) => (l === label ? [f] : []));
    for (let k = 0; k < 10; k++) seeds.push({ face: faces[Math.floor((k * faces.length) / 10)], label });
  }
  const seedsFile = path.join(out, `frame-${resolution}-seeds.json`);
  fs.writeFileSync(seedsFile, JSON.stringify({ labels: ['tenon', 'circle', 'bridge'], seeds }));
  return { mesh, truth, seedsFile, seeds };
}

const BUILDS = [['native', lunette, []], ['wasm', 'node', [path.join(root, 'scripts/lunette.mjs')]]];

/** Runs a labelling command on both builds: its --timings JSON, the whole process's seconds
 *  (`wall`) and face accuracy per build. */
function onBothBuilds(name, args, truth) {
  return BUILDS.map(([build, cmd, prefix]) => {
    const labels = path.join(out, `${name}-${build}.seg`);
    const r = run(cmd, [...prefix, ...args, '--out', labels, '--timings']);
    const t = JSON.parse(r.stderr.trim().split('\n').pop());
    const got = fs.readFileSync(labels, 'utf8').trim().split('\n').map(Number);
    return { build, ...t, wall: r.wall, accuracy: got.filter((l, f) => l === truth[f]).length / truth.length };
  });
}

/** Seconds of the whole `spectrum --k 50` process on each build. */
function spectrumWall(mesh) {
  return Object.fromEntries(BUILDS.map(([build, cmd, prefix]) => [build, run(cmd, [...prefix, 'spectrum', mesh, '--k', '50', '--out', path.join(out, `values-${build}.txt`)]).wall]));
}

/** A Markdown table under `title`: `header` names the columns after "build", `cells` gives a row's. */
function table(title, header, rows, cells) {
  return [title, '', `| build | ${header.join(' | ')} |`, `|---|${'---:|'.repeat(header.length)}`, ...rows.map((r) => `| ${r.build} | ${cells(r).join(' | ')} |`)];
}

const frames = Object.fromEntries(RESOLUTIONS.map((r) => [r, frame(r)]));
const lines = [];
for (const resolution of RESOLUTIONS) {
  const { mesh, truth, seedsFile, seeds } = frames[resolution];
  const rows = onBothBuilds(`frame-${resolution}`, ['segment', mesh, '--seeds', seedsFile], truth);
  const spectrum = spectrumWall(mesh);
  lines.push(...table(
    `${lines.length ? '\n' : ''}Generated frame, resolution ${resolution}: ${truth.length} faces, ${seeds.length} seeds; \`segment\` (default method) as a whole process, against \`spectrum --k 50\`.`,
    ['read s', 'graph s', 'labelling s', 'whole segment s', 'whole spectrum s', 'segment / spectrum', 'face accuracy'],
    rows,
    (r) => [r.read.toFixed(2), r.graph.toFixed(2), r.segment.toFixed(3), r.wall.toFixed(2), spectrum[r.build].toFixed(2), (r.wall / spectrum[r.build]).toFixed(2), r.accuracy.toFixed(4)],
  ));
}
fs.writeFileSync(path.join(out, 'segment.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));
const { mesh, truth } = frames[260];

// Transfer: a resolution-150 frame with its true labels as the template, the 56k-face frame as
// the target (native and wasm): align, carry seeds, segment.
const template = path.join(out, 'frame-150.glb');
const templateLabels = path.join(out, 'frame-150.seg');
run(lunette, ['generate', '--resolution', '150', '--out', template, '--labels-out', templateLabels]);
const transferRows = onBothBuilds('transfer', ['transfer', '--source', template, '--source-labels', templateLabels, '--target', mesh], truth);
const transferLines = ['', ...table(
  `Transfer: template frame at resolution 150 with its true labels → the ${truth.length}-face frame.`,
  ['template s', 'target spectrum s', 'align + carry + segment s', 'total s', 'face accuracy'],
  transferRows,
  (r) => [r.source.toFixed(2), r.target_spectrum.toFixed(2), r.transfer_and_segment.toFixed(2), r.total.toFixed(2), r.accuracy.toFixed(4)],
)];
fs.appendFileSync(path.join(out, 'segment.md'), transferLines.join('\n') + '\n');
console.log(transferLines.join('\n'));
