// What the inspector's plot says in words beside it: its scales (linear around the roots, or the
// whole ray's compressed F axis), where the eye (t = 0) is, on the plot or off it and on which
// side, and the roots that no panel shows. Plain text; no DOM here.

import type { PlotZoom, QuarticPlot, RootKind, RootLists } from './plot';
import { formatNumber } from './words';

export const SYMBOL: Record<RootKind, string> = { robust: '●', classic: '▲', reference: '✕' };

/** The scales of `drawn`, which was asked for at `asked` (the roots zoom falls back to the ray). */
export function scaleWords(drawn: QuarticPlot, asked: PlotZoom): string {
  const count = drawn.panels.length;
  if (drawn.zoom === 'roots') {
    const panels = count === 1 ? 'one panel' : `one panel for each of ${count} groups of roots`;
    return `Linear scales, ${panels}; t is the distance from the eye.`;
  }
  const none = asked === 'roots' ? ' (no root to zoom to)' : '';
  return `The whole ray inside the bounding sphere, F on a compressed scale sign(F)·log₁₀(1 + |F|/s)${none}; t is the distance from the eye.`;
}

/** Where the eye is: on the plot, or off it by how much and on which side. */
export function eyeWords(drawn: QuarticPlot): string {
  if (drawn.panels.some((p) => p.eyeX !== null)) return 'The eye, at t = 0, is the dashed line.';
  const first = drawn.panels[0]?.range[0] ?? 0;
  const last = drawn.panels[drawn.panels.length - 1]?.range[1] ?? 0;
  return last < 0
    ? `The eye, at t = 0, is off the plot, ${formatNumber(-last, 5)} to its right.`
    : `The eye, at t = 0, is off the plot, ${formatNumber(first, 5)} to its left.`;
}

/** The roots of each list that no panel of `drawn` shows, or '' when it shows them all. */
export function offPlotWords(drawn: QuarticPlot, roots: RootLists): string {
  const shown = drawn.panels.flatMap((p) => p.markers);
  const off = (['reference', 'robust', 'classic'] as const).flatMap((kind) => {
    const outside = roots[kind].filter((d) => !shown.some((m) => m.kind === kind && m.distance === d));
    return outside.length > 0 ? [`${SYMBOL[kind]} ${outside.map((d) => formatNumber(d, 6)).join(', ')}`] : [];
  });
  return off.length > 0 ? `Roots off the plot: ${off.join('; ')}.` : '';
}
