// Fullscreen through the Fullscreen API on the whole page, so that the toolbar and the settings
// panel stay available inside it. The button says whether it is on (aria-pressed); Escape leaves
// as the browser does, and the button follows. Where the API is missing (an iPhone's Safari), the
// button stays hidden.

export function bindFullscreen(button: HTMLButtonElement, root: HTMLElement, report: (error: unknown) => void): void {
  if (!document.fullscreenEnabled || typeof root.requestFullscreen !== 'function') return;
  const reflect = () => button.setAttribute('aria-pressed', String(document.fullscreenElement === root));
  button.addEventListener('click', () => {
    const change = document.fullscreenElement ? document.exitFullscreen() : root.requestFullscreen();
    change.catch((error: unknown) =>
      report(`Fullscreen is not available here: ${error instanceof Error ? error.message : String(error)}`),
    );
  });
  document.addEventListener('fullscreenchange', reflect);
  reflect();
  button.hidden = false;
}
