// A vitest reporter that prints, after a run, each browser test file's time against its budget in
// docs/testing.md, and the total against the suite's. It never fails a run: time depends on the
// machine and its load. What does fail is work (a larger canvas than the budget allows, checked by
// the harness) and a budget table that leaves a test file out (tests/unit/browser-budget.test.ts).

import { relative } from 'node:path';
import type { Reporter, TestModule } from 'vitest/node';
import { ROOT, readBudget } from './test-budget';

export default class BudgetReporter implements Reporter {
  onTestRunEnd(modules: ReadonlyArray<TestModule>): void {
    const browser = modules.filter((m) => m.project.name === 'browser' && m.state() !== 'skipped');
    if (browser.length === 0) return;
    const budget = readBudget();
    let total = 0;
    const lines = browser.map((module) => {
      const file = relative(ROOT, module.moduleId);
      const seconds = module.diagnostic().duration / 1000;
      total += seconds;
      const allowed = budget.files.get(file)?.seconds;
      const mark =
        allowed === undefined ? '  (no budget in docs/testing.md)' : seconds > allowed ? '  over budget' : '';
      return `  ${file.padEnd(44)} ${seconds.toFixed(1).padStart(6)} s of ${String(allowed ?? '?').padStart(3)} s${mark}`;
    });
    const suite = browser.length === budget.files.size ? ` of ${budget.seconds} s for the suite` : '';
    console.log(
      `\nBrowser test time against docs/testing.md (reported, not asserted):\n${lines.join('\n')}\n` +
        `  ${'all of the above'.padEnd(44)} ${total.toFixed(1).padStart(6)} s${suite}\n`,
    );
  }
}
