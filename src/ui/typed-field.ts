// The one rule for a value typed into a field: it is checked as it is typed (the field marked
// aria-invalid, the reason and a valid suggestion under it at once, through aria-describedby),
// applied on Enter or when the field loses focus if it is valid, and Esc puts back the last good
// value; a value set elsewhere follows into the field, or while it has focus once it loses it
// unedited (a slider dragged after typing shows its value). Whatever depends on it (a note, a Save
// button) follows every keystroke through `onCheck`. An invalid value is never applied and never
// lost: it stays in the field to be fixed.

/** What a field's text means: a value (and its text as the field should show it), or why not. */
export type Checked<T> =
  | { readonly ok: true; readonly value: T; readonly text: string }
  | { readonly ok: false; readonly reason: string; readonly suggestion: string | null };

export interface TypedValueRule<T> {
  check(text: string): Checked<T>;
  /** Called with a valid value on Enter or leaving the field, when it differs from the last. */
  apply(value: T): void;
}

export class TypedField<T> {
  private good: Extract<Checked<T>, { ok: true }>;
  private current: Checked<T>;
  private readonly listeners: ((checked: Checked<T>) => void)[] = [];
  private readonly reason = document.createElement('span');
  private readonly suggest = document.createElement('button');
  private suggestion: string | null = null;
  /** A value set elsewhere while the field had focus: shown when the field loses focus unedited. */
  private followed: string | null = null;

  /** `message` is the element under the field that shows why a value cannot be used. */
  constructor(
    private readonly input: HTMLInputElement,
    private readonly message: HTMLElement,
    private readonly rule: TypedValueRule<T>,
  ) {
    const first = rule.check(input.value);
    if (!first.ok) throw new Error(`${input.id}'s starting value is not valid: ${first.reason}`);
    this.good = first;
    this.current = first;
    this.message.hidden = true;
    this.suggest.type = 'button';
    this.suggest.className = 'suggestion';
    this.suggest.addEventListener('click', () => this.useSuggestion());
    this.message.replaceChildren(this.reason, ' ', this.suggest);
    const described = input.getAttribute('aria-describedby');
    const ids = new Set([...(described ? described.split(' ') : []), message.id]);
    input.setAttribute('aria-describedby', [...ids].join(' '));
    input.addEventListener('input', () => this.check());
    input.addEventListener('blur', () => {
      const applied = this.commit();
      const followed = this.followed;
      this.followed = null;
      if (!applied && followed !== null && this.current.ok) this.adopt(followed);
    });
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') this.commit();
      else if (event.key === 'Escape') this.restore();
      else return;
      event.preventDefault();
      event.stopPropagation();
    });
  }

  /** The value as typed now, valid or not. */
  get checked(): Checked<T> {
    return this.current;
  }

  /** The last value applied (the one Esc puts back). */
  get value(): T {
    return this.good.value;
  }

  /**
   * A value set elsewhere (a slider, the animation): shown, unless the field holds a problem; while
   * the field has focus, kept until it loses it.
   */
  follow(text: string): void {
    if (document.activeElement === this.input || !this.current.ok) {
      this.followed = text;
      return;
    }
    this.adopt(text);
  }

  private adopt(text: string): void {
    const checked = this.rule.check(text);
    if (!checked.ok) return;
    this.good = checked;
    this.input.value = checked.text;
  }

  /** Puts `text` in the field and commits it, as if typed and entered (the arrow keys' fine steps). */
  enter(text: string): void {
    this.input.value = text;
    this.commit();
  }

  /** Calls `listener` with every check: each keystroke, a commit, a restore. */
  onCheck(listener: (checked: Checked<T>) => void): void {
    this.listeners.push(listener);
  }

  private check(): void {
    this.show(this.rule.check(this.input.value));
  }

  /** Applies the field's text where it is valid and new; whether it was applied. */
  private commit(): boolean {
    const checked = this.rule.check(this.input.value);
    if (!checked.ok) {
      this.show(checked);
      return false;
    }
    this.input.value = checked.text;
    const changed = checked.text !== this.good.text;
    this.good = checked;
    this.show(checked);
    if (changed) this.rule.apply(checked.value);
    return changed;
  }

  private restore(): void {
    this.input.value = this.good.text;
    this.show(this.good);
  }

  private useSuggestion(): void {
    if (this.suggestion === null) return;
    this.input.value = this.suggestion;
    this.commit();
    this.input.focus();
  }

  private show(checked: Checked<T>): void {
    this.current = checked;
    // A hidden message still describes the field it is referenced from: it is emptied when valid.
    const suggestion = checked.ok ? null : (checked.suggestion ?? this.good.text);
    this.suggestion = suggestion === this.input.value.trim() ? null : suggestion;
    if (checked.ok) this.input.removeAttribute('aria-invalid');
    else this.input.setAttribute('aria-invalid', 'true');
    this.reason.textContent = checked.ok ? '' : checked.reason;
    this.suggest.textContent = this.suggestion === null ? '' : `Use ${this.suggestion}`;
    this.suggest.hidden = this.suggestion === null;
    this.message.hidden = checked.ok;
    for (const listener of this.listeners) listener(checked);
  }
}
