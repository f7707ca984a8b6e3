// Keyboard shortcuts for the whole page. A key goes to the focused control only where that control
// uses it: typing in a field, arrows in a menu or slider, Space and Enter on a button the keyboard
// reached. Anywhere else it is a shortcut, so Space pauses after a click on any button. Camera
// keys work where the picture (or nothing) has focus. The list of keys is shown in the page.

import type { FocusOrigin } from './focus-origin';

export interface Shortcut {
  /** `event.key` values, lower case. */
  readonly keys: readonly string[];
  /** How the page writes the keys. */
  readonly label: string;
  readonly what: string;
  /** Only while the picture (or nothing) has focus. */
  readonly onPicture?: boolean;
  /** With Shift held (else Shift must be up, except for keys that need it, such as +). */
  readonly shift?: boolean;
  /** Only while this holds (a mode's keys); the key is left alone otherwise. */
  readonly when?: () => boolean;
  run(): Promise<void> | void;
}

const SLIDER_KEYS = ['arrowleft', 'arrowright', 'arrowup', 'arrowdown', 'home', 'end', 'pageup', 'pagedown'];
/** Keys typed with Shift on common layouts, for which Shift says nothing. */
const SHIFTED = ['+', '_', '?'];

/** Whether the focused `target` uses `key` itself. */
function controlTakes(target: HTMLElement, key: string, fromPointer: boolean): boolean {
  if (target.isContentEditable || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT') return true;
  const activates = (key === ' ' || key === 'enter') && !fromPointer;
  if (target instanceof HTMLInputElement) {
    if (target.type === 'range') return SLIDER_KEYS.includes(key);
    if (target.type === 'checkbox' || target.type === 'radio') return activates;
    return true;
  }
  return ['BUTTON', 'SUMMARY', 'A'].includes(target.tagName) && activates;
}

export function bindShortcuts(
  shortcuts: readonly Shortcut[],
  picture: HTMLElement,
  focus: FocusOrigin,
  report: (error: unknown) => void,
): void {
  document.addEventListener('keydown', (event) => {
    if (event.defaultPrevented || event.ctrlKey || event.metaKey || event.altKey) return;
    const key = event.key.toLowerCase();
    const target = event.target instanceof HTMLElement ? event.target : null;
    if (target && target !== picture && controlTakes(target, key, focus.fromPointer(target))) return;
    const onPicture = !target || target === picture || target === document.body;
    const shortcut = shortcuts.find(
      (s) =>
        s.keys.includes(key) &&
        (onPicture || !s.onPicture) &&
        (s.when?.() ?? true) &&
        (SHIFTED.includes(key) || Boolean(s.shift) === event.shiftKey),
    );
    if (!shortcut) return;
    event.preventDefault();
    Promise.resolve(shortcut.run()).catch(report);
  });
}

/** The shortcuts as a headed definition list, for the page. */
export function listShortcuts(container: HTMLElement, shortcuts: readonly Shortcut[]): void {
  const heading = document.createElement('h2');
  heading.textContent = 'Keys';
  const list = document.createElement('dl');
  list.id = 'shortcuts';
  list.className = 'shortcuts';
  const seen = new Set<string>();
  for (const { label, what } of shortcuts) {
    if (seen.has(label)) continue;
    seen.add(label);
    const term = document.createElement('dt');
    const parts = label.split(' ');
    for (const [k, part] of parts.entries()) {
      if (k > 0) term.append(' ');
      // A + between two keys means "together" (Shift + arrows); a + on its own is the key.
      if (part === '+' && k > 0 && k < parts.length - 1) {
        term.append('+');
        continue;
      }
      const key = document.createElement('kbd');
      key.textContent = part;
      term.append(key);
    }
    const description = document.createElement('dd');
    description.textContent = what;
    list.append(term, description);
  }
  container.replaceChildren(heading, list);
}
