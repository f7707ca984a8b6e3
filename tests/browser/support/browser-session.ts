// Headless Chromium with WebGPU on SwiftShader (flags from ../shared/webgpu-headless.md), driven by
// puppeteer-core against the production build. Page errors and console errors the test did not
// expect are collected as problems, and a test fails on any.

import { existsSync } from 'node:fs';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';
import { startStaticServer, type StaticServer } from './static-server';
import { reportWaits } from './waits';

const WEBGPU_FLAGS = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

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
    const browser = await puppeteer.launch({
      executablePath: chromiumPath(),
      headless: true,
      args: [...BASE_FLAGS, ...(options.webgpu === false ? [] : WEBGPU_FLAGS)],
      protocolTimeout: 300_000,
    });
    const session = new BrowserSession(browser, server);
    if (options.webgpu !== false) await session.warmUpWebGpu();
    return session;
  }

  /**
   * The first WebGPU page of a fresh Chromium sometimes gets no adapter ("A valid external Instance
   * reference no longer exists"); later pages are fine. Get one working device before any test.
   */
  private async warmUpWebGpu(): Promise<void> {
    const outcomes: string[] = [];
    for (let attempt = 0; attempt < 5; attempt++) {
      const page = await this.browser.newPage();
      await page.goto(`${this.server.url}favicon.svg`);
      const outcome = await page.evaluate(async () => {
        try {
          const adapter = await navigator.gpu?.requestAdapter();
          if (!adapter) return 'no adapter';
          (await adapter.requestDevice()).destroy();
          return 'ok';
        } catch (error) {
          return String(error);
        }
      });
      await page.close();
      if (outcome === 'ok') return;
      outcomes.push(outcome);
    }
    throw new Error(`WebGPU is unavailable in headless Chromium: ${outcomes.join('; ')}`);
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
    if (options.waitReady !== false) await page.evaluate(() => window.torusApp.ready);
    return { page, problems, expectConsole: (pattern) => expected.push(pattern) };
  }

  async close(): Promise<void> {
    reportWaits();
    await this.browser.close();
    await this.server.close();
  }
}
