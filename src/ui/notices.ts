// The page's one notice area (an aria-live list over the top of the stage, so a notice never moves
// the picture): errors stay until dismissed or replaced, news clears itself after a while, and a
// notice with a key replaces the one before it with that key instead of piling up. A notice may
// fold a list of lines under "Show each" and offer one action button. Esc or "Dismiss all" clears
// them all. Text only: nothing here is ever parsed as HTML.

/** How long news ("Saved …", "Link copied") stays. */
export const NEWS_MS = 8000;
/** Notices without a key kept at most (the oldest go first). */
const MAX_UNKEYED = 4;

/** `news` clears itself after NEWS_MS; `error` and `progress` stay until cleared or dismissed. */
export type NoticeKind = 'error' | 'news' | 'progress';

/** A button in a notice that does one thing ("Copy a still link"). */
export interface NoticeAction {
  readonly label: string;
  run(): void;
}

export interface NoticeOptions {
  /** A later notice with the same key replaces this one. */
  readonly key?: string;
  readonly kind?: NoticeKind;
  /** Lines folded under the text, one each, shown on request. */
  readonly details?: readonly string[];
  readonly action?: NoticeAction;
}

export interface Notice {
  update(text: string, details?: readonly string[]): void;
  clear(): void;
  readonly kind: NoticeKind;
  readonly shown: boolean;
}

/** The folded lines of a notice: a disclosure the keyboard and a screen reader can open. */
function detailsElement(lines: readonly string[]): HTMLDetailsElement {
  const details = document.createElement('details');
  details.className = 'notice-details';
  const summary = document.createElement('summary');
  summary.textContent = 'Show each';
  const list = document.createElement('ul');
  for (const line of lines) {
    const item = document.createElement('li');
    item.textContent = line;
    list.append(item);
  }
  details.append(summary, list);
  return details;
}

export class Notices {
  private readonly keyed = new Map<string, Notice>();
  private readonly all = new Set<Notice>();

  /** `list` holds the notices; `dismissAll`, shown while two or more are, clears them all. */
  constructor(
    private readonly list: HTMLElement,
    private readonly dismissAll?: HTMLButtonElement,
  ) {
    dismissAll?.addEventListener('click', () => this.clearAll());
  }

  /** How many notices are shown. */
  get count(): number {
    return this.all.size;
  }

  show(text: string, options: NoticeOptions = {}): Notice {
    const { key, kind = 'error', action } = options;
    if (key !== undefined) this.keyed.get(key)?.clear();
    const item = document.createElement('li');
    item.className = `notice ${kind}`;
    if (key !== undefined) item.dataset.key = key;
    const body = document.createElement('div');
    body.className = 'notice-body';
    const message = document.createElement('span');
    message.className = 'notice-text';
    body.append(message);
    let folded: HTMLDetailsElement | null = null;
    const fill = (next: string, details: readonly string[] | undefined) => {
      message.textContent = next;
      const open = folded?.open ?? false;
      folded?.remove();
      folded = details && details.length > 0 ? detailsElement(details) : null;
      if (folded) {
        folded.open = open;
        message.after(folded);
      }
    };
    fill(text, options.details);
    if (action) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'notice-action';
      button.textContent = action.label;
      button.addEventListener('click', () => action.run());
      body.append(button);
    }
    const dismiss = document.createElement('button');
    dismiss.type = 'button';
    dismiss.className = 'dismiss';
    dismiss.textContent = '×';
    dismiss.setAttribute('aria-label', 'Dismiss notice');
    item.append(body, dismiss);
    this.list.append(item);
    let timer: ReturnType<typeof setTimeout> | null = null;
    const notice: Notice = {
      kind,
      update: (next, details) => fill(next, details),
      clear: () => {
        if (timer !== null) clearTimeout(timer);
        item.remove();
        this.all.delete(notice);
        if (key !== undefined && this.keyed.get(key) === notice) this.keyed.delete(key);
        this.reflect();
      },
      get shown() {
        return item.isConnected;
      },
    };
    dismiss.addEventListener('click', () => notice.clear());
    if (kind === 'news') timer = setTimeout(() => notice.clear(), NEWS_MS);
    this.all.add(notice);
    if (key !== undefined) this.keyed.set(key, notice);
    else this.dropOldUnkeyed();
    this.reflect();
    return notice;
  }

  /** Clears the notice with this key, if one is shown. */
  clear(key: string): void {
    this.keyed.get(key)?.clear();
  }

  /** Clears every notice (Esc, Dismiss all); a recording's progress stays, since it is still true. */
  clearAll(): void {
    for (const notice of [...this.all]) if (notice.kind !== 'progress') notice.clear();
  }

  /**
   * Shows `text` as the notice `key`, for a task that reports as it goes (the video recorder):
   * progress updates a progress notice in place; anything else replaces it.
   */
  follow(key: string, text: string, kind: NoticeKind): void {
    const shown = this.keyed.get(key);
    if (shown?.shown && shown.kind === 'progress' && kind === 'progress') shown.update(text);
    else this.show(text, { key, kind });
  }

  private dropOldUnkeyed(): void {
    const unkeyed = [...this.all].filter((notice) => ![...this.keyed.values()].includes(notice));
    for (const old of unkeyed.slice(0, Math.max(0, unkeyed.length - MAX_UNKEYED))) old.clear();
  }

  private reflect(): void {
    if (this.dismissAll) this.dismissAll.hidden = this.all.size < 2;
  }
}
