// The browser project's global setup: one static server of dist/ and one headless Chromium for the
// whole run, instead of one per test file. Each file connects to it and works in a browser context
// of its own (tests/browser/support/browser-session.ts), so that its pages, storage, permissions
// and downloads stay its own. Both are stopped when the run ends, whatever happened.

import type { TestProject } from 'vitest/node';
import { launchChromium } from '../../tools/browser/chromium';
import { startStaticServer } from '../../tools/browser/static-server';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The shared Chromium's DevTools WebSocket, for puppeteer.connect(). */
    sharedChromium: string;
    /** The shared static server's URL of the app, ending in its sub-path. */
    sharedServer: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const server = await startStaticServer();
  const browser = await launchChromium().catch(async (error: unknown) => {
    await server.close();
    throw error;
  });
  project.provide('sharedChromium', browser.wsEndpoint());
  project.provide('sharedServer', server.url);
  return async () => {
    await browser.close();
    await server.close();
  };
}
