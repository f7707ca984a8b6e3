// Supersampled float64 reference of the textured, diffusely lit picture: n×n point samples per
// pixel, each traced with the reference tracer, textured by a bilinear lookup of the pattern in
// linear light (repeat addressing, the app's repeat counts) and lit like the app with specular and
// shadows off, then averaged in linear light. Also says which pixels lie wholly on the torus and
// which straddle a wrap line of u or v (where a naively filtered texture shows a seam).

import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { referenceCamera, referenceNormal, sphereTrace, type ReferenceScene } from '../../oracles/reference-tracer';
import { add, dot, scale, type Vec3 } from '../../../src/math/vec3';
import { encodeSrgb } from '../../../src/scene/colour';
import { AMBIENT, BACKGROUND, textureRepeat } from '../../../src/scene/look';
import type { Image } from './images';

export interface TexturedReference {
  readonly image: Image;
  /** Every sample of the pixel hits the torus. */
  readonly interior: Uint8Array;
  /** The pixel's samples straddle phi = 0 (the u wrap) or theta = 0 (the v wrap). */
  readonly seam: Uint8Array;
}

interface Texture {
  readonly width: number;
  readonly height: number;
  /** Linear RGB per texel. */
  readonly linear: Float64Array;
}

const decode = (byte: number) => {
  const c = byte / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};

export function readTexture(path: string): Texture {
  const png = PNG.sync.read(readFileSync(path));
  const linear = new Float64Array(png.width * png.height * 3);
  for (let k = 0; k < png.width * png.height; k++) {
    for (let c = 0; c < 3; c++) linear[k * 3 + c] = decode(png.data[k * 4 + c] ?? 0);
  }
  return { width: png.width, height: png.height, linear };
}

function bilinear(texture: Texture, u: number, v: number): Vec3 {
  const x = u * texture.width - 0.5;
  const y = v * texture.height - 0.5;
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = x - x0;
  const fy = y - y0;
  const texel = (i: number, j: number, c: number) => {
    const ii = ((i % texture.width) + texture.width) % texture.width;
    const jj = ((j % texture.height) + texture.height) % texture.height;
    return texture.linear[(jj * texture.width + ii) * 3 + c] ?? 0;
  };
  const out: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    const top = texel(x0, y0, c) * (1 - fx) + texel(x0 + 1, y0, c) * fx;
    const bottom = texel(x0, y0 + 1, c) * (1 - fx) + texel(x0 + 1, y0 + 1, c) * fx;
    out[c] = top * (1 - fy) + bottom * fy;
  }
  return out;
}

/** `toLight` is the unit light direction in the torus frame. */
export function renderTexturedReference(
  scene: ReferenceScene,
  texture: Texture,
  toLight: Vec3,
  samples = 8,
): TexturedReference {
  const { width, height } = scene;
  const rho = scene.minorRadius / scene.majorRadius;
  const [repeatU, repeatV] = textureRepeat(scene.majorRadius, scene.minorRadius);
  const camera = referenceCamera({ ...scene, width: width * samples, height: height * samples });
  const data = new Uint8Array(width * height * 4);
  const interior = new Uint8Array(width * height);
  const seam = new Uint8Array(width * height);
  const nearZero = 0.2;
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const sum = [0, 0, 0];
      let hits = 0;
      const signs = { phi: new Set<number>(), theta: new Set<number>() };
      for (let sj = 0; sj < samples; sj++) {
        for (let si = 0; si < samples; si++) {
          const ray = camera.ray(i * samples + si, j * samples + sj);
          const t = sphereTrace(ray.origin, ray.dir, rho).t;
          let colour: Vec3 = BACKGROUND;
          if (t !== null) {
            hits++;
            const p = add(ray.origin, scale(ray.dir, t));
            const phi = Math.atan2(p[2], p[0]);
            const theta = Math.atan2(p[1], Math.hypot(p[0], p[2]) - 1);
            if (Math.abs(phi) < nearZero) signs.phi.add(Math.sign(phi) || 1);
            if (Math.abs(theta) < nearZero) signs.theta.add(Math.sign(theta) || 1);
            const u = (((phi / (2 * Math.PI)) % 1) + 1) % 1;
            const v = (((theta / (2 * Math.PI)) % 1) + 1) % 1;
            const albedo = bilinear(texture, u * repeatU, v * repeatV);
            const n = referenceNormal(p, rho);
            const facing = dot(n, ray.dir) > 0 ? scale(n, -1) : n;
            const light = AMBIENT + (1 - AMBIENT) * Math.max(dot(facing, toLight), 0);
            colour = scale(albedo, light);
          }
          for (let c = 0; c < 3; c++) sum[c] = (sum[c] ?? 0) + (colour[c] ?? 0);
        }
      }
      const at = j * width + i;
      const n = samples * samples;
      for (let c = 0; c < 3; c++) data[at * 4 + c] = Math.round(255 * encodeSrgb((sum[c] ?? 0) / n));
      data[at * 4 + 3] = 255;
      interior[at] = hits === n ? 1 : 0;
      seam[at] = signs.phi.size === 2 || signs.theta.size === 2 ? 1 : 0;
    }
  }
  return { image: { width, height, data }, interior, seam };
}
