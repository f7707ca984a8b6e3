// The roots zoom's windows for the inspector's plot: the roots of all three lists gathered into
// groups of near roots, each shown in a linear window wide enough for its group and narrow enough
// that a root 1e-3 of the chord from another shows as a gap of a few pixels.

export type RootLists = Readonly<Record<'robust' | 'classic' | 'reference', readonly number[]>>;

/**
 * A roots panel spans ROOT_WINDOW of the chord either side of its cluster's middle: 266 px for
 * 0.08 of the chord, so a root 1e-3 of the chord from another lies 3.3 px from it.
 */
export const ROOT_WINDOW = 0.04;
/** Roots closer than this fraction of the chord to a cluster's first share its panel. */
const CLUSTER = 0.05;
/** At most this many roots panels; further roots join the last. */
export const MOST_PANELS = 4;
/**
 * The roots zoom's windows: the roots of all lists (a wrong one outside the chord too), ascending,
 * gathered into clusters (each root within CLUSTER of the chord of its cluster's first), at most
 * MOST_PANELS; each window is ROOT_WINDOW of the chord either side of its cluster's middle.
 */
export function rootWindows(roots: RootLists, chord: readonly [number, number]): [number, number][] {
  const length = chord[1] - chord[0];
  const inside = [...roots.robust, ...roots.classic, ...roots.reference].filter(Number.isFinite).sort((a, b) => a - b);
  const clusters: number[][] = [];
  for (const d of inside) {
    const last = clusters[clusters.length - 1];
    if (last && (d - (last[0] ?? d) <= CLUSTER * length || clusters.length === MOST_PANELS)) last.push(d);
    else clusters.push([d]);
  }
  return clusters.map((c) => {
    const middle = ((c[0] ?? 0) + (c[c.length - 1] ?? 0)) / 2;
    const half = Math.max(ROOT_WINDOW * length, ((c[c.length - 1] ?? 0) - (c[0] ?? 0)) * 0.6);
    return [middle - half, middle + half];
  });
}
