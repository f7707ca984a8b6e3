// What the page's layout does beyond the style sheet: the settings panel folds away from the
// toolbar's Settings button (open at first where there is room beside or under the picture,
// folded on small screens, so that the picture comes first; the stage takes the room it leaves),
// and with a fixed canvas size (`size=`) the notices and the readout are kept off the canvas.

/** Screens at least this wide and tall start with the panel open. */
const OPEN_FROM = '(min-width: 721px) and (min-height: 561px)';

/** Binds the Settings button; returns what opens or folds the panel from elsewhere (the inspector). */
export function bindPanelToggle(button: HTMLButtonElement, panel: HTMLElement): (open: boolean) => void {
  const show = (open: boolean) => {
    panel.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
  };
  show(window.matchMedia?.(OPEN_FROM).matches ?? true);
  button.addEventListener('click', () => show(panel.hidden));
  return show;
}

/**
 * With `size=`, nothing may overlap the canvas: the notices keep to the room above it and the
 * frame-time readout to the room below. This measures that room, in CSS pixels, into
 * --above-picture and --below-picture on the stage whenever the stage, the canvas or the scroll
 * position changes; the style sheet sizes the overlays from them.
 */
export function bindStageClearance(stage: HTMLElement, viewport: HTMLElement, canvas: HTMLCanvasElement): void {
  const measure = () => {
    const room = stage.getBoundingClientRect();
    const picture = canvas.getBoundingClientRect();
    stage.style.setProperty('--above-picture', `${Math.max(0, picture.top - room.top)}px`);
    stage.style.setProperty('--below-picture', `${Math.max(0, room.bottom - picture.bottom)}px`);
  };
  const observer = new ResizeObserver(measure);
  observer.observe(stage);
  observer.observe(canvas);
  viewport.addEventListener('scroll', measure, { passive: true });
  measure();
}
