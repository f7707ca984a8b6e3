// The browser suite's budget (docs/testing.md) covers the suite as it is: a row for every browser
// test file and none for a file that is gone, a reason for every canvas larger than 320×240, and
// files whose seconds fit the suite's. Times themselves are never asserted (see the reporter).

import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT, SMALL_CANVAS, parseBudget, readBudget } from '../support/test-budget';

const budget = readBudget();
const browserFiles = readdirSync(resolve(ROOT, 'tests/browser'))
  .filter((name) => name.endsWith('.test.ts'))
  .map((name) => `tests/browser/${name}`);

describe('the browser test budget', () => {
  it('has a row for every browser test file, and none for a file that does not exist', () => {
    const listed = [...budget.files.keys()];
    expect(
      browserFiles.filter((file) => !listed.includes(file)),
      'files without a row',
    ).toEqual([]);
    expect(
      listed.filter((file) => !browserFiles.includes(file)),
      'rows without a file',
    ).toEqual([]);
  });

  it('gives a reason for every canvas larger than 320×240', () => {
    const unexplained = [...budget.files]
      .filter(([, row]) => row.canvas.width * row.canvas.height > SMALL_CANVAS.width * SMALL_CANVAS.height)
      .filter(([, row]) => row.why.trim() === '')
      .map(([file]) => file);
    expect(unexplained).toEqual([]);
  });

  it("keeps the files' seconds within the suite's", () => {
    const total = [...budget.files.values()].reduce((sum, row) => sum + row.seconds, 0);
    expect(total, `the files' seconds add up to ${total}`).toBeLessThanOrEqual(budget.seconds);
  });

  it('refuses a table it cannot read, rather than reading less of it', () => {
    const table = (rows: string) =>
      `<!-- budget:begin -->\n| file | seconds | largest canvas | why |\n${rows}\n<!-- budget:end -->`;
    const suite = '| **the browser suite** | **10** | | |';
    expect(() => parseBudget(table(`| tests/browser/a.test.ts | 5 | 320×240 | |\n${suite}`))).toThrow(/does not read/);
    expect(() => parseBudget(table('| `tests/browser/a.test.ts` | 5 | 320×240 | |'))).toThrow(/browser suite/);
    const parsed = parseBudget(table(`| \`tests/browser/a.test.ts\` | 5 | 640×480 | big |\n${suite}`));
    expect(parsed.files.get('tests/browser/a.test.ts')).toEqual({
      seconds: 5,
      canvas: { width: 640, height: 480 },
      why: 'big',
    });
  });
});
