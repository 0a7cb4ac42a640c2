import type { TriangleMesh } from '../src/engine/index';

/** The deform and FFD sections' mesh: 250 rings of 400 vertices (100 000). */
export const TUBE_RINGS = 250, TUBE_AROUND = 400;

/**
 * A closed-round tube along z (radius 1, z from 0 to 4), `rings` of `around` vertices: every
 * vertex inside every step's range in the deform section, and inside the FFD section's lattice.
 */
export function benchTube(rings = TUBE_RINGS, around = TUBE_AROUND): TriangleMesh {
  const positions = new Float64Array(rings * around * 3);
  const indices = new Uint32Array((rings - 1) * around * 6);
  for (let k = 0, t = 0; k < rings; k++) {
    for (let j = 0; j < around; j++) {
      const a = (2 * Math.PI * j) / around, o = 3 * (k * around + j);
      positions[o] = Math.cos(a); positions[o + 1] = Math.sin(a); positions[o + 2] = (4 * k) / (rings - 1);
      if (k + 1 < rings) {
        const v = k * around + j, w = k * around + ((j + 1) % around);
        indices.set([v, w, w + around, v, w + around, v + around], t);
        t += 6;
      }
    }
  }
  return { positions, indices };
}
