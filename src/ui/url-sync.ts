// Every setting lives in the URL: the address is replaced (never pushed, so the history does not
// fill up) a moment after the state changes, and "Copy link" copies this moment's picture. Its
// notice lasts until the picture changes (the link no longer shows it) or a few seconds pass.

import type { Notices } from './notices';

export interface LinkedApp {
  urlQuery(): string;
  subscribe(listener: () => void): void;
}

export interface CopiedApp extends LinkedApp {
  /** The pattern shown is one of the user's own images, which a link cannot carry. */
  showsOwnImage(): boolean;
}

const DELAY_MS = 200;

export function currentLink(app: LinkedApp): string {
  const query = app.urlQuery();
  return `${window.location.origin}${window.location.pathname}${query ? `?${query}` : ''}`;
}

export function bindUrlSync(app: LinkedApp): void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  app.subscribe(() => {
    if (timer !== null) return;
    timer = setTimeout(() => {
      timer = null;
      const link = currentLink(app);
      if (link !== window.location.href) history.replaceState(history.state, '', link);
    }, DELAY_MS);
  });
}

/** Copies the link; where the clipboard is refused, shows it selected for copying by hand. */
export function bindCopyLink(
  button: HTMLButtonElement,
  field: HTMLInputElement,
  notices: Notices,
  app: CopiedApp,
): void {
  let copied: string | null = null;
  app.subscribe(() => {
    if (copied !== null && currentLink(app) !== copied) {
      notices.clear('link');
      field.hidden = true;
      copied = null;
    }
  });
  const copy = async (): Promise<void> => {
    const link = currentLink(app);
    history.replaceState(history.state, '', link);
    const own = app.showsOwnImage()
      ? ' Your own image stays on this device: the link opens with a built-in pattern instead.'
      : '';
    try {
      await navigator.clipboard.writeText(link);
      field.hidden = true;
      notices.show(`Link copied.${own}`, { key: 'link', kind: 'news' });
    } catch {
      field.value = link;
      field.hidden = false;
      field.select();
      notices.show(`Copy the link from the field below the button (the clipboard was not available).${own}`, {
        key: 'link',
        kind: 'news',
      });
    }
    copied = link;
  };
  button.addEventListener('click', () => void copy());
}
