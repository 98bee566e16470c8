// Catalogue benchmark: 20 PSB frames (the ten, each under two names) labelled from one
// template in one `transfer` call against 20 separate calls, labels compared.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const psb = path.resolve(root, '../shared/data/psb-glasses');
const out = path.join(root, 'bench/out/catalogue');
const lunette = path.join(root, 'target/release/lunette');

function run(args) {
  const start = Date.now();
  const r = spawnSync(lunette, args, { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`lunette ${args.join(' ')} failed:\n${r.stderr}`);
  return (Date.now() - start) / 1000;
}

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(path.join(out, 'frames'), { recursive: true });
const targets = [];
for (const copy of ['a', 'b']) {
  for (let id = 41; id <= 50; id++) {
    const file = path.join(out, 'frames', `${copy}-${id}.off`);
    fs.copyFileSync(path.join(psb, `off/${id}.off`), file);
    targets.push(file);
  }
}
const template = ['--source', path.join(psb, 'off/41.off'), '--source-labels', path.join(psb, 'semantic/41.lab')];
const together = run(['transfer', ...template, '--target', ...targets, '--out-dir', path.join(out, 'together')]);
let separate = 0;
for (const t of targets) separate += run(['transfer', ...template, '--target', t, '--out', path.join(out, 'separate', `${path.basename(t, '.off')}.seg`)]);
const same = targets.every((t) => {
  const name = `${path.basename(t, '.off')}.seg`;
  return fs.readFileSync(path.join(out, 'together', name), 'utf8') === fs.readFileSync(path.join(out, 'separate', name), 'utf8');
});
const lines = [
  '',
  `Catalogue: ${targets.length} PSB frames from one template (41): one call ${together.toFixed(2)} s, ${targets.length} separate calls ${separate.toFixed(2)} s (${(together / separate).toFixed(2)}×); labels ${same ? 'identical' : 'DIFFERENT'}.`,
];
fs.appendFileSync(path.join(root, 'bench/out/segment.md'), lines.join('\n') + '\n');
console.log(lines.join('\n'));
