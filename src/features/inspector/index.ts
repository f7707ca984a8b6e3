// The ray inspector's entry, loaded on first use through src/app/feature-registry.ts: Inspect
// mode and its panel for the page, and the inspection of one pixel's ray for torusApp.inspect.

import type { Notices } from '../../ui/notices';
import { InspectMode, type InspectedApp, type InspectModeElements } from './mode';
import { InspectorPanel, type InspectorElements } from './panel';

export { inspectPixel, pixelProblem, type RayInspection } from './inspection';
export type { InspectMode } from './mode';

/** Inspect mode over the page's elements, with its panel. */
export function createInspectMode(
  app: InspectedApp,
  elements: InspectModeElements,
  panelElements: InspectorElements,
  notices: Notices,
  report: (error: unknown) => void,
): InspectMode {
  return new InspectMode(app, elements, new InspectorPanel(panelElements, notices), report);
}
