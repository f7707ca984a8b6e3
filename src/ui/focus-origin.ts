// Remembers which controls got focus from a click or tap, rather than from the keyboard or a
// script. A button clicked with the mouse should not keep Space, which people press to pause; a
// button reached with the keyboard keeps Space and Enter, as buttons do. (Chromium's
// :focus-visible turns on at the first key press, so it cannot tell the two apart then.)

export class FocusOrigin {
  /** Between a pointer's press and the click that follows its release. */
  private pressing = false;
  private readonly byPointer = new WeakSet<EventTarget>();

  constructor(root: Document) {
    root.addEventListener('pointerdown', () => (this.pressing = true), true);
    // A label passes focus to its control in the click after the release: wait for that.
    const released = () => setTimeout(() => (this.pressing = false), 0);
    root.addEventListener('pointerup', released, true);
    root.addEventListener('pointercancel', released, true);
    // A key means the keyboard is in use, even if a release went missing (a dialog took it).
    root.addEventListener('keydown', () => (this.pressing = false), true);
    root.addEventListener(
      'focusin',
      (event) => {
        if (!event.target) return;
        if (this.pressing) this.byPointer.add(event.target);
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
