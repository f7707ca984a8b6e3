// The scene contract's parameter names and choice values, as the tests' oracle knows them: written
// out from docs/scene-contract.md, never imported from the app, so that the two can disagree. A
// unit test (tests/unit/scene/contract-names.test.ts) holds them to the app's own tables, so that a
// value added on one side only fails there instead of going untested.

/** Parameters whose value is one number. */
export const NUMBER_NAMES = [
  'R',
  'r',
  'fov',
  'tilt',
  'spin',
  'spinSpeed',
  'tiltSpeed',
  'lightSpeed',
  'shininess',
  'split',
] as const;

/** Parameters whose value is one of a list of names (`pattern`: the built-in patterns). */
export const CHOICE_NAMES: Readonly<Record<string, readonly string[]>> = {
  view: ['shaded', 'normal', 'mask', 'uv', 'depth', 'shadow'],
  pattern: ['checkered', 'geometric', 'waves'],
  filter: ['nearest', 'linear', 'trilinear', 'anisotropic'],
  lightFrame: ['object', 'world'],
  spinAxis: ['torus', 'world'],
  solver: ['robust', 'classic'],
};

/** Parameters that are `1` (on) or `0` (off). */
export const SWITCH_NAMES: readonly string[] = [
  'texture',
  'aa',
  'animate',
  'stats',
  'specular',
  'shadows',
  'cut',
  'compare',
];

/** Parameters with a value of their own shape: points `x,y,z`, `azimuth,elevation`, `WxH`. */
export const SHAPED_NAMES: readonly string[] = ['eye', 'target', 'light', 'size'];

/** Every parameter of the contract. */
export const PARAMETER_NAMES: readonly string[] = [
  ...NUMBER_NAMES,
  ...SHAPED_NAMES,
  ...Object.keys(CHOICE_NAMES),
  ...SWITCH_NAMES,
];

/** Parameters of the page rather than the scene (the ray inspector's point, embed): never in state(). */
export const PAGE_NAMES: readonly string[] = ['inspect', 'embed', 'ahead'];
