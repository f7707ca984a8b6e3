// The split picture's count and its one-line reason, in words. The closed form builds its quartic
// from the eye, so its coefficients grow like D⁴ (D the eye's distance in radii) and float32
// rounding cancels the roots away; thin tubes and an eye inside the hole defeat its absolute
// guards even up close. The robust solver starts each ray beside the torus and brackets the root.

import type { DisagreementCount } from './disagreement-pass';

/** Up to this distance (radii) a ring torus of ordinary tube is the closed form's home ground. */
const NEAR_RADII = 10;
/** Below this r/R the closed form's absolute guards (0.01, 1e-4) fail whatever the distance. */
const THIN_TUBE = 0.03;

/** What the picture is, for the reason: the eye's distance from the centre and r/R, both in radii. */
export interface CompareScene {
  readonly distance: number;
  readonly ratio: number;
}

const grouped = (n: number): string => n.toLocaleString('en-GB').replace(/,/g, '\u202f');

function share(part: number, whole: number): string {
  if (part === 0 || whole === 0) return '0 %';
  const percent = (100 * part) / whole;
  return percent < 0.1 ? 'under 0.1 %' : `${percent.toFixed(percent < 10 ? 1 : 0)} %`;
}

/** "The solvers disagree on 1 234 of 76 800 pixels (1.6 %; 9.8 % of the torus)." */
export function countWords(count: DisagreementCount): string {
  const { disagree, pixels, hitByEither } = count;
  if (disagree === 0) return `The solvers agree on all ${grouped(pixels)} pixels.`;
  const ofTorus = hitByEither > 0 ? `; ${share(disagree, hitByEither)} of the torus` : '';
  return `The solvers disagree on ${grouped(disagree)} of ${grouped(pixels)} pixels (${share(disagree, pixels)}${ofTorus}).`;
}

/** Why they disagree here, or why they do not, in one line. */
export function reasonWords(count: DisagreementCount, scene: CompareScene): string {
  const far = `${grouped(Math.round(scene.distance))} radii`;
  if (count.disagree === 0 || count.disagree < 1e-3 * count.hitByEither) {
    return scene.distance <= NEAR_RADII
      ? 'Close up both agree: the closed form fails from far away (eye=0,1100,2250&fov=0.08), on thin tubes or from inside the hole.'
      : `Both agree from ${far}, but the closed form's margin shrinks with distance.`;
  }
  if (scene.ratio < THIN_TUBE) {
    return "The tube is thin: the closed form's fixed guards (0.01, 1e-4) do not scale with it, while ours uses tolerances relative to r.";
  }
  if (scene.distance > NEAR_RADII) {
    return `From ${far} the closed form's quartic, formed at the eye, has coefficients near D⁴ that float32 rounds away (cancellation); ours starts each ray beside the torus.`;
  }
  return 'Up close the closed form still loses roots where its resolvent cubic cancels (grazing rays, an eye in the hole); ours brackets the first root and polishes it.';
}
