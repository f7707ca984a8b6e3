// A control's first use against the same change made again: from set() to the end of the first
// frame that shows it (torusApp.frame(), which waits for the change's pipelines), time frozen,
// the page open 10 s first (building ahead has that long). Each change is made, undone, then made
// again; in each of PAGES fresh pages (each a device of its own), and the medians reported.

import type { AppBrowser } from '../../tools/browser/app-browser';

/** The changes the first-use target names, from the defaults, each with what undoes it. */
export const CHANGES: readonly { name: string; change: Record<string, string>; undo: Record<string, string> }[] = [
  { name: 'Texture off', change: { texture: '0' }, undo: { texture: '1' } },
  { name: 'Shadows off', change: { shadows: '0' }, undo: { shadows: '1' } },
  { name: 'Highlights off', change: { specular: '0' }, undo: { specular: '1' } },
  { name: 'Anti-aliasing off', change: { aa: '0' }, undo: { aa: '1' } },
  { name: 'Filtering linear', change: { filter: 'linear' }, undo: { filter: 'nearest' } },
  { name: 'Filtering trilinear', change: { filter: 'trilinear' }, undo: { filter: 'nearest' } },
  { name: 'Filtering anisotropic', change: { filter: 'anisotropic' }, undo: { filter: 'nearest' } },
  { name: 'View normal', change: { view: 'normal' }, undo: { view: 'shaded' } },
  { name: 'View mask', change: { view: 'mask' }, undo: { view: 'shaded' } },
  { name: 'View uv', change: { view: 'uv' }, undo: { view: 'shaded' } },
  { name: 'View depth', change: { view: 'depth' }, undo: { view: 'shaded' } },
  { name: 'View shadow', change: { view: 'shadow' }, undo: { view: 'shaded' } },
  { name: 'r/R 0.01 (thin tube)', change: { r: '0.01' }, undo: { r: '0.4' } },
  { name: 'Pattern waves', change: { pattern: 'waves' }, undo: { pattern: 'checkered' } },
  { name: 'Pattern geometric', change: { pattern: 'geometric' }, undo: { pattern: 'checkered' } },
];

export interface FirstUse {
  readonly name: string;
  readonly firstMs: number;
  readonly againMs: number;
}

export interface FirstUses {
  /** Per change, the medians over the pages. */
  readonly uses: FirstUse[];
  /** Per page, seconds from its ready to the end of building ahead; null where it had not ended by the first change. */
  readonly builtAheadSeconds: (number | null)[];
}

/** Pages measured: a first use happens once per page, and one sample varies by 100 ms or more. */
export const PAGES = 3;

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)] ?? Number.NaN;
};

/** Every change in PAGES fresh pages; the medians of first and again per change. */
export async function measureFirstUse(session: AppBrowser): Promise<FirstUses> {
  const pages: { uses: FirstUse[]; builtAheadSeconds: number | null }[] = [];
  for (let k = 0; k < PAGES; k++) pages.push(await measureOnePage(session));
  const uses = CHANGES.map(({ name }, i) => ({
    name,
    firstMs: median(pages.map((page) => page.uses[i]?.firstMs ?? Number.NaN)),
    againMs: median(pages.map((page) => page.uses[i]?.againMs ?? Number.NaN)),
  }));
  return { uses, builtAheadSeconds: pages.map((page) => page.builtAheadSeconds) };
}

/** Every change in one fresh page at 944×750 (the desktop picture), time frozen. */
async function measureOnePage(session: AppBrowser): Promise<{ uses: FirstUse[]; builtAheadSeconds: number | null }> {
  const app = await session.open('size=944x750&animate=0&spinAxis=torus', { width: 1280, height: 800 });
  const opened = Date.now();
  let builtAheadSeconds: number | null = null;
  while (Date.now() - opened < 10_000) {
    await new Promise((done) => setTimeout(done, 100));
    if (builtAheadSeconds === null && !(await app.page.evaluate(() => window.torusApp.debug.buildingAhead())))
      builtAheadSeconds = (Date.now() - opened) / 1000;
  }
  const times = (await app.page.evaluate(
    `(async (changes) => {
      const t = window.torusApp;
      const timed = async (params) => {
        const started = performance.now();
        await t.set(params);
        await t.frame();
        return performance.now() - started;
      };
      const out = [];
      for (const c of changes) {
        const firstMs = await timed(c.change);
        await timed(c.undo);
        const againMs = await timed(c.change);
        await timed(c.undo);
        out.push({ name: c.name, firstMs, againMs });
      }
      return out;
    })(${JSON.stringify(CHANGES)})`,
  )) as FirstUse[];
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  return { uses: times, builtAheadSeconds };
}
