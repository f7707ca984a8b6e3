// Every setting lives in the URL: the address is replaced (never pushed, so the history does not
// fill up) a moment after the state changes, and "Copy link" copies this moment's picture.

export interface LinkedApp {
  urlQuery(): string;
  subscribe(listener: () => void): void;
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
  status: HTMLElement,
  app: LinkedApp,
): void {
  const copy = async (): Promise<void> => {
    const link = currentLink(app);
    history.replaceState(history.state, '', link);
    try {
      await navigator.clipboard.writeText(link);
      status.textContent = 'Link copied. Links carry built-in patterns only; your own images stay on this device.';
      field.hidden = true;
    } catch {
      field.value = link;
      field.hidden = false;
      field.select();
      status.textContent = 'Copy the link from the field (the clipboard was not available).';
    }
  };
  button.addEventListener('click', () => void copy());
}
