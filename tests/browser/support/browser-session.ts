// Headless Chromium with WebGPU on SwiftShader, driven by puppeteer-core against the production
// build served from 127.0.0.1 (WebGPU needs a secure context: about:blank and file:// have no
// navigator.gpu). Page errors and console errors the test did not expect are collected as problems,
// and a test fails on any. Why each flag is there, and what else the harness relies on: see
// docs/testing.md ("Headless Chromium").

import { existsSync } from 'node:fs';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';
import { checkCanvasBudget, recordCanvas } from './canvas-budget';
import { startStaticServer, type StaticServer } from './static-server';
import { reportWaits } from './waits';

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

/** What torusApp.state() reports on `page`. */
export const appState = (page: Page) => page.evaluate(() => window.torusApp.state());

/**
 * Resolves two animation frames later, when input the page was sent has reached the app's state:
 * Chromium dispatches queued input at the start of a frame, and the controls turn it into one state
 * change in that frame's animation callbacks. Frames, not a time: it holds on any machine.
 */
export const afterTwoFrames = (page: Page) =>
  page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));

/** A fresh headless Chromium, with WebGPU on SwiftShader unless `webgpu` is false. */
export function launchChromium(webgpu = true): Promise<Browser> {
  return puppeteer.launch({
    executablePath: chromiumPath(),
    headless: true,
    args: [...BASE_FLAGS, ...(webgpu ? WEBGPU_FLAGS : [])],
    protocolTimeout: 300_000,
  });
}

export interface AppPage {
  readonly page: Page;
  /** Unexpected page errors and console errors so far. */
  readonly problems: string[];
  /** Console lines the test provokes on purpose (e.g. a failed fetch). */
  expectConsole(pattern: RegExp): void;
}

export interface OpenOptions {
  readonly width?: number;
  readonly height?: number;
  readonly deviceScaleFactor?: number;
  /** Wait for torusApp.ready (default true). */
  readonly waitReady?: boolean;
  /** Console errors the test provokes on purpose, known before navigation. */
  readonly expectedConsole?: readonly RegExp[];
  /** Runs before navigation (request interception, emulation, scripts for the new document). */
  readonly beforeNavigation?: (page: Page) => Promise<void>;
}

export class BrowserSession {
  private constructor(
    readonly browser: Browser,
    readonly server: StaticServer,
  ) {}

  static async start(options: { webgpu?: boolean } = {}): Promise<BrowserSession> {
    const server = await startStaticServer();
    const browser = await launchChromium(options.webgpu !== false);
    // No warm-up page: the app retries a GPU process that answers late (src/gpu/gpu-context.ts),
    // and fresh launches opening the app first started cleanly (docs/reliability.md).
    return new BrowserSession(browser, server);
  }

  url(query = ''): string {
    return `${this.server.url}${query ? `?${query}` : ''}`;
  }

  async open(query = '', options: OpenOptions = {}): Promise<AppPage> {
    const page = await this.browser.newPage();
    page.setDefaultTimeout(120_000);
    await page.setViewport({
      width: options.width ?? 800,
      height: options.height ?? 600,
      deviceScaleFactor: options.deviceScaleFactor ?? 1,
    });
    const problems: string[] = [];
    const expected: RegExp[] = [...(options.expectedConsole ?? [])];
    page.on('pageerror', (error) => problems.push(`page error: ${String(error)}`));
    page.on('console', (message) => {
      if (message.type() !== 'error') return;
      const text = `${message.text()} ${message.location().url ?? ''}`;
      if (!expected.some((pattern) => pattern.test(text))) problems.push(`console error: ${text}`);
    });
    await options.beforeNavigation?.(page);
    await page.goto(this.url(query), { waitUntil: 'load' });
    if (options.waitReady !== false) {
      await page.evaluate(() => window.torusApp.ready);
      const canvas = await page.$eval('#view', (c) => [
        (c as HTMLCanvasElement).width,
        (c as HTMLCanvasElement).height,
      ]);
      recordCanvas(canvas[0] ?? 0, canvas[1] ?? 0);
    }
    return { page, problems, expectConsole: (pattern) => expected.push(pattern) };
  }

  async close(): Promise<void> {
    await reportWaits();
    await this.browser.close();
    await this.server.close();
    await checkCanvasBudget();
  }
}
