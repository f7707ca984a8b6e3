// Supersampled float64 reference of the `mask` view with anti-aliasing: the fraction of each
// pixel covered by the torus, from 16×16 stratified samples. Pixels whose centre, four corners and
// eight neighbouring centres all agree are taken as wholly in or out (no tube in these scenes is
// thinner than a pixel); the others are supersampled.

import { referenceCamera, sphereTrace, type ReferenceScene } from '../../oracles/reference-tracer';

export function renderCoverageReference(scene: ReferenceScene, samples = 16): Float64Array {
  const { width, height } = scene;
  const rho = scene.minorRadius / scene.majorRadius;
  const hitsAt = (grid: ReturnType<typeof referenceCamera>, i: number, j: number) => {
    const ray = grid.ray(i, j);
    return sphereTrace(ray.origin, ray.dir, rho).t !== null ? 1 : 0;
  };
  // Pixel centres, and pixel corners as the centres of a grid offset by half a pixel.
  const centres = referenceCamera(scene);
  const centre = new Uint8Array(width * height);
  for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) centre[j * width + i] = hitsAt(centres, i, j);
  const fine = referenceCamera({ ...scene, width: width * samples, height: height * samples });
  const corner = (i: number, j: number) =>
    hitsAt(fine, Math.min(i * samples, width * samples - 1), Math.min(j * samples, height * samples - 1));
  const coverage = new Float64Array(width * height);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const own = centre[j * width + i] ?? 0;
      let uniform =
        corner(i, j) === own && corner(i + 1, j) === own && corner(i, j + 1) === own && corner(i + 1, j + 1) === own;
      for (let dj = -1; dj <= 1 && uniform; dj++) {
        for (let di = -1; di <= 1 && uniform; di++) {
          const [x, y] = [i + di, j + dj];
          if (x >= 0 && y >= 0 && x < width && y < height && centre[y * width + x] !== own) uniform = false;
        }
      }
      if (uniform) {
        coverage[j * width + i] = own;
        continue;
      }
      let hits = 0;
      for (let sj = 0; sj < samples; sj++)
        for (let si = 0; si < samples; si++) hits += hitsAt(fine, i * samples + si, j * samples + sj);
      coverage[j * width + i] = hits / (samples * samples);
    }
  }
  return coverage;
}
