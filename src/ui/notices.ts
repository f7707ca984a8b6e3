// The page's one notice area (an aria-live list over the top of the stage, so a notice never moves
// the picture): errors stay until dismissed or replaced, news clears itself after a while, and a
// notice with a key replaces the one before it with that key instead of piling up. Text only:
// nothing here is ever parsed as HTML.

/** How long news ("Saved …", "Link copied") stays. */
export const NEWS_MS = 8000;
/** Notices without a key kept at most (the oldest go first). */
const MAX_UNKEYED = 4;

/** `news` clears itself after NEWS_MS; `error` and `progress` stay until cleared or dismissed. */
export type NoticeKind = 'error' | 'news' | 'progress';

export interface NoticeOptions {
  /** A later notice with the same key replaces this one. */
  readonly key?: string;
  readonly kind?: NoticeKind;
}

export interface Notice {
  update(text: string): void;
  clear(): void;
  readonly kind: NoticeKind;
  readonly shown: boolean;
}

export class Notices {
  private readonly keyed = new Map<string, Notice>();

  constructor(private readonly list: HTMLElement) {}

  show(text: string, options: NoticeOptions = {}): Notice {
    const { key, kind = 'error' } = options;
    if (key !== undefined) this.keyed.get(key)?.clear();
    const item = document.createElement('li');
    item.className = `notice ${kind}`;
    if (key !== undefined) item.dataset.key = key;
    const message = document.createElement('span');
    message.textContent = text;
    const dismiss = document.createElement('button');
    dismiss.type = 'button';
    dismiss.className = 'dismiss';
    dismiss.textContent = '×';
    dismiss.setAttribute('aria-label', 'Dismiss notice');
    item.append(message, dismiss);
    this.list.append(item);
    let timer: ReturnType<typeof setTimeout> | null = null;
    const notice: Notice = {
      kind,
      update: (next) => void (message.textContent = next),
      clear: () => {
        if (timer !== null) clearTimeout(timer);
        item.remove();
        if (key !== undefined && this.keyed.get(key) === notice) this.keyed.delete(key);
      },
      get shown() {
        return item.isConnected;
      },
    };
    dismiss.addEventListener('click', () => notice.clear());
    if (kind === 'news') timer = setTimeout(() => notice.clear(), NEWS_MS);
    if (key !== undefined) this.keyed.set(key, notice);
    else this.dropOldUnkeyed();
    return notice;
  }

  /** Clears the notice with this key, if one is shown. */
  clear(key: string): void {
    this.keyed.get(key)?.clear();
  }

  /**
   * Shows the text of `status`, a status line another part of the page keeps (the video
   * recorder's), as the notice `key` whenever it changes: progress is updated in place, and
   * empty text clears the notice.
   */
  mirror(status: HTMLElement, key: string, kindOf: (text: string) => NoticeKind): void {
    const follow = () => {
      const text = status.textContent ?? '';
      const shown = this.keyed.get(key);
      if (!text) this.clear(key);
      else if (shown?.shown && shown.kind === 'progress' && kindOf(text) === 'progress') shown.update(text);
      else this.show(text, { key, kind: kindOf(text) });
    };
    new MutationObserver(follow).observe(status, { childList: true, characterData: true, subtree: true });
  }

  private dropOldUnkeyed(): void {
    const unkeyed = [...this.list.children].filter((child) => !(child as HTMLElement).dataset.key);
    for (const old of unkeyed.slice(0, Math.max(0, unkeyed.length - MAX_UNKEYED))) old.remove();
  }
}
