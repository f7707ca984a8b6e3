// The app's production build in headless Chromium: a static server on 127.0.0.1 (WebGPU needs a
// secure context: about:blank and file:// have no navigator.gpu) and one browser, opening pages of
// the app. Page errors and console errors not asked for are collected as problems; the browser
// tests fail on any, the benchmark prints them.

import type { Browser, Page } from 'puppeteer-core';
import { launchChromium } from './chromium';
import { startStaticServer, type StaticServer } from './static-server';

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

export class AppBrowser {
  protected constructor(
    readonly browser: Browser,
    readonly server: StaticServer,
  ) {}

  /** The server and a browser, with WebGPU unless `webgpu` is false. */
  static async start(options: { webgpu?: boolean } = {}): Promise<AppBrowser> {
    const [server, browser] = await AppBrowser.launch(options);
    return new AppBrowser(browser, server);
  }

  protected static async launch(options: { webgpu?: boolean }): Promise<[StaticServer, Browser]> {
    const server = await startStaticServer();
    const browser = await launchChromium(options);
    // No warm-up page: the app retries a GPU process that answers late (src/gpu/gpu-context.ts),
    // and fresh launches opening the app first started cleanly (docs/reliability.md).
    return [server, browser];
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
      this.opened(canvas[0] ?? 0, canvas[1] ?? 0);
    }
    return { page, problems, expectConsole: (pattern) => expected.push(pattern) };
  }

  async close(): Promise<void> {
    await this.browser.close();
    await this.server.close();
  }

  /** Told the drawing-buffer size of each page that became ready. */
  protected opened(_width: number, _height: number): void {}
}
