// The browser suite's budget, read from its one written source: the table in docs/testing.md
// between the budget markers. Each test file has seconds (what it may take on the unloaded 2-core
// machine: reported, never asserted) and a largest canvas (checked: drawing more pixels fails).

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

export const ROOT = resolve(import.meta.dirname, '../..');
export const BUDGET_DOC = resolve(ROOT, 'docs/testing.md');

/** The canvas a browser test may use without saying why: SwiftShader draws every pixel on the CPU. */
export const SMALL_CANVAS = { width: 320, height: 240 } as const;

export interface FileBudget {
  readonly seconds: number;
  readonly canvas: { readonly width: number; readonly height: number };
  readonly why: string;
}

export interface SuiteBudget {
  /** Seconds for the whole browser suite. */
  readonly seconds: number;
  /** By path from the repository root, e.g. `tests/browser/soak.test.ts`. */
  readonly files: ReadonlyMap<string, FileBudget>;
}

const FILE_ROW = /^\|\s*`(tests\/browser\/[\w-]+\.test\.ts)`\s*\|\s*(\d+)\s*\|\s*(\d+)\s*×\s*(\d+)\s*\|\s*(.*?)\s*\|$/;
const SUITE_ROW = /^\|\s*\*\*the browser suite\*\*\s*\|\s*\*\*(\d+)\*\*\s*\|/;

/** Parses the budget table; throws naming the line it cannot read. */
export function parseBudget(markdown: string): SuiteBudget {
  const begin = markdown.indexOf('<!-- budget:begin -->');
  const end = markdown.indexOf('<!-- budget:end -->');
  if (begin < 0 || end < begin) throw new Error('docs/testing.md has no <!-- budget:begin/end --> table');
  const files = new Map<string, FileBudget>();
  let seconds: number | null = null;
  for (const line of markdown.slice(begin, end).split('\n').slice(1)) {
    const row = line.trim();
    if (!row.startsWith('|') || /^\|\s*(file|-)/.test(row)) continue;
    const suite = SUITE_ROW.exec(row);
    const file = FILE_ROW.exec(row);
    if (suite) seconds = Number(suite[1]);
    else if (file) {
      const [, path = '', budget, width, height, why = ''] = file;
      if (files.has(path)) throw new Error(`docs/testing.md lists ${path} twice`);
      files.set(path, { seconds: Number(budget), canvas: { width: Number(width), height: Number(height) }, why });
    } else throw new Error(`docs/testing.md: a budget row that does not read: ${row}`);
  }
  if (seconds === null) throw new Error('docs/testing.md: the budget table has no "the browser suite" row');
  return { seconds, files };
}

export const readBudget = (): SuiteBudget => parseBudget(readFileSync(BUDGET_DOC, 'utf8'));
