// Keyboard shortcuts for the whole page, ignored while a form control has focus (so Space still
// presses a focused button and arrows still move a slider) or a modifier key is held.

import { nextPattern, toggleTexture, togglePlaying, type ControlledApp } from './controls';

interface Shortcut {
  /** `event.key`, lower case. */
  readonly key: string;
  readonly label: string;
  readonly what: string;
  run(app: ControlledApp): Promise<void>;
}

const SHORTCUTS: readonly Shortcut[] = [
  { key: ' ', label: 'Space', what: 'pause / play', run: togglePlaying },
  { key: 't', label: 'T', what: 'texture on / off', run: toggleTexture },
  { key: 'n', label: 'N', what: 'next pattern', run: (app) => app.set({ pattern: nextPattern(app) }) },
  { key: 'r', label: 'R', what: 'reset the view', run: (app) => app.resetView() },
];

function inFormControl(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return target.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA', 'BUTTON', 'SUMMARY'].includes(target.tagName);
}

export function bindShortcuts(app: ControlledApp, report: (error: unknown) => void): void {
  document.addEventListener('keydown', (event) => {
    if (event.defaultPrevented || event.ctrlKey || event.metaKey || event.altKey || inFormControl(event.target)) return;
    const shortcut = SHORTCUTS.find(({ key }) => key === event.key.toLowerCase());
    if (!shortcut) return;
    event.preventDefault();
    shortcut.run(app).catch(report);
  });
}

/** The shortcuts as a definition list, for the page. */
export function listShortcuts(list: HTMLElement): void {
  for (const { label, what } of SHORTCUTS) {
    const term = document.createElement('dt');
    const key = document.createElement('kbd');
    key.textContent = label;
    term.append(key);
    const description = document.createElement('dd');
    description.textContent = what;
    list.append(term, description);
  }
}
