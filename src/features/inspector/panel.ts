// The ray inspector's section of the settings panel: a region headed "Ray inspector" that shows one
// inspection (a summary line read out politely, the plot of F along the ray with the three root
// lists marked, the roots in words, the details of a hit or why it misses) and copies it as JSON.
// It only renders what it is given; the mode (src/ui/inspect-mode.ts) decides what and when.

import type { RayInspection } from './inspection';
import { PLOT_HEIGHT, PLOT_WIDTH, quarticPlot, type RootKind } from './plot';
import { cssColour, detailRows, formatNumber, rootWords, summaryWords } from './words';
import type { Notices } from '../../ui/notices';

const SVG = 'http://www.w3.org/2000/svg';
/** Room under the plot for the distance labels. */
const LABEL_ROOM = 18;

export interface InspectorElements {
  readonly section: HTMLElement;
  readonly summary: HTMLElement;
  readonly plot: SVGSVGElement;
  readonly roots: HTMLElement;
  readonly details: HTMLElement;
  readonly copy: HTMLButtonElement;
  readonly json: HTMLTextAreaElement;
}

function svg<K extends keyof SVGElementTagNameMap>(name: K, attributes: Record<string, string | number>) {
  const element = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, String(value));
  return element;
}

/** A root marker of each list: a circle, a triangle, a cross (shape and colour both differ). */
function marker(kind: RootKind, x: number, y: number): SVGElement {
  if (kind === 'robust') return svg('circle', { class: 'root robust', cx: x, cy: y, r: 3.5 });
  if (kind === 'classic') {
    return svg('path', { class: 'root classic', d: `M${x} ${y - 4} L${x + 4} ${y + 3} L${x - 4} ${y + 3} Z` });
  }
  return svg('path', {
    class: 'root reference',
    d: `M${x - 4} ${y - 4} L${x + 4} ${y + 4} M${x + 4} ${y - 4} L${x - 4} ${y + 4}`,
  });
}

function label(text: string, x: number, y: number, anchor: 'start' | 'middle' | 'end'): SVGTextElement {
  const element = svg('text', { x, y, 'text-anchor': anchor });
  element.textContent = text;
  return element;
}

export class InspectorPanel {
  private shown: RayInspection | null = null;

  constructor(
    private readonly elements: InspectorElements,
    private readonly notices: Notices,
  ) {
    elements.plot.setAttribute('viewBox', `0 0 ${PLOT_WIDTH} ${PLOT_HEIGHT + LABEL_ROOM}`);
    elements.copy.addEventListener('click', () => void this.copy());
  }

  /** What the panel says before a point is picked. */
  prompt(): void {
    this.shown = null;
    this.elements.summary.textContent =
      'Click or tap a point of the picture, or focus the picture, move the crosshair with the arrow keys and press Enter.';
    this.elements.roots.replaceChildren();
    this.elements.details.replaceChildren();
    this.elements.plot.replaceChildren();
    this.elements.plot.parentElement?.setAttribute('hidden', '');
    this.elements.copy.disabled = true;
    this.elements.json.hidden = true;
  }

  /** Shows `inspection` of a `size` picture. */
  render(inspection: RayInspection, size: readonly [number, number]): void {
    this.shown = inspection;
    const { summary, roots, details, copy, json } = this.elements;
    summary.textContent = summaryWords(inspection, size);
    this.drawPlot(inspection);
    roots.replaceChildren(
      ...rootWords(inspection.roots, inspection.rootTolerance).map((text) => {
        const item = document.createElement('li');
        item.textContent = text;
        return item;
      }),
    );
    const rows = detailRows(inspection).flatMap(([term, text]) => {
      const dt = document.createElement('dt');
      dt.textContent = term;
      const dd = document.createElement('dd');
      dd.textContent = text;
      if (term === 'texel' && inspection.colour) {
        const swatch = document.createElement('span');
        swatch.className = 'swatch';
        swatch.style.background = cssColour(inspection.colour.sampled);
        swatch.title = 'the texel’s colour';
        dd.prepend(swatch);
      }
      return [dt, dd];
    });
    const list = document.createElement('dl');
    list.className = 'inspect-details';
    list.append(...rows);
    details.replaceChildren(list);
    copy.disabled = false;
    json.hidden = true;
  }

  private drawPlot(inspection: RayInspection): void {
    const { plot } = this.elements;
    const figure = plot.parentElement;
    const drawn = quarticPlot(inspection.quartic, inspection.roots, inspection.t);
    if (!drawn) {
      plot.replaceChildren();
      figure?.setAttribute('hidden', '');
      return;
    }
    figure?.removeAttribute('hidden');
    const title = svg('title', {});
    title.textContent = `F(t) along the ray, from ${formatNumber(drawn.range[0], 4)} to ${formatNumber(drawn.range[1], 4)} from the eye, on a signed log scale; roots cross the middle line.`;
    const parts: SVGElement[] = [
      title,
      svg('line', { class: 'axis', x1: 0, y1: drawn.zeroY, x2: PLOT_WIDTH, y2: drawn.zeroY }),
      svg('path', { class: 'curve', d: drawn.path }),
    ];
    const bottom = PLOT_HEIGHT + LABEL_ROOM - 4;
    if (drawn.eyeX !== null) {
      parts.push(svg('line', { class: 'eye', x1: drawn.eyeX, y1: 0, x2: drawn.eyeX, y2: PLOT_HEIGHT }));
    }
    if (drawn.hitX !== null) {
      parts.push(svg('line', { class: 'hit', x1: drawn.hitX, y1: 0, x2: drawn.hitX, y2: PLOT_HEIGHT }));
      parts.push(label('hit', drawn.hitX + 3, 11, 'start'));
    }
    for (const m of drawn.markers) parts.push(marker(m.kind, m.x, m.y));
    const near = drawn.eyeX !== null ? 'eye' : 'near end';
    if (drawn.eyeX !== null) parts.push(label('eye', drawn.eyeX + 3, PLOT_HEIGHT - 4, 'start'));
    parts.push(
      label(`${formatNumber(drawn.range[0], 4)}${drawn.eyeX === null ? ` (${near})` : ''}`, 1, bottom, 'start'),
    );
    parts.push(label(formatNumber(drawn.range[1], 4), PLOT_WIDTH - 1, bottom, 'end'));
    plot.replaceChildren(...parts);
  }

  /** Copies the inspection as JSON; where the clipboard is refused, shows it selected instead. */
  private async copy(): Promise<void> {
    if (!this.shown) return;
    const text = JSON.stringify(this.shown, null, 2);
    const { json } = this.elements;
    try {
      await navigator.clipboard.writeText(text);
      json.hidden = true;
      this.notices.show('The inspection was copied as JSON.', { key: 'inspection', kind: 'news' });
    } catch {
      json.value = text;
      json.hidden = false;
      json.select();
      this.notices.show('Copy the JSON from the field below the button (the clipboard was not available).', {
        key: 'inspection',
        kind: 'news',
      });
    }
  }

  clearNotice(): void {
    this.notices.clear('inspection');
  }
}
