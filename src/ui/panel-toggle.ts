// Folds the settings panel away or brings it back, from the toolbar's Settings button. It starts
// open where there is room beside or under the picture, folded on small screens, so that the
// picture comes first; the stage takes the room the panel leaves.

/** Screens at least this wide and tall start with the panel open. */
const OPEN_FROM = '(min-width: 721px) and (min-height: 561px)';

export function bindPanelToggle(button: HTMLButtonElement, panel: HTMLElement): void {
  const show = (open: boolean) => {
    panel.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
  };
  show(window.matchMedia?.(OPEN_FROM).matches ?? true);
  button.addEventListener('click', () => show(panel.hidden));
}
