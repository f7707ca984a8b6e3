// The inspector's plot in the page: draws a QuarticPlot as SVG (ticks, zero line, roots with their
// values, the eye and the hit), offers Zoom to roots / Whole ray, and reads out t and F(t) under a
// cursor that the pointer moves over the plot and the arrow keys move on the focused plot (a
// slider, so a screen reader says the reading). The equations are set under it as MathML.

import { mathElement, quarticMath, torusMath } from './equations';
import { drawPanel, svg } from './plot-svg';
import { eyeWords, offPlotWords, scaleWords } from './plot-words';
import {
  AREA_BOTTOM,
  AREA_TOP,
  PANEL_HEIGHT,
  PLOT_LEFT,
  PLOT_RIGHT,
  PLOT_WIDTH,
  panelDistance,
  panelX,
  panelY,
  quarticPlot,
  worldQuartic,
  type PlotZoom,
  type QuarticAlongRay,
  type QuarticPlot,
  type RootLists,
} from './plot';
import { formatNumber } from './words';

export interface PlotElements {
  readonly plot: SVGSVGElement;
  readonly zoom: readonly HTMLInputElement[];
  readonly readout: HTMLElement;
  readonly eye: HTMLElement;
  readonly scale: HTMLElement;
  readonly equations: HTMLElement;
}

/** Plotted input: the ray's quartic, its roots, the hit, and the torus's radii. */
export interface PlotInput {
  readonly quartic: QuarticAlongRay;
  readonly roots: RootLists;
  readonly hit: number | null;
  readonly minorRadius: number;
}

/** Where the cursor is: a panel, and an x in the SVG's units. */
interface Cursor {
  readonly panel: number;
  readonly x: number;
}

const READOUT_PROMPT = 'Move the pointer over the plot, or focus it and press the arrow keys, to read t and F(t).';

export class PlotView {
  private input: PlotInput | null = null;
  private drawn: QuarticPlot | null = null;
  private cursor: Cursor | null = null;
  private zoom: PlotZoom = 'roots';

  constructor(private readonly elements: PlotElements) {
    const { plot } = elements;
    for (const radio of elements.zoom) radio.addEventListener('change', () => this.setZoom(radio.value as PlotZoom));
    plot.addEventListener('pointermove', (event) => this.point(event));
    plot.addEventListener('pointerdown', (event) => this.point(event));
    plot.addEventListener('keydown', (event) => this.key(event));
    plot.addEventListener('focus', () => {
      if (!this.cursor) this.place(this.firstCursor());
    });
  }

  /** Draws `input`, or hides the figure where it is null or has no chord. */
  show(input: PlotInput | null): void {
    this.input = input;
    this.cursor = null;
    this.draw();
  }

  private setZoom(zoom: PlotZoom): void {
    this.zoom = zoom;
    this.cursor = null;
    this.draw();
  }

  private draw(): void {
    const { plot, readout, eye, scale, equations } = this.elements;
    const figure = plot.closest('figure');
    const input = this.input;
    this.drawn = input ? quarticPlot(input.quartic, input.roots, input.hit, this.zoom) : null;
    const drawn = this.drawn;
    if (!input || !drawn) {
      plot.replaceChildren();
      equations.replaceChildren();
      equations.hidden = true;
      figure?.setAttribute('hidden', '');
      return;
    }
    figure?.removeAttribute('hidden');
    equations.hidden = false;
    for (const radio of this.elements.zoom) radio.checked = radio.value === this.zoom;
    plot.setAttribute('viewBox', `0 0 ${PLOT_WIDTH} ${drawn.height}`);
    plot.replaceChildren(...drawn.panels.flatMap((panel, k) => drawPanel(panel, drawn.zoom, k)));
    const first = drawn.panels[0]?.range[0] ?? 0;
    const last = drawn.panels[drawn.panels.length - 1]?.range[1] ?? 0;
    plot.setAttribute('aria-valuemin', String(first));
    plot.setAttribute('aria-valuemax', String(last));
    scale.textContent = scaleWords(drawn, this.zoom);
    eye.textContent = [offPlotWords(drawn, input.roots), eyeWords(drawn)].filter(Boolean).join(' ');
    readout.textContent = READOUT_PROMPT;
    plot.removeAttribute('aria-valuenow');
    plot.setAttribute('aria-valuetext', READOUT_PROMPT);
    equations.replaceChildren(
      paragraph(
        `The torus in its own frame (axis y), R = ${formatNumber(input.quartic.majorRadius, 6)}, r = ${formatNumber(input.minorRadius, 6)}:`,
      ),
      mathElement(torusMath()),
      paragraph('F(t), its left side minus its right side at the point eye + t·direction of this ray:'),
      mathElement(quarticMath(input.quartic)),
    );
  }

