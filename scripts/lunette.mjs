// The `lunette` command line on the wasm build: `npm run lunette -- info MESH`.
import fs from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const wasm = require('../www/pkg-node/lunette.js');

const io = {
  read: (path) => new Uint8Array(fs.readFileSync(path)),
  write: (path, bytes) => fs.writeFileSync(path, bytes),
  listDir: (path) => fs.readdirSync(path).sort(),
  stdout: (text) => fs.writeSync(1, text),
  stderr: (text) => fs.writeSync(2, text),
};

process.exitCode = wasm.run_cli(process.argv.slice(2), io);
