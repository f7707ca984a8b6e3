// The accuracy scenes of the rest of the torus family: the thinnest tubes (r/R 1e-4 to 0.002), the
// fattest ring tori (0.95 to 0.9999), the horn torus (r/R = 1) and spindle tori (up to 3), seen
// close, from afar and edge-on, with the eye in the solid and inside the lemon, looking at a
// singular point, with and without the cut.

import { from, scene, type StressScene } from './stress-scenes';

/** A spindle's upper singular point, (0, √(ρ² − 1), 0) in units of R. */
const apex = (ratio: number) => Math.sqrt(ratio * ratio - 1);

export const FAMILY_SCENES: readonly StressScene[] = [
  scene({
    name: 'thin-1e-4-close',
    what: 'r/R 1e-4, close to the tube',
    ratio: 1e-4,
    eye: [1.0002, 0.0003, -0.0015],
    target: [1, 0, 0.001],
    fov: 60,
  }),
  scene({
    name: 'thin-5e-4-near',
    what: 'r/R 5e-4 from 0.02 radii',
    ratio: 5e-4,
    eye: [1.003, 0.004, 0.02],
    target: [1, 0, -0.01],
    fov: 50,
  }),
  scene({ name: 'fat-0.99', what: 'r/R 0.99', ratio: 0.99, eye: from(5, -40, 35) }),
  scene({
    name: 'fat-0.9999-hole',
    what: 'r/R 0.9999, into the tiny hole',
    ratio: 0.9999,
    eye: [0.02, 2.5, 0.03],
    target: [0, 0, 0],
    fov: 2,
  }),
  scene({ name: 'near-horn-ring-cut', what: 'r/R 1 − 1e-4, cut open', ratio: 0.9999, eye: from(3, 25, 30), cut: true }),
  scene({ name: 'horn-near', what: 'horn torus (r/R 1) from 3 radii', ratio: 1, eye: from(3, 20, 35) }),
  scene({
    name: 'horn-singular',
    what: 'horn torus, down the axis at its singular point',
    ratio: 1,
    eye: [0.01, 3, 0.02],
    target: [0, 0, 0],
    fov: 3,
  }),
  scene({ name: 'horn-far-1e4', what: 'horn torus from 10⁴ radii', ratio: 1, eye: from(1e4, -30, 25), fov: 0.03 }),
  scene({ name: 'horn-cut', what: 'horn torus, cut open', ratio: 1, eye: from(3, -50, 20), cut: true }),
  scene({ name: 'spindle-1.0001-edge-on', what: 'r/R 1 + 1e-4, edge-on', ratio: 1.0001, eye: from(4, 30, 0) }),
  scene({
    name: 'spindle-1.0001-lemon',
    what: 'r/R 1 + 1e-4, cut open, at its tiny lemon',
    ratio: 1.0001,
    eye: from(2, 20, 10),
    target: [0, 0, 0],
    fov: 1.2,
    cut: true,
  }),
  scene({ name: 'spindle-1.5', what: 'spindle r/R 1.5 from 4 radii', ratio: 1.5, eye: from(4, 15, 30) }),
  scene({ name: 'spindle-1.5-cut', what: 'spindle r/R 1.5, cut open', ratio: 1.5, eye: from(4, 15, 30), cut: true }),
  scene({
    name: 'spindle-1.5-solid',
    what: 'spindle, eye in the solid, looking at the lemon',
    ratio: 1.5,
    eye: [1.5, 0.2, 0.1],
    target: [0, 0, 0],
    fov: 90,
  }),
  scene({
    name: 'spindle-1.5-lemon',
    what: 'spindle, eye inside the lemon',
    ratio: 1.5,
    eye: [0.2, 0.3, 0.1],
    target: [-0.1, -0.2, 0],
    fov: 100,
  }),
  scene({
    name: 'spindle-1.5-singular',
    what: 'spindle, down the axis at a singular point',
    ratio: 1.5,
    eye: [0.01, 4, 0.02],
    target: [0, apex(1.5), 0],
    fov: 10,
  }),
  scene({
    name: 'spindle-1.5-axis-cut',
    what: 'spindle, eye on the axis, cut open',
    ratio: 1.5,
    eye: [0, 5, 0],
    cut: true,
  }),
  scene({
    name: 'spindle-3-far-1e4',
    what: 'spindle r/R 3 from 10⁴ radii',
    ratio: 3,
    eye: from(1e4, 50, 20),
    fov: 0.05,
  }),
  scene({
    name: 'spindle-3-edge-on-cut',
    what: 'spindle r/R 3, edge-on, cut open',
    ratio: 3,
    eye: from(9, -20, 0),
    tilt: 10,
    cut: true,
  }),
];
