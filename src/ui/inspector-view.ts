// What Inspect mode asks of its panel, and the panel loaded on first use: the plot, its words and
// the hit's details are code the first frame does not need.

import type { RayInspection } from '../app/ray-inspection';
import type { InspectorElements, InspectorPanel } from './inspector-panel';
import type { Notices } from './notices';

export interface InspectorView {
  /** What the panel says before a point is picked. */
  prompt(): void;
  /** Shows `inspection` of a `size` picture. */
  render(inspection: RayInspection, size: readonly [number, number]): void;
  clearNotice(): void;
}

/** The panel, made when Inspect mode first asks for it; calls keep their order meanwhile. */
export function lazyInspectorView(
  elements: InspectorElements,
  notices: Notices,
  report: (error: unknown) => void,
): InspectorView {
  let panel: Promise<InspectorPanel> | null = null;
  const use = (call: (view: InspectorPanel) => void): void => {
    panel ??= import('./inspector-panel').then(({ InspectorPanel }) => new InspectorPanel(elements, notices));
    panel.then(call).catch(report);
  };
  return {
    prompt: () => use((view) => view.prompt()),
    render: (inspection, size) => use((view) => view.render(inspection, size)),
    clearNotice: () => use((view) => view.clearNotice()),
  };
}
