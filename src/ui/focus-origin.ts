// Remembers which controls got focus from a click or tap, rather than from the keyboard or a
// script. A button clicked with the mouse should not keep Space, which people press to pause; a
// button reached with the keyboard keeps Space and Enter, as buttons do. (Chromium's
// :focus-visible turns on at the first key press, so it cannot tell the two apart then.)

export class FocusOrigin {
  /** What a pointer pressed, between its press and the click that follows its release. */
  private pressed: Element | null = null;
  private readonly byPointer = new WeakSet<EventTarget>();

  constructor(root: Document) {
    root.addEventListener(
      'pointerdown',
      (event) => (this.pressed = event.target instanceof Element ? event.target : null),
      true,
    );
    // A label passes focus to its control in the click after the release: wait for that.
    const released = () => setTimeout(() => (this.pressed = null), 0);
    root.addEventListener('pointerup', released, true);
    root.addEventListener('pointercancel', released, true);
    // A key means the keyboard is in use, even if a release went missing (a dialog took it).
    root.addEventListener('keydown', () => (this.pressed = null), true);
    root.addEventListener(
      'focusin',
      (event) => {
        if (!event.target) return;
        // Only what the press reached: a script may move focus elsewhere before the release ends.
        if (this.pressed && event.target instanceof Element && reached(this.pressed, event.target))
          this.byPointer.add(event.target);
        else this.byPointer.delete(event.target);
      },
      true,
    );
  }

  /** `target` has focus from a click or tap, not from the keyboard. */
  fromPointer(target: EventTarget | null): boolean {
    return target !== null && this.byPointer.has(target);
  }
}

/** Whether pressing `pressed` focuses `focused`: itself, the control it sits in, or its label's control. */
function reached(pressed: Element, focused: Element): boolean {
  if (focused.contains(pressed)) return true;
  const label = pressed.closest('label');
  return label !== null && label.control === focused;
}
