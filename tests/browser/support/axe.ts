// The one accessibility check of the browser tests: axe-core run on the page as it is now, its
// violations as "rule: the elements it found", empty when there are none.

import { createRequire } from 'node:module';
import type { Frame, Page } from 'puppeteer-core';

const AXE_PATH = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

interface AxeResult {
  readonly violations: readonly { id: string; nodes: readonly { target: string[] }[] }[];
}

/** axe-core's violations on `target` (a page, or a frame in one), each "rule-id: selector, selector". */
export async function axeViolations(target: Page | Frame): Promise<string[]> {
  await target.addScriptTag({ path: AXE_PATH });
  return target.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(): Promise<AxeResult> } }).axe;
    const result = await axe.run();
    return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}
