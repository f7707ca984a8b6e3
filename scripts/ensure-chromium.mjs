// Makes sure the browser tests can find Chromium: CHROMIUM_PATH or PUPPETEER_EXECUTABLE_PATH,
// else /usr/bin/chromium. Where none is found and this runs as root with apt-get, installs
// Debian's chromium (saying so); otherwise stops with the one command that would install it.

import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';

const INSTALL = 'apt-get update && apt-get install -y chromium';
const configured = process.env.CHROMIUM_PATH || process.env.PUPPETEER_EXECUTABLE_PATH;
const path = configured || '/usr/bin/chromium';

if (existsSync(path)) process.exit(0);

if (configured) {
  console.error(`Chromium was not found at ${configured} (from CHROMIUM_PATH / PUPPETEER_EXECUTABLE_PATH).`);
  process.exit(1);
}

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
const hasApt = (() => {
  try {
    execSync('command -v apt-get', { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
})();

if (isRoot && hasApt) {
  console.log(`Chromium not found at ${path}; installing Debian's chromium for the browser tests: ${INSTALL}`);
  execSync(INSTALL, { stdio: 'inherit', env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
  if (existsSync(path)) process.exit(0);
  console.error(`The install finished but ${path} is still missing.`);
  process.exit(1);
}

console.error(
  `Chromium not found at ${path}. The browser tests need it; install it with:\n  sudo ${INSTALL.replace('&& apt-get', '&& sudo apt-get')}\nor set CHROMIUM_PATH to a Chromium with WebGPU.`,
);
process.exit(1);
