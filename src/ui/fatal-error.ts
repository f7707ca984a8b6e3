// The one place a fatal error is shown: in the page, in place of the canvas, as plain text.

export function showFatalError(panel: HTMLElement, canvas: HTMLCanvasElement, message: string): void {
  if (!panel.hidden) return;
  const heading = document.createElement('h2');
  heading.textContent = 'The torus cannot be drawn here';
  const body = document.createElement('p');
  body.textContent = message;
  panel.replaceChildren(heading, body);
  panel.hidden = false;
  canvas.hidden = true;
}
