// npm run test:loaded [-- vitest arguments]: the test suite (as npm test runs it) while a busy loop
// at normal priority keeps one core busy, as a shared CI machine would. The loop is a child process
// stopped afterwards whatever happens (and it stops itself should this script die first). Prints
// the slowest waits of the run against their timeouts, from tests/output/waits.jsonl.

import { spawn } from 'node:child_process';
import { existsSync, readFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';

const ROOT = resolve(import.meta.dirname, '..');
const WAITS_LOG = resolve(ROOT, 'tests/output/waits.jsonl');
const SHOWN = 10;

/** Spins until killed, or until its parent is gone (it is then re-parented). */
const BUSY_LOOP = `const parent = process.ppid;
for (;;) { for (let k = 0; k < 1e7; k++); if (process.ppid !== parent) process.exit(0); }`;

/** The command now running, stopped too should this script be told to stop. */
let current = null;

function run(command, args) {
  return new Promise((done) => {
    const child = spawn(command, args, { cwd: ROOT, stdio: 'inherit' });
    current = child;
    child.on('exit', (code, signal) => done(code ?? (signal ? 1 : 0)));
    child.on('error', (error) => {
      console.error(`${command} could not start: ${error.message}`);
      done(1);
    });
  });
}

function summariseWaits() {
  if (!existsSync(WAITS_LOG)) return;
  const waits = readFileSync(WAITS_LOG, 'utf8')
    .split('\n')
    .filter(Boolean)
    .map((line) => JSON.parse(line));
  if (waits.length === 0) return;
  waits.sort((a, b) => b.ms / b.timeoutMs - a.ms / a.timeoutMs);
  console.log(`\nThe ${Math.min(SHOWN, waits.length)} slowest of ${waits.length} waits, against their timeouts:`);
  for (const w of waits.slice(0, SHOWN)) {
    const share = ((100 * w.ms) / w.timeoutMs).toFixed(1);
    console.log(`  ${(w.ms / 1000).toFixed(2)} s of ${w.timeoutMs / 1000} s (${share} %)  ${w.file}: ${w.what}`);
  }
}

const busy = spawn(process.execPath, ['-e', BUSY_LOOP], { stdio: 'ignore' });
const stopBusy = () => {
  if (busy.exitCode === null && busy.signalCode === null) busy.kill('SIGKILL');
};
process.on('exit', stopBusy);
for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP']) {
  process.on(signal, () => {
    stopBusy();
    current?.kill(signal);
    process.exit(130);
  });
}
console.log(`test:loaded: one core kept busy by a normal-priority loop (process ${busy.pid}).`);

rmSync(WAITS_LOG, { force: true });
// Each step runs node directly (no npx in between), so that stopping this script stops the step.
const node = (script, ...args) => run(process.execPath, [resolve(ROOT, script), ...args]);
let code = await node('scripts/ensure-chromium.mjs');
if (code === 0) code = await node('node_modules/vite/bin/vite.js', 'build');
if (code === 0) code = await node('node_modules/vitest/vitest.mjs', 'run', ...process.argv.slice(2));
stopBusy();
summariseWaits();
console.log(`test:loaded: the busy loop is stopped; the tests ${code === 0 ? 'passed' : 'failed'}.`);
process.exit(code);
