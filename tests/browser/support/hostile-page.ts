// Drives one page with hostile parameter sets: builds a set's values inside the page and applies
// it, checks the picture (of the state's size, and not blank once the torus is framed), and keeps
// track of what the page did since the last look (errors, text parsed as HTML, hostile markers).

import type { Page } from 'puppeteer-core';
import type { AppPage } from './browser-session';
import type { HostileSet } from './hostile-params';
import { HOSTILE_MARKER } from './hostile-values';
import { assertNotBlank, readCanvas, type Image } from './images';
import { markupReport } from './markup-guard';
import { fixedSize, stateViolations, type ReportedState } from './valid-state';

/**
 * Below this a canvas may rightly show a single colour (a tube of 5 % of R is half a pixel wide in
 * an 8-pixel strip, and can miss every pixel centre): the blankness check then draws at 48×48.
 */
const MIN_PICTURE_SIDE = 48;

/** Builds the set's values in the page (NaN, -0, symbols and the rest do not survive JSON), applies it and draws. */
export function applyInPage(page: Page, set: HostileSet): Promise<{ state: ReportedState; error: string | null }> {
  return page.evaluate(async ({ shape, entries }) => {
    const build = (value: (typeof entries)[number][1]): unknown => {
      if ('text' in value) return value.text;
      if ('number' in value) return Number(value.number);
      const others: Record<string, () => unknown> = {
        null: () => null,
        undefined: () => undefined,
        true: () => true,
        false: () => false,
        numberArray: () => [1, 2, 3],
        emptyArray: () => [],
        object: () => ({ value: 1 }),
        symbol: () => Symbol('hostile'),
        bigint: () => BigInt(10),
        function: () => () => 1,
      };
      return others[value.other]?.();
    };
    const object = Object.fromEntries(entries.map(([name, value]) => [name, build(value)]));
    const notObject: Record<string, unknown> = {
      null: null,
      text: 'R=2&view=normal',
      number: 42,
      array: ['view', 'normal'],
    };
    const params = (shape === 'object' ? object : notObject[shape]) as Record<string, unknown>;
    let error: string | null = null;
    try {
      await window.torusApp.set(params);
      await window.torusApp.frame();
    } catch (failure) {
      error = String(failure);
    }
    return { state: window.torusApp.state(), error };
  }, set);
}

/**
 * The canvas has the state's size; then, with the torus framed (eye = target falls back to the
 * fitted view, by the contract) in a view that must show it, the picture is not blank.
 */
export async function pictureProblems(
  page: Page,
  state: ReportedState,
): Promise<{ problems: string[]; state: ReportedState }> {
  const problems: string[] = [];
  const size = fixedSize(state);
  const image = await readCanvas(page);
  if (size && (image.width !== size.width || image.height !== size.height)) {
    problems.push(`canvas is ${image.width}x${image.height}, state says ${state.size}`);
  }
  const R = Number(state.R);
  // A tube under 5 % of R, a wide fov, the diagnostic solver, a sliver of a canvas or a torus
  // turning edge-on (a tilt speed) may rightly miss every pixel centre.
  const framing: Record<string, string> = {
    eye: '0,0,0',
    target: '0,0,0',
    view: 'shaded',
    fov: '45',
    solver: 'robust',
    tilt: '28',
    tiltSpeed: '0',
  };
  if (Number(state.r) < 0.05 * R) framing.r = String(0.4 * R);
  const sliver = (picture: Image) => picture.width < MIN_PICTURE_SIDE || picture.height < MIN_PICTURE_SIDE;
  if (sliver(image)) framing.size = '48x48';
  const frame = () =>
    page.evaluate(async (params) => {
      await window.torusApp.set(params);
      return window.torusApp.state();
    }, framing);
  let framed = await frame();
  let picture = await readCanvas(page);
  // Controls built after the first frame can leave a small window's canvas a sliver by now.
  if (sliver(picture) && framing.size === undefined) {
    framing.size = '48x48';
    framed = await frame();
    picture = await readCanvas(page);
  }
  try {
    assertNotBlank(picture);
  } catch (error) {
    problems.push(`framed with ${JSON.stringify(framing)}: ${(error as Error).message}`);
  }
  problems.push(...stateViolations(framed).map((v) => `after framing: ${v}`));
  return { problems, state: framed };
}

/** Follows what a page has shown so far, so that each set answers only for what it added. */
export class PageWatch {
  private writes = 0;
  private readonly marked = new Set<string>();
  private problems = 0;
  private ran: unknown = undefined;

  constructor(private readonly app: AppPage) {}

  async news(): Promise<string[]> {
    const report = await markupReport(this.app.page, HOSTILE_MARKER);
    const found = report.writes.slice(this.writes).map((w) => `text parsed as HTML: ${w}`);
    found.push(...report.marked.filter((m) => !this.marked.has(m)).map((m) => `marker in the DOM: ${m}`));
    if (report.hostileRan !== this.ran) found.push(`a hostile script ran: ${String(report.hostileRan)}`);
    found.push(...this.app.problems.slice(this.problems));
    this.writes = report.writes.length;
    for (const m of report.marked) this.marked.add(m);
    this.ran = report.hostileRan;
    this.problems = this.app.problems.length;
    return found;
  }
}
