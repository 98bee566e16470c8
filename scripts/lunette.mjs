// The `lunette` command line on the wasm build: `npm run lunette -- info MESH`.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const wasm = require('../www/pkg-node/lunette.js');

const io = {
  read: (path) => new Uint8Array(fs.readFileSync(path)),
  write: (file, bytes) => { fs.mkdirSync(path.dirname(file), { recursive: true }); fs.writeFileSync(file, bytes); },
  listDir: (path) => fs.readdirSync(path).sort(),
  stdout: (text) => fs.writeSync(1, text),
  stderr: (text) => fs.writeSync(2, text),
};

process.exitCode = wasm.run_cli(process.argv.slice(2), io);
