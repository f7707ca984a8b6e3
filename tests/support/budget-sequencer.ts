// Starts the browser files in the order of their budgets, the longest first: with two files at a
// time, a long file started last would leave one worker waiting on it at the end of the run. The
// unit files keep vitest's order (they have no budget and take milliseconds).

import { relative } from 'node:path';
import { BaseSequencer, type TestSpecification } from 'vitest/node';
import { ROOT, readBudget } from './test-budget';

export default class BudgetSequencer extends BaseSequencer {
  override async sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const sorted = await super.sort(files);
    const { files: budgets } = readBudget();
    const seconds = (file: TestSpecification) => budgets.get(relative(ROOT, file.moduleId))?.seconds ?? 0;
    return sorted
      .map((file, index) => ({ file, index }))
      .sort((a, b) => seconds(b.file) - seconds(a.file) || a.index - b.index)
      .map(({ file }) => file);
  }
}
