// The embedded picture's overlay (embed=1): Play/Pause, Texture, the pattern menu and a link
// "Open in Torus Tracer" to the full app at this picture, in one small bar at the foot of the
// picture. The style sheet shrinks it to icons in a small frame; with a fixed canvas (`size=`) it
// keeps to the band below the canvas and hides where that band has no room for it.

import type { SceneState } from '../../scene/state';
import { bindPatternMenu, togglePlaying, toggleTexture, type ControlledApp } from '../../ui/controls';
import type { LinkedApp } from '../../ui/url-sync';
import { openLink } from './embed-code';
import { icon, setIcon, type IconName } from './icons';

export type EmbeddedApp = ControlledApp & LinkedApp;

/** A button or link showing an icon, with its word beside it (read aloud; hidden when small). */
function labelled<T extends HTMLElement>(element: T, name: IconName, word: string): T {
  const text = document.createElement('span');
  text.className = 'embed-word';
  text.textContent = word;
  element.append(icon(name), text);
  return element;
}

function button(id: string, name: IconName, word: string): HTMLButtonElement {
  const made = labelled(document.createElement('button'), name, word);
  made.type = 'button';
  made.id = id;
  return made;
}

/** Builds the overlay in `stage`, bound to `app`; returns it. */
export function showEmbedOverlay(
  app: EmbeddedApp,
  stage: HTMLElement,
  canvas: HTMLCanvasElement,
  report: (error: unknown) => void,
): HTMLElement {
  const play = button('embed-play', 'pause', 'Pause');
  const texture = button('embed-texture', 'texture', 'Texture');
  const pattern = document.createElement('select');
  pattern.id = 'embed-pattern';
  pattern.setAttribute('aria-label', 'Pattern');
  const open = labelled(document.createElement('a'), 'open', 'Open in Torus Tracer');
  open.id = 'embed-open';
  open.className = 'embed-open';
  open.target = '_blank';
  open.rel = 'noopener';
  const overlay = document.createElement('div');
  overlay.className = 'embed-overlay';
  overlay.setAttribute('role', 'group');
  overlay.setAttribute('aria-label', 'Picture controls');
  overlay.append(play, texture, pattern, open);
  stage.append(overlay);

  // The link is made again whenever it may be followed, so that it carries the pose on screen.
  const follow = () => (open.href = openLink(window.location, app.stillState()));
  for (const kind of ['pointerenter', 'focus', 'pointerdown', 'click', 'contextmenu']) {
    open.addEventListener(kind, follow);
  }
  const showPattern = bindPatternMenu(app, pattern, report);
  const reflect = (state: SceneState): void => {
    showPattern(state);
    const word = play.querySelector('.embed-word');
    if (word) word.textContent = state.animate ? 'Pause' : 'Play';
    setIcon(play, state.animate ? 'pause' : 'play');
    texture.setAttribute('aria-pressed', String(state.texture));
    follow();
  };
  play.addEventListener('click', () => void togglePlaying(app).catch(report));
  texture.addEventListener('click', () => void toggleTexture(app).catch(report));
  app.on('state', ({ state }) => reflect(state));
  reflect(app.getState());
  keepOffFixedCanvas(overlay, stage, canvas);
  return overlay;
}

/** With `size=`, nothing overlaps the canvas: the overlay hides wherever it would. */
function keepOffFixedCanvas(overlay: HTMLElement, stage: HTMLElement, canvas: HTMLCanvasElement): void {
  const check = () => {
    const a = overlay.getBoundingClientRect();
    const b = canvas.getBoundingClientRect();
    const overlaps = a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
    overlay.classList.toggle('no-room', canvas.classList.contains('fixed-size') && overlaps);
  };
  const observer = new ResizeObserver(check);
  observer.observe(stage);
  observer.observe(canvas);
  new MutationObserver(check).observe(canvas, { attributes: true, attributeFilter: ['class'] });
  stage.querySelector('.viewport')?.addEventListener('scroll', check, { passive: true });
  check();
}
