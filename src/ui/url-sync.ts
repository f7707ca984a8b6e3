// Every setting lives in the URL: the address is replaced (never pushed, so the history does not
// fill up) as the page opens, without the values it ignored, so that a reload is clean, then a
// moment after each change; "Copy link" copies this moment's picture. Its
// notice lasts until the picture changes (the link no longer shows it) or a few seconds pass.
// Page parameters beside the scene's (LinkExtras) ride along in both.

import type { AppEvents } from '../app/app-events';
import { EMBED_PARAM } from '../scene/page-params';
import { formatQuery, PARAM_NAMES, parseQuery, type ParamWarning } from '../scene/params';
import { BUILT_IN_PATTERNS, type SceneState } from '../scene/state';
import type { NoticeAction, Notices } from './notices';

export interface LinkedApp extends AppEvents {
  /** This moment's picture as a state that stands still (a fitted camera stays fitted). */
  stillState(): SceneState;
}

/** Page parameters an address carries beside the scene's (the inspector's point, say). */
export interface LinkExtras {
  /** The parameters now: URL names and value strings. */
  params(): Readonly<Record<string, string>>;
  /** Calls `listener` whenever the parameters change. */
  onChange(listener: () => void): void;
}

export const NO_EXTRAS: LinkExtras = { params: () => ({}), onChange: () => undefined };

/** An embedded picture's address keeps `embed=1`, so that a reload stays embedded. */
export const EMBED_EXTRAS: LinkExtras = { params: () => ({ [EMBED_PARAM]: '1' }), onChange: () => undefined };

/** The page an address is made for: `window.location`'s origin and path. */
export interface PagePlace {
  readonly origin: string;
  readonly pathname: string;
}

const DELAY_MS = 200;
const isSceneParam = (name: string): boolean => (PARAM_NAMES as readonly string[]).includes(name);
const BUILT_IN: readonly string[] = BUILT_IN_PATTERNS;

/**
 * The address of `state`'s picture on `page`: only the scene parameters that differ from the
 * defaults, then the `extras` (set over any scene parameter of the same name).
 */
export function stateLink(page: PagePlace, state: SceneState, extras: Readonly<Record<string, string>> = {}): string {
  const params = new URLSearchParams(formatQuery(state));
  for (const [name, value] of Object.entries(extras)) params.set(name, value);
  const query = params.toString();
  return `${page.origin}${page.pathname}${query ? `?${query}` : ''}`;
}

/**
 * The address `href` without the values the page ignored (`warnings`): later repeats of a name,
 * and every value of a name that could not be used, so that what the address shows is what is
 * used. Where that would not open `state` again from `defaults` (a fallback that touched another
 * parameter), the state's own link instead.
 */
export function addressWithoutIgnored(
  href: string,
  warnings: readonly ParamWarning[],
  state: SceneState,
  defaults: SceneState,
): string {
  const url = new URL(href);
  const dropped = new Set(warnings.filter((w) => !w.repeat).map((w) => w.name));
  const seen = new Set<string>();
  const kept = new URLSearchParams();
  for (const [name, value] of url.searchParams) {
    if (dropped.has(name) || seen.has(name)) continue;
    seen.add(name);
    kept.append(name, value);
  }
  const reopened = parseQuery(kept.toString(), defaults);
  if (reopened.warnings.length > 0 || formatQuery(reopened.state) !== formatQuery(state)) {
    return stateLink(url, state, Object.fromEntries([...kept].filter(([name]) => !isSceneParam(name))));
  }
  const query = kept.toString();
  return `${url.origin}${url.pathname}${query ? `?${query}` : ''}${url.hash}`;
}

/** The pattern is one of the user's own images, which a link cannot carry. */
export function showsOwnImage(state: SceneState): boolean {
  return !BUILT_IN.includes(state.pattern);
}

/** The address of this moment's picture on this page. */
export function currentLink(app: LinkedApp, extras: LinkExtras = NO_EXTRAS): string {
  return stateLink(window.location, app.stillState(), extras.params());
}

/** Calls `listener` whenever what the address shows may have changed. */
function onLinkChange(app: LinkedApp, extras: LinkExtras, listener: () => void): void {
  app.on('state', listener);
  extras.onChange(listener);
}

/** Replaces the address after each change with the link of the picture. */
export function bindUrlSync(app: LinkedApp, extras: LinkExtras = NO_EXTRAS): void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  const replace = () => {
    const link = currentLink(app, extras);
    if (link !== window.location.href) history.replaceState(history.state, '', link);
  };
  onLinkChange(app, extras, () => {
    if (timer !== null) return;
    timer = setTimeout(() => {
      timer = null;
      replace();
    }, DELAY_MS);
  });
}

/** What the notice of a copied link says it carries. */
export const LINK_CARRIES = {
  playing: 'it plays from the pose on screen when you copied it',
  still: 'it opens paused at this picture',
  stillAfterPlaying: 'it opens paused at the pose on screen when you first copied',
} as const;

export const COPY_STILL = 'Copy a still link';

/**
 * Copies the link; where the clipboard is refused, shows it selected for copying by hand. The
 * notice says what the link carries: while the torus plays, a link that plays from this pose, with
 * one click to copy the same pose paused instead (the picture exactly, as links promise while
 * paused); while paused, this picture.
 */
export function bindCopyLink(
  button: HTMLButtonElement,
  field: HTMLInputElement,
  notices: Notices,
  app: LinkedApp,
  extras: LinkExtras = NO_EXTRAS,
): void {
  let copied: string | null = null;
  onLinkChange(app, extras, () => {
    if (copied !== null && currentLink(app, extras) !== copied) {
      notices.clear('link');
      field.hidden = true;
      copied = null;
    }
  });
  const put = async (link: string, head: string, carries: string, own: boolean, action?: NoticeAction) => {
    const ownWords = own ? ' Your own image stays on this device: the link opens with a built-in pattern instead.' : '';
    const options = { key: 'link', kind: 'news', ...(action ? { action } : {}) } as const;
    try {
      await navigator.clipboard.writeText(link);
      field.hidden = true;
      notices.show(`${head}: ${carries}.${ownWords}`, options);
    } catch {
      field.value = link;
      field.hidden = false;
      field.select();
      const by = 'Copy the link from the field below the button (the clipboard was not available)';
      notices.show(`${by}; ${carries}.${ownWords}`, options);
    }
    copied = link;
  };
  const copy = async (): Promise<void> => {
    // The pose of this moment, captured once: the still link is the same picture.
    const state = app.stillState();
    const params = extras.params();
    const link = stateLink(window.location, state, params);
    history.replaceState(history.state, '', link);
    const own = showsOwnImage(state);
    if (!state.animate) return put(link, 'Link copied', LINK_CARRIES.still, own);
    const still = stateLink(window.location, { ...state, animate: false }, params);
    await put(link, 'Link copied', LINK_CARRIES.playing, own, {
      label: COPY_STILL,
      run: () => void put(still, 'Still link copied', LINK_CARRIES.stillAfterPlaying, own),
    });
  };
  button.addEventListener('click', () => void copy());
}
