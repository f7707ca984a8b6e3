// The ray inspector's section of the settings panel: a region headed "Ray inspector" that shows one
// inspection (a summary line read out politely, the plot of F along the ray with the three root
// lists marked, the roots in words, the details of a hit or why it misses) and copies it as JSON.
// It only renders what it is given (the plot through plot-view.ts); the mode (mode.ts) decides
// what and when.

import type { RayInspection } from './inspection';
import { PlotView, type PlotElements } from './plot-view';
import { cssColour, detailRows, rootWords, summaryWords } from './words';
import type { Notices } from '../../ui/notices';

export interface InspectorElements {
  readonly section: HTMLElement;
  readonly summary: HTMLElement;
  readonly plot: SVGSVGElement;
  readonly roots: HTMLElement;
  readonly details: HTMLElement;
  readonly copy: HTMLButtonElement;
  readonly json: HTMLTextAreaElement;
}

/** The plot's own controls and lines, found in the inspector's section. */
function plotElements(section: HTMLElement, plot: SVGSVGElement): PlotElements {
  const find = (selector: string) => {
    const element = section.querySelector<HTMLElement>(selector);
    if (!element) throw new Error(`The page has no ${selector} in the inspector.`);
    return element;
  };
  return {
    plot,
    zoom: Array.from(section.querySelectorAll<HTMLInputElement>('input[name="inspect-zoom"]')),
    readout: find('#inspect-readout'),
    eye: find('#inspect-eye'),
    scale: find('#inspect-plot-scale'),
    equations: find('#inspect-equations'),
  };
}

export class InspectorPanel {
  private shown: RayInspection | null = null;
  private readonly plot: PlotView;

  constructor(
    private readonly elements: InspectorElements,
    private readonly notices: Notices,
  ) {
    this.plot = new PlotView(plotElements(elements.section, elements.plot));
    elements.copy.addEventListener('click', () => void this.copy());
  }

  /** What the panel says before a point is picked. */
  prompt(): void {
    this.shown = null;
    this.elements.summary.textContent =
      'Click or tap a point of the picture, or focus the picture, move the crosshair with the arrow keys and press Enter.';
    this.elements.roots.replaceChildren();
    this.elements.details.replaceChildren();
    this.plot.show(null);
    this.elements.copy.disabled = true;
    this.elements.json.hidden = true;
  }

  /** Shows `inspection` of a `size` picture of a torus with tube radius `minorRadius`. */
  render(inspection: RayInspection, size: readonly [number, number], minorRadius: number): void {
    this.shown = inspection;
    const { summary, roots, details, copy, json } = this.elements;
    summary.textContent = summaryWords(inspection, size);
    this.plot.show({ quartic: inspection.quartic, roots: inspection.roots, hit: inspection.t, minorRadius });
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
