// Files the page saves, waited for as Chromium reports them complete (Browser.downloadProgress
// events), never by watching the folder: the file under its final name is then fully written.

import { mkdirSync, readdirSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BrowserContext, Connection } from 'puppeteer-core';
import { waitForEvent } from './waits';

export interface Downloads {
  /** The path of the next download named `name`, once it is complete; fails after `timeoutMs`. */
  saved(name: string, timeoutMs?: number): Promise<string>;
  /** The names in the download folder, for failure messages. */
  listed(): string[];
}

/**
 * The browser-level connection of `context`'s browser, reached through a page's session: where
 * several clients share one browser, `browser.target()` may be another client's, gone when it is.
 */
async function browserConnection(context: BrowserContext): Promise<Connection> {
  const page = await context.newPage();
  try {
    const connection = (await page.createCDPSession()).connection();
    if (!connection) throw new Error('the page has no connection to the browser');
    return connection;
  } finally {
    await page.close();
  }
}

/** The download behaviour of `context` alone, as the Browser domain takes it. */
const inContext = (context: BrowserContext) => (context.id === undefined ? {} : { browserContextId: context.id });

/** Refuses every download of `context`'s pages. */
export async function denyDownloads(context: BrowserContext): Promise<void> {
  const connection = await browserConnection(context);
  await connection.send('Browser.setDownloadBehavior', { behavior: 'deny', ...inContext(context) });
}

/**
 * Sends the downloads of `context`'s pages to `folder` (emptied first) and follows them by file
 * name. The browser reports every context's downloads: those saved elsewhere are not this one's.
 */
export async function followDownloads(context: BrowserContext, folder: string): Promise<Downloads> {
  rmSync(folder, { recursive: true, force: true });
  mkdirSync(folder, { recursive: true });
  const client = await browserConnection(context);
  const names = new Map<string, string>();
  // Per file name, the downloads that completed and the calls still waiting, each taken once: a
  // name saved twice is two downloads (Chromium writes the second as "name (1)").
  const finished = new Map<string, string[]>();
  const waiting = new Map<string, ((path: string) => void)[]>();
  const take = (name: string): Promise<string> => {
    const path = finished.get(name)?.shift();
    if (path !== undefined) return Promise.resolve(path);
    return new Promise((done) => waiting.set(name, [...(waiting.get(name) ?? []), done]));
  };
  client.on('Browser.downloadWillBegin', (event) => names.set(event.guid, event.suggestedFilename));
  client.on('Browser.downloadProgress', (event) => {
    const name = names.get(event.guid);
    if (event.state !== 'completed' || !name) return;
    const path = event.filePath ?? resolve(folder, name);
    if (!path.startsWith(folder)) return;
    const waiter = waiting.get(name)?.shift();
    if (waiter) waiter(path);
    else finished.set(name, [...(finished.get(name) ?? []), path]);
  });
  await client.send('Browser.setDownloadBehavior', {
    behavior: 'allow',
    downloadPath: folder,
    eventsEnabled: true,
    ...inContext(context),
  });
  return {
    saved: (name, timeoutMs = 180_000) => waitForEvent(`the download ${name} to complete`, take(name), timeoutMs),
    listed: () => readdirSync(folder),
  };
}