  /** The cursor at the first reference root (else the first root, else the middle). */
  private firstCursor(): Cursor {
    const panel = this.drawn?.panels[0];
    const root = panel?.markers.find((m) => m.kind === 'reference') ?? panel?.markers[0];
    return { panel: 0, x: root?.x ?? (PLOT_LEFT + PLOT_RIGHT) / 2 };
  }

  private point(event: PointerEvent): void {
    const drawn = this.drawn;
    if (!drawn) return;
    const box = this.elements.plot.getBoundingClientRect();
    if (!(box.width > 0 && box.height > 0)) return;
    const x = ((event.clientX - box.left) / box.width) * PLOT_WIDTH;
    const y = ((event.clientY - box.top) / box.height) * drawn.height;
    const panel = Math.min(drawn.panels.length - 1, Math.max(0, Math.floor(y / PANEL_HEIGHT)));
    this.place({ panel, x });
  }

  private key(event: KeyboardEvent): void {
    const drawn = this.drawn;
    if (!drawn || event.altKey || event.ctrlKey || event.metaKey) return;
    const at = this.cursor ?? this.firstCursor();
    const step = event.shiftKey ? 10 : 1;
    const last = drawn.panels.length - 1;
    const moves: Record<string, () => Cursor> = {
      ArrowRight: () => this.moved(at, step),
      ArrowUp: () => this.moved(at, step),
      ArrowLeft: () => this.moved(at, -step),
      ArrowDown: () => this.moved(at, -step),
      PageUp: () => this.moved(at, 40),
      PageDown: () => this.moved(at, -40),
      Home: () => ({ panel: 0, x: PLOT_LEFT }),
      End: () => ({ panel: last, x: PLOT_RIGHT }),
    };
    const move = moves[event.key];
    if (!move) return;
    event.preventDefault();
    this.place(move());
  }

  /** The cursor `dx` further along, going on into the next (or previous) panel at an edge. */
  private moved(at: Cursor, dx: number): Cursor {
    const last = (this.drawn?.panels.length ?? 1) - 1;
    const x = at.x + dx;
    if (x > PLOT_RIGHT)
      return at.panel < last && at.x >= PLOT_RIGHT ? { panel: at.panel + 1, x: PLOT_LEFT } : { ...at, x: PLOT_RIGHT };
    if (x < PLOT_LEFT)
      return at.panel > 0 && at.x <= PLOT_LEFT ? { panel: at.panel - 1, x: PLOT_RIGHT } : { ...at, x: PLOT_LEFT };
    return { ...at, x };
  }

  /** Moves the cursor to `at` and reads out t and F(t) there. */
  private place(at: Cursor): void {
    const panel = this.drawn?.panels[at.panel];
    if (!panel || !this.input) return;
    const x = Math.min(PLOT_RIGHT, Math.max(PLOT_LEFT, at.x));
    this.cursor = { panel: at.panel, x };
    const d = panelDistance(panel, x);
    const f = worldQuartic(this.input.quartic)(d);
    const text = `t = ${formatNumber(d, 7)}, F(t) = ${formatNumber(f, 4)}`;
    const { plot, readout } = this.elements;
    readout.textContent = text;
    plot.setAttribute('aria-valuenow', String(d));
    plot.setAttribute('aria-valuetext', text);
    plot.querySelector('.cursor')?.remove();
    const cx = panelX(panel, d);
    const group = svg('g', { class: 'cursor' });
    group.append(
      svg('line', { x1: cx, y1: panel.top + AREA_TOP, x2: cx, y2: panel.top + AREA_BOTTOM }),
      svg('circle', { cx, cy: panelY(panel, f), r: 3 }),
    );
    plot.append(group);
  }
}

function paragraph(text: string): HTMLParagraphElement {
  const p = document.createElement('p');
  p.textContent = text;
  return p;
}
