// One panel of the inspector's plot as SVG elements: the axes with their round ticks and labels,
// the zero line, the curve, each root list's marks (a full-height line for the reference and the
// classic roots, so that a gap between them shows; a circle, a cross and a triangle at three
// heights), the roots' values, the eye and the hit.

import {
  AREA_BOTTOM,
  AREA_TOP,
  PLOT_LEFT,
  PLOT_RIGHT,
  type PlotMarker,
  type PlotPanel,
  type PlotZoom,
  type RootKind,
} from './plot';
import { SYMBOL } from './plot-words';
import { formatNumber } from './words';

const SVG = 'http://www.w3.org/2000/svg';
/** Root lists in the order their marks are drawn: later ones on top. */
const DRAW_ORDER: readonly RootKind[] = ['reference', 'classic', 'robust'];

export function svg<K extends keyof SVGElementTagNameMap>(name: K, attributes: Record<string, string | number>) {
  const element = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, String(value));
  return element;
}

function label(text: string, x: number, y: number, anchor: 'start' | 'middle' | 'end', kind = ''): SVGTextElement {
  const element = svg('text', { x, y, 'text-anchor': anchor, ...(kind ? { class: kind } : {}) });
  element.textContent = text;
  return element;
}

/** A root's mark: a circle, a triangle, a cross (shape and colour both differ). */
function symbol({ kind, x, y }: PlotMarker): SVGElement {
  if (kind === 'robust') return svg('circle', { class: 'root robust', cx: x, cy: y, r: 3.5 });
  if (kind === 'classic') {
    return svg('path', { class: 'root classic', d: `M${x} ${y - 4} L${x + 4} ${y + 3} L${x - 4} ${y + 3} Z` });
  }
  return svg('path', {
    class: 'root reference',
    d: `M${x - 4} ${y - 4} L${x + 4} ${y + 4} M${x + 4} ${y - 4} L${x - 4} ${y + 4}`,
  });
}

/** The header line: the values of the panel's roots, list by list (roots zoom), or the scale. */
function header(panel: PlotPanel, zoom: PlotZoom, index: number): SVGTextElement {
  const text = svg('text', { x: PLOT_LEFT, y: panel.top + 12, class: 'header' });
  if (zoom === 'ray') {
    text.textContent = `compressed scale: sign(F)·log₁₀(1 + |F|/${formatNumber(panel.scale, 2)})`;
    return text;
  }
  text.append(`${index + 1}: `);
  for (const kind of ['reference', 'robust', 'classic'] as const) {
    const values = panel.markers.filter((m) => m.kind === kind).map((m) => formatNumber(m.distance, 7));
    if (values.length === 0) continue;
    const span = svg('tspan', { class: kind });
    span.textContent = `${SYMBOL[kind]} ${values.join(', ')}  `;
    text.append(span);
  }
  return text;
}

export function drawPanel(panel: PlotPanel, zoom: PlotZoom, index: number): SVGElement[] {
  const top = panel.top + AREA_TOP;
  const bottom = panel.top + AREA_BOTTOM;
  const parts: SVGElement[] = [header(panel, zoom, index), label('F', PLOT_LEFT - 5, panel.top + 12, 'end')];
  for (const tick of panel.yTicks) {
    parts.push(svg('line', { class: 'grid', x1: PLOT_LEFT, y1: tick.at, x2: PLOT_RIGHT, y2: tick.at }));
    parts.push(svg('line', { class: 'axis', x1: PLOT_LEFT - 3, y1: tick.at, x2: PLOT_LEFT, y2: tick.at }));
    parts.push(label(tick.label, PLOT_LEFT - 5, tick.at + 3.5, 'end'));
  }
  for (const tick of panel.xTicks) {
    parts.push(svg('line', { class: 'grid', x1: tick.at, y1: top, x2: tick.at, y2: bottom }));
    parts.push(svg('line', { class: 'axis', x1: tick.at, y1: bottom, x2: tick.at, y2: bottom + 3 }));
    // Kept inside the SVG at its right edge.
    const atEdge = tick.at > PLOT_RIGHT - 12;
    parts.push(label(tick.label, atEdge ? PLOT_RIGHT + 6 : tick.at, bottom + 13, atEdge ? 'end' : 'middle'));
  }
  parts.push(label('t', PLOT_RIGHT + 2, bottom + 3, 'start'));
  parts.push(
    svg('path', { class: 'axis', d: `M${PLOT_LEFT} ${top} L${PLOT_LEFT} ${bottom} L${PLOT_RIGHT} ${bottom}` }),
    svg('line', { class: 'zero', x1: PLOT_LEFT, y1: panel.zeroY, x2: PLOT_RIGHT, y2: panel.zeroY }),
  );
  if (panel.eyeX !== null) {
    parts.push(svg('line', { class: 'eye', x1: panel.eyeX, y1: top, x2: panel.eyeX, y2: bottom }));
    parts.push(label('eye', panel.eyeX + 3, bottom - 4, 'start'));
  }
  if (panel.hitX !== null) {
    parts.push(svg('line', { class: 'hit', x1: panel.hitX, y1: top, x2: panel.hitX, y2: top + 10 }));
    parts.push(label('hit', panel.hitX + 3, top + 9, 'start'));
  }
  parts.push(svg('path', { class: 'curve', d: panel.path }));
  const ordered = DRAW_ORDER.flatMap((kind) => panel.markers.filter((m) => m.kind === kind));
  for (const m of ordered) {
    if (m.kind !== 'robust')
      parts.push(svg('line', { class: `stem ${m.kind}`, x1: m.x, y1: top, x2: m.x, y2: bottom }));
  }
  for (const m of ordered) parts.push(symbol(m));
  if (zoom === 'ray') {
    // The reference roots' values under their marks, where they do not run into each other.
    let free = -Infinity;
    for (const m of panel.markers.filter((n) => n.kind === 'reference')) {
      if (m.x < free) continue;
      // Beside its line, not on it: to the right, or to the left near the right edge.
      const right = m.x < PLOT_RIGHT - 40;
      const y = Math.min(bottom - 3, panel.zeroY + 22);
      parts.push(label(formatNumber(m.distance, 5), m.x + (right ? 4 : -4), y, right ? 'start' : 'end', 'value'));
      free = m.x + 44;
    }
  }
  return parts;
}
