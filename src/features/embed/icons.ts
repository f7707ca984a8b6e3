// The overlay's icons, drawn as inline SVG on a 16 × 16 grid (no icon font, no image to fetch):
// play, pause, the texture's checker and the open-elsewhere arrow. Decorative: each sits beside
// the word that names its control.

export type IconName = 'play' | 'pause' | 'texture' | 'open';

const PATHS: Record<IconName, string> = {
  play: 'M4 2.5v11l9-5.5z',
  pause: 'M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z',
  texture: 'M2 2h12v12H2zM3.5 3.5V8H8V3.5zM8 8v4.5h4.5V8z',
  open: 'M9 2h5v5l-1.8-1.8-4 4-1.4-1.4 4-4zM2 4h5v1.5H3.5v7h7V9H12v5H2z',
};

const SVG = 'http://www.w3.org/2000/svg';

export function icon(name: IconName): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('class', 'embed-icon');
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', PATHS[name]);
  path.setAttribute('fill-rule', 'evenodd');
  svg.append(path);
  return svg;
}

/** Shows `name`'s icon in `holder` (the first icon in it). */
export function setIcon(holder: Element, name: IconName): void {
  holder.querySelector('.embed-icon path')?.setAttribute('d', PATHS[name]);
}
