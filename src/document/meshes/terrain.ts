import type { TriangleMesh } from '../../engine/index';

/** The terrain spans x and z in [-TERRAIN_HALF_M, TERRAIN_HALF_M]. */
export const TERRAIN_HALF_M = 5;

/** A gaussian hill of height 1 at (cx, cz), sigma wide. */
function hill(x: number, z: number, cx: number, cz: number, sigma: number): number {
  return Math.exp(-((x - cx) ** 2 + (z - cz) ** 2) / (2 * sigma * sigma));
}

/**
 * The terrain's height above its lowest point plus about 0.45 (before it is stood on the
 * ground): a bowl round (0.6, -0.4), a valley carved along a line through it, four gaussian
 * hills near the corners, and a ripple too gentle to make a hollow of its own. Checked on a
 * 65 x 65 grid: one local minimum, at the bowl's bottom near (0, -0.6), so a ball dropped
 * anywhere rolls down into the valley and along it to there (or off an edge).
 */
export function terrainHeight(x: number, z: number): number {
  const bowl = 0.045 * ((x - 0.6) ** 2 + (z + 0.4) ** 2);
  // the valley's floor is the line z + 0.4 = 0.35 (x - 0.6), 0.9 wide (sigma)
  const valley = -0.5 * Math.exp(-((z + 0.4 - 0.35 * (x - 0.6)) ** 2) / (2 * 0.9 ** 2));
  const hills = 1.5 * hill(x, z, 2.8, -2.6, 1.1) + 1.1 * hill(x, z, -2.8, 2.2, 1.2)
    + 0.8 * hill(x, z, -2.6, -2.4, 0.9) + 0.6 * hill(x, z, 2.4, 2.8, 0.9);
  const ripple = 0.06 * Math.sin(1.1 * x + 0.3) * Math.cos(0.9 * z - 0.5);
  return bowl + valley + hills + ripple;
}

/**
 * A heightfield over x and z in [-5, 5]: a (32 d + 1)-square grid of terrainHeight, each cell
 * two triangles wound counter-clockwise seen from above (the outside is up: with x right and z
 * towards the viewer, (p(i, j), p(i, j + 1), p(i + 1, j)) has normal dz dx along +y). Open: its
 * boundary edges are in one triangle each. Stood on the ground (lowest vertex at y = 0) and
 * centred in x and z like the other samples.
 */
export function terrain(d: number): TriangleMesh {
  const n = 32 * d;
  const positions = new Float64Array(3 * (n + 1) * (n + 1));
  let minY = Infinity, meanX = 0, meanZ = 0;
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j <= n; j++) {
      const x = -TERRAIN_HALF_M + (2 * TERRAIN_HALF_M * i) / n, z = -TERRAIN_HALF_M + (2 * TERRAIN_HALF_M * j) / n;
      const y = terrainHeight(x, z);
      positions.set([x, y, z], 3 * (i * (n + 1) + j));
      minY = Math.min(minY, y); meanX += x; meanZ += z;
    }
  }
  const count = (n + 1) * (n + 1);
  meanX /= count; meanZ /= count;
  for (let v = 0; v < count; v++) { positions[3 * v]! -= meanX; positions[3 * v + 1]! -= minY; positions[3 * v + 2]! -= meanZ; }
  const indices = new Uint32Array(6 * n * n);
  let t = 0;
  const at = (i: number, j: number) => i * (n + 1) + j;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      // the cell's diagonal from (i, j + 1) to (i + 1, j); both triangles counter-clockwise from above
      indices.set([at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)], t);
      t += 6;
    }
  }
  return { positions, indices };
}
