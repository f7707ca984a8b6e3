// Notices about the state: each value a link (or set()) asked for that could not be used is named
// once, in words ("The link's pattern "plaid" was ignored: it is no pattern this page has; using
// the checkered pattern."), and a notice clears itself once its parameter changes, since it no
// longer describes the picture. Two or more from the link fold into one notice ("5 values in this
// link were ignored"), a line each under Show each. A value is quoted only when it is short plain
// text; anything else is described, never echoed into the page. An embedded picture names none
// (the console still has each).

import type { AppEvents } from '../app/app-events';
import { PAGE_PARAM_NAMES } from '../scene/page-params';
import { formatParam, PARAM_NAMES, type ParamName, type ParamWarning } from '../scene/params';
import type { SceneState } from '../scene/state';
import type { Notice, Notices } from './notices';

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

/** One line of the link's folded notice, and the parameter it follows (none for unknown names). */
interface LinkLine {
  readonly text: string;
  readonly param: ParamName | null;
  readonly baseline: string | null;
  /** Values the line names (the line of unknown names may name several). */
  readonly values: number;
}

const LINK_KEY = 'link-warnings';

/** The head of the link's folded notice. */
export function linkSummary(count: number): string {
  return count === 1 ? '1 value in this link was ignored.' : `${count} values in this link were ignored.`;
}

/** The sentence for names that are no parameter of the page, all in one. */
function unknownText(unknown: readonly [ParamWarning, WarningSource][]): string | null {
  const first = unknown[0];
  if (!first) return null;
  const names = unknown.map(([w]) => quoted(w.name)).filter((n): n is string => n !== null);
  const listed = names.length > 0 ? names.join(', ') : 'whose names cannot be shown';
  const many = unknown.length > 1;
  const start =
    first[1] === 'link'
      ? `The link's ${many ? 'parameters' : 'parameter'}`
      : `The ${many ? 'parameters' : 'parameter'}`;
  return `${start} ${listed} ${many ? 'were' : 'was'} ignored: ${many ? 'they are' : 'it is'} no parameter of this page (names are case-sensitive).`;
}

export class StateNotices {
  private pending: [ParamWarning, WarningSource][] = [];
  private followed = new Map<string, Followed>();
  private linkLines: LinkLine[] = [];
  private linkNotice: Notice | null = null;

  /** `quiet` (an embedded picture): ignored values go to the console alone, never to a notice. */
  constructor(
    private readonly notices: Notices,
    private readonly app: NoticedApp,
    private readonly quiet = false,
  ) {
    app.on('state', ({ state }) => this.follow(state));
  }

  /**
   * Names `warning` on the page. Warnings of one moment are shown together once that moment's
   * change is in the state, one notice a parameter.
   */
  warn(warning: ParamWarning, source: WarningSource): void {
    if (this.quiet) return;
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
    const fromLink = batch.filter(([, source]) => source === 'link');
    // Values the app found unusable once it started join the link's notice if there is one.
    if (fromLink.length > 1 || (fromLink.length > 0 && this.linkNotice?.shown)) this.foldLink(fromLink);
    else this.showEach(fromLink);
    this.showEach(batch.filter(([, source]) => source !== 'link'));
  }

  /** One notice a parameter, and one for all the unknown names. */
  private showEach(batch: readonly [ParamWarning, WarningSource][]): void {
    for (const [warning, source] of batch) {
      if (isPageParam(warning.name)) this.notices.show(warningText(warning, source), { key: `param:${warning.name}` });
      if (!isParam(warning.name)) continue;
      this.track(`param:${warning.name}`, warning.name, warningText(warning, source));
    }
    const unknown = unknownText(batch.filter(([w]) => !isParam(w.name) && !isPageParam(w.name)));
    if (unknown) this.notices.show(unknown, { key: 'param:unknown' });
  }

  /** The link's warnings as one notice, a line each; a line goes once its parameter changes. */
  private foldLink(batch: readonly [ParamWarning, WarningSource][]): void {
    const state = this.app.getState();
    const lines: LinkLine[] = batch
      .filter(([w]) => isParam(w.name) || isPageParam(w.name))
      .map(([w, source]) => {
        const param = isParam(w.name) ? w.name : null;
        return { text: warningText(w, source), param, baseline: param ? formatParam(param, state) : null, values: 1 };
      });
    const unknown = batch.filter(([w]) => !isParam(w.name) && !isPageParam(w.name));
    const unknownLine = unknownText(unknown);
    const named = { text: unknownLine ?? '', param: null, baseline: null, values: unknown.length };
    const earlier = this.linkNotice?.shown ? this.linkLines : [];
    this.linkLines = [...earlier, ...lines, ...(unknownLine ? [named] : [])];
    this.linkNotice = this.notices.show(this.linkHead(), { key: LINK_KEY, details: this.linkTexts() });
  }

  private linkHead(): string {
    return linkSummary(this.linkLines.reduce((sum, line) => sum + line.values, 0));
  }

  private linkTexts(): string[] {
    return this.linkLines.map((line) => line.text);
  }

  private track(key: string, param: ParamName, text: string): void {
    const notice = this.notices.show(text, { key });
    const baseline = formatParam(param, this.app.getState());
    this.followed.set(key, { param, baseline, clear: () => notice.clear() });
  }

  private follow(state: SceneState): void {
    if (!this.linkNotice?.shown) this.linkLines = [];
    const kept = this.linkLines.filter((l) => l.param === null || formatParam(l.param, state) === l.baseline);
    if (kept.length !== this.linkLines.length) {
      this.linkLines = kept;
      if (kept.length === 0) this.linkNotice?.clear();
      else this.linkNotice?.update(this.linkHead(), this.linkTexts());
    }
    for (const [key, followed] of this.followed) {
      if (formatParam(followed.param, state) === followed.baseline) continue;
      followed.clear();
      this.followed.delete(key);
    }
  }
}
