// Headless Chromium with WebGPU on SwiftShader, launched through puppeteer-core, for the browser
// tests, the benchmark and the probes. Why each flag is there: docs/testing.md ("Headless
// Chromium").

import { existsSync } from 'node:fs';
import puppeteer, { type Browser } from 'puppeteer-core';

/**
 * WebGPU on SwiftShader's Vulkan, presenting to a canvas. `--enable-unsafe-webgpu` alone gives an
 * adapter but a canvas that never presents ("A valid external Instance reference no longer
 * exists"); ANGLE must be SwiftShader too (`--use-angle=vulkan` fails to present on some runs).
 */
const WEBGPU_FLAGS = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

/** No network of its own (it is closed on CI machines), no first-run work, no scrollbars in pictures. */
const BASE_FLAGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--hide-scrollbars',
];

/** CHROMIUM_PATH or PUPPETEER_EXECUTABLE_PATH, else /usr/bin/chromium; fails saying what is missing. */
export function chromiumPath(): string {
  const path = process.env.CHROMIUM_PATH || process.env.PUPPETEER_EXECUTABLE_PATH || '/usr/bin/chromium';
  if (!existsSync(path)) {
    throw new Error(
      `Chromium is missing at ${path}: the browser tests need it. Install it with ` +
        '"apt-get update && apt-get install -y chromium" or set CHROMIUM_PATH.',
    );
  }
  return path;
}

/** A fresh headless Chromium, with WebGPU on SwiftShader unless `webgpu` is false. */
export function launchChromium(options: { webgpu?: boolean } = {}): Promise<Browser> {
  return puppeteer.launch({
    executablePath: chromiumPath(),
    headless: true,
    args: [...BASE_FLAGS, ...(options.webgpu !== false ? WEBGPU_FLAGS : [])],
    protocolTimeout: 300_000,
  });
}
