/**
 * Meshes the path tests share: a sphere from a subdivided octahedron (its coordinate planes
 * are planes of symmetry holding vertices and edges, so some great circles run exactly along
 * edges), heightfield grids (a bowl, a tilted plane, a valley), and small brute-force helpers.
 */
import type { TriangleMesh } from '../../../src/engine/index';

/**
 * The octahedron with each face cut into n^2 triangles, projected onto the unit sphere;
 * counter-clockwise seen from outside. Vertex (0, 1, 0) is the north pole.
 */
export function octaSphere(n: number): TriangleMesh {
  const pos: number[] = [], idx: number[] = [];
  const ids = new Map<string, number>();
  const vertex = (x: number, y: number, z: number): number => {
    const l = Math.hypot(x, y, z);
    const key = [x / l, y / l, z / l].map((v) => v.toFixed(12)).join();
    let i = ids.get(key);
    if (i === undefined) { i = pos.length / 3; pos.push(x / l, y / l, z / l); ids.set(key, i); }
    return i;
  };
  const faces = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], [[-1, 0, 0], [0, -1, 0], [0, 0, 1]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]], [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], [[0, -1, 0], [-1, 0, 0], [0, 0, -1]], [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
  ];
  for (const [A, B, C] of faces) {
    const at = (i: number, j: number): number => {
      const a = (n - i - j) / n, b = i / n, c = j / n;
      return vertex(a * A![0]! + b * B![0]! + c * C![0]!, a * A![1]! + b * B![1]! + c * C![1]!, a * A![2]! + b * B![2]! + c * C![2]!);
    };
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n - i; j++) {
        idx.push(at(i, j), at(i + 1, j), at(i, j + 1));
        if (j < n - i - 1) idx.push(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return { positions: Float64Array.from(pos), indices: Uint32Array.from(idx) };
}

/**
 * A heightfield y = h(x, z) on an (n + 1) x (n + 1) grid over [-half, half]^2, two triangles a
 * cell (cut along the same diagonal), counter-clockwise seen from +y.
 */
export function heightfield(n: number, half: number, h: (x: number, z: number) => number): TriangleMesh {
  const pos = new Float64Array((n + 1) * (n + 1) * 3), idx: number[] = [];
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const x = -half + (2 * half * i) / n, z = -half + (2 * half * j) / n, o = 3 * (j * (n + 1) + i);
      pos[o] = x; pos[o + 1] = h(x, z); pos[o + 2] = z;
    }
  }
  const at = (i: number, j: number) => j * (n + 1) + i;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) idx.push(at(i, j), at(i + 1, j + 1), at(i + 1, j), at(i, j), at(i, j + 1), at(i + 1, j + 1));
  }
  return { positions: pos, indices: Uint32Array.from(idx) };
}

/** The vertex at (x, y, z) (within 1e-9), or -1. */
export function vertexAt(m: TriangleMesh, x: number, y: number, z: number): number {
  for (let v = 0; v < m.positions.length / 3; v++) {
    if (Math.hypot(m.positions[3 * v]! - x, m.positions[3 * v + 1]! - y, m.positions[3 * v + 2]! - z) < 1e-9) return v;
  }
  return -1;
}

export function vertex(m: TriangleMesh, v: number): number[] {
  return [m.positions[3 * v]!, m.positions[3 * v + 1]!, m.positions[3 * v + 2]!];
}

/** Distance from q to the segment ab. */
export function segmentDistance(q: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>): number {
  const ab = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!], aq = [q[0]! - a[0]!, q[1]! - a[1]!, q[2]! - a[2]!];
  const ll = ab[0]! * ab[0]! + ab[1]! * ab[1]! + ab[2]! * ab[2]!;
  const t = ll > 0 ? Math.min(1, Math.max(0, (ab[0]! * aq[0]! + ab[1]! * aq[1]! + ab[2]! * aq[2]!) / ll)) : 0;
  return Math.hypot(aq[0]! - t * ab[0]!, aq[1]! - t * ab[1]!, aq[2]! - t * ab[2]!);
}

/** The least distance from q to any edge of the mesh (every edge of every face, brute force). */
export function distanceToEdges(m: TriangleMesh, q: ArrayLike<number>): number {
  let best = Infinity;
  for (let t = 0; t < m.indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = vertex(m, m.indices[t + e]!), b = vertex(m, m.indices[t + ((e + 1) % 3)]!);
      best = Math.min(best, segmentDistance(q, a, b));
    }
  }
  return best;
}

/** Points of a flat array as [x, y, z] lists. */
export function pointsOf(flat: Float64Array): number[][] {
  const out: number[][] = [];
  for (let o = 0; o < flat.length; o += 3) out.push([flat[o]!, flat[o + 1]!, flat[o + 2]!]);
  return out;
}

export function polylineLength(flat: Float64Array): number {
  let length = 0;
  for (let o = 3; o < flat.length; o += 3) length += Math.hypot(flat[o]! - flat[o - 3]!, flat[o + 1]! - flat[o - 2]!, flat[o + 2]! - flat[o - 1]!);
  return length;
}
