// Notices about the state: each value a link (or set()) asked for that could not be used is named
// once, in words ("The link's pattern "plaid" was ignored: it is no pattern this page has; using
// the checkered pattern."), and a notice clears itself once its parameter changes, since it no
// longer describes the picture. A value is quoted only when it is short plain text; anything else
// is described, never echoed into the page.

import type { AppEvents } from '../app/app-events';
import { formatParam, PAGE_PARAM_NAMES, PARAM_NAMES, type ParamName, type ParamWarning } from '../scene/params';
import type { SceneState } from '../scene/state';
import type { Notices } from './notices';

export interface NoticedApp extends AppEvents {
  getState(): SceneState;
}

/** Where a warning came from: the page's address, or a later change. */
export type WarningSource = 'link' | 'change';

const PLAIN = /^[\w .,+-]{1,40}$/;
const quoted = (text: string | null): string | null => (text !== null && PLAIN.test(text) ? `"${text}"` : null);
const isParam = (name: string): name is ParamName => (PARAM_NAMES as readonly string[]).includes(name);
/** A parameter of the page rather than the scene (the inspector's point): named, but not followed. */
const isPageParam = (name: string): boolean => PAGE_PARAM_NAMES.includes(name);

/** The sentence a person reads for one warning. */
export function warningText(warning: ParamWarning, source: WarningSource): string {
  const name = quoted(warning.name) ?? 'whose name cannot be shown';
  const value = quoted(warning.value) ?? 'value';
  const using = warning.using === null ? '' : `; using ${warning.using}`;
  const subject = isParam(warning.name) || isPageParam(warning.name) ? `${warning.name} ${value}` : `parameter ${name}`;
  const start = source === 'link' ? `The link's ${subject}` : `The ${subject}`;
  return `${start} was ignored: it ${warning.reason}${using}.`;
}

interface Followed {
  readonly param: ParamName;
  /** The parameter's value when the notice was shown. */
  readonly baseline: string | null;
  readonly clear: () => void;
}

export class StateNotices {
  private pending: [ParamWarning, WarningSource][] = [];
  private followed = new Map<string, Followed>();

  constructor(
    private readonly notices: Notices,
    private readonly app: NoticedApp,
  ) {
    app.on('state', ({ state }) => this.follow(state));
  }

  /**
   * Names `warning` on the page. Warnings of one moment are shown together once that moment's
   * change is in the state, one notice a parameter.
   */
  warn(warning: ParamWarning, source: WarningSource): void {
    if (this.pending.length === 0) queueMicrotask(() => this.flush());
    this.pending.push([warning, source]);
  }

  /** A notice about `param` as it is now (a pattern that could not be loaded, say). */
  about(message: string, param: ParamName): void {
    this.track(`about:${param}`, param, message);
  }

  private flush(): void {
    const batch = this.pending;
    this.pending = [];
    const unknown = batch.filter(([w]) => !isParam(w.name) && !isPageParam(w.name));
    for (const [warning, source] of batch) {
      if (isPageParam(warning.name)) this.notices.show(warningText(warning, source), { key: `param:${warning.name}` });
      if (!isParam(warning.name)) continue;
      this.track(`param:${warning.name}`, warning.name, warningText(warning, source));
    }
    const first = unknown[0];
    if (!first) return;
    const names = unknown.map(([w]) => quoted(w.name)).filter((n): n is string => n !== null);
    const listed = names.length > 0 ? names.join(', ') : 'whose names cannot be shown';
    const plural = unknown.length > 1 ? 'parameters' : 'parameter';
    const start = first[1] === 'link' ? `The link's ${plural}` : `The ${plural}`;
    const text = `${start} ${listed} ${unknown.length > 1 ? 'were' : 'was'} ignored: ${unknown.length > 1 ? 'they are' : 'it is'} no parameter of this page (names are case-sensitive).`;
    this.notices.show(text, { key: 'param:unknown' });
  }

  private track(key: string, param: ParamName, text: string): void {
    const notice = this.notices.show(text, { key });
    const baseline = formatParam(param, this.app.getState());
    this.followed.set(key, { param, baseline, clear: () => notice.clear() });
  }

  private follow(state: SceneState): void {
    for (const [key, followed] of this.followed) {
      if (formatParam(followed.param, state) === followed.baseline) continue;
      followed.clear();
      this.followed.delete(key);
    }
  }
}
