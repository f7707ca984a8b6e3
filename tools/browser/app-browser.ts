// The app's production build in headless Chromium: a static server on 127.0.0.1 (WebGPU needs a
// secure context: about:blank and file:// have no navigator.gpu) and a browser, opening pages of
// the app in one browser context. Either both are its own (`start`), or it joins a browser and a
// server that outlive it (`connect`) in a fresh context, whose pages, storage and permissions no
// one else sees. Page errors and console errors not asked for are collected as problems; the
// browser tests fail on any, the benchmark prints them.

import puppeteer, { type Browser, type BrowserContext, type Page } from 'puppeteer-core';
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
  /** Build ahead in idle time (default true, as shipped); false opens the page with `ahead=0`. */
  readonly buildAhead?: boolean;
  /** Runs before navigation (request interception, emulation, scripts for the new document). */
  readonly beforeNavigation?: (page: Page) => Promise<void>;
}

/** A browser and a server this object owns (closed with it), or ones it joined (left running). */
export interface BrowserParts {
  readonly browser: Browser;
  readonly server: StaticServer;
  readonly context: BrowserContext;
  readonly owned: boolean;
}

export class AppBrowser {
  readonly browser: Browser;
  readonly server: StaticServer;
  /** Where this object opens its pages: the browser's default context when it owns the browser. */
  readonly context: BrowserContext;
  private readonly owned: boolean;

  protected constructor(parts: BrowserParts) {
    this.browser = parts.browser;
    this.server = parts.server;
    this.context = parts.context;
    this.owned = parts.owned;
  }

  /** A server and a browser of its own, with WebGPU unless `webgpu` is false. */
  static async start(options: { webgpu?: boolean } = {}): Promise<AppBrowser> {
    return new AppBrowser(await AppBrowser.launch(options));
  }

  protected static async launch(options: { webgpu?: boolean }): Promise<BrowserParts> {
    const server = await startStaticServer();
    const browser = await launchChromium(options);
    // No warm-up page: the app retries a GPU process that answers late (src/gpu/gpu-context.ts),
    // and fresh launches opening the app first started cleanly (docs/reliability.md).
    return { server, browser, context: browser.defaultBrowserContext(), owned: true };
  }

  /** Joins the browser at `endpoint` in a fresh context, serving from `serverUrl`; neither is closed with it. */
  protected static async join(endpoint: string, serverUrl: string): Promise<BrowserParts> {
    const browser = await puppeteer.connect({ browserWSEndpoint: endpoint, protocolTimeout: 300_000 });
    const context = await browser.createBrowserContext();
    // A blank tab that stays open: a page opened in a context with no page open gets a new window,
    // which made each such load about 1 s and 2 CPU seconds dearer than one beside an open tab
    // (docs/results/2026-12-18-suite-cpu.md). A launched browser's default context has its first tab.
    await context.newPage();
    const server: StaticServer = { url: serverUrl, close: () => Promise.resolve() };
    return { server, browser, context, owned: false };
  }

  url(query = ''): string {
    return `${this.server.url}${query ? `?${query}` : ''}`;
  }

  async open(query = '', options: OpenOptions = {}): Promise<AppPage> {
    const page = await this.context.newPage();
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
    const ahead = options.buildAhead === false ? 'ahead=0' : '';
    await page.goto(this.url([query, ahead].filter(Boolean).join('&')), { waitUntil: 'load' });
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

  /** Closes what it owns; a joined browser only loses this object's context and connection. */
  async close(): Promise<void> {
    if (this.owned) {
      await this.browser.close();
      await this.server.close();
      return;
    }
    await this.context.close();
    await this.browser.disconnect();
  }

  /** Told the drawing-buffer size of each page that became ready. */
  protected opened(_width: number, _height: number): void {}
}
