import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createMeshAdjacency, surfacePath, vertexNormals, type TriangleMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { maxDifference } from '../../helpers/numeric';
import { seeded } from '../../helpers/seeded';
import { mesh } from '../deform/meshes';
import { distanceToEdges, heightfield, octaSphere, pointsOf, polylineLength, vertex, vertexAt } from './meshes';

/** The contract's plane: through P_from, normal (P_to - P_from) x (n_from + n_to), made unit. */
function plane(m: TriangleMesh, from: number, to: number): { n: number[]; at: number[] } {
  const normals = vertexNormals(m), a = vertex(m, from), b = vertex(m, to);
  const c = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
  const s = [0, 1, 2].map((d) => normals[3 * from + d]! + normals[3 * to + d]!);
  const n = [c[1]! * s[2]! - c[2]! * s[1]!, c[2]! * s[0]! - c[0]! * s[2]!, c[0]! * s[1]! - c[1]! * s[0]!];
  const l = Math.hypot(n[0]!, n[1]!, n[2]!);
  return { n: n.map((x) => x / l), at: a };
}
const signed = (pl: { n: number[]; at: number[] }, q: ArrayLike<number>) =>
  pl.n[0]! * (q[0]! - pl.at[0]!) + pl.n[1]! * (q[1]! - pl.at[1]!) + pl.n[2]! * (q[2]! - pl.at[2]!);

/**
 * The whole cut of the plane with the mesh by brute force: for every face, the segment between
 * the points where the plane crosses its edges (vertices below -1e-12 on one side, the rest on
 * the other; from and to on the plane), summed. On a sphere that is one loop through both.
 */
function cutLength(m: TriangleMesh, from: number, to: number): number {
  const pl = plane(m, from, to);
  const d = (v: number) => (v === from || v === to ? 0 : signed(pl, vertex(m, v)));
  let total = 0;
  for (let t = 0; t < m.indices.length; t += 3) {
    const hits: number[][] = [];
    for (let e = 0; e < 3; e++) {
      const a = m.indices[t + e]!, b = m.indices[t + ((e + 1) % 3)]!;
      const da = d(a), db = d(b);
      if ((da < -1e-12) === (db < -1e-12)) continue;
      const s = da / (da - db), pa = vertex(m, a), pb = vertex(m, b);
      hits.push([0, 1, 2].map((k) => pa[k]! + s * (pb[k]! - pa[k]!)));
    }
    if (hits.length === 2) total += Math.hypot(hits[0]![0]! - hits[1]![0]!, hits[0]![1]! - hits[1]![1]!, hits[0]![2]! - hits[1]![2]!);
  }
  return total;
}

/**
 * Whether the brute-force cut joins from and to: its segments as a graph (a node a crossed
 * edge, a face with two crossings an arc), searched from the crossed edges at `from`.
 */
function cutJoins(m: TriangleMesh, from: number, to: number): boolean {
  const pl = plane(m, from, to);
  const negative = (v: number) => v !== from && v !== to && signed(pl, vertex(m, v)) < -1e-12;
  const key = (a: number, b: number) => (a < b ? `${a}-${b}` : `${b}-${a}`);
  const links = new Map<string, string[]>();
  const link = (p: string, q: string) => { links.set(p, [...(links.get(p) ?? []), q]); };
  for (let t = 0; t < m.indices.length; t += 3) {
    const crossed: string[] = [];
    for (let e = 0; e < 3; e++) {
      const a = m.indices[t + e]!, b = m.indices[t + ((e + 1) % 3)]!;
      if (negative(a) !== negative(b)) crossed.push(key(a, b));
    }
    if (crossed.length === 2) { link(crossed[0]!, crossed[1]!); link(crossed[1]!, crossed[0]!); }
  }
  const at = (k: string, v: number) => k.split('-').map(Number).includes(v);
  const queue = [...links.keys()].filter((k) => at(k, from)), seen = new Set(queue);
  while (queue.length) {
    const k = queue.pop()!;
    if (at(k, to)) return true;
    for (const q of links.get(k) ?? []) if (!seen.has(q)) { seen.add(q); queue.push(q); }
  }
  return false;
}

/** What every path must be: from P_from to P_to, each point on the plane and on an edge of the mesh. */
function expectContract(m: TriangleMesh, from: number, to: number, path: Float64Array): void {
  const points = pointsOf(path), pl = plane(m, from, to);
  expect(points[0]).toEqual(vertex(m, from));
  expect(points[points.length - 1]).toEqual(vertex(m, to));
  for (const q of points) {
    expect(Math.abs(signed(pl, q))).toBeLessThanOrEqual(1e-12);
    expect(distanceToEdges(m, q)).toBeLessThanOrEqual(1e-12);
  }
}

describe('paths/surfacePath', () => {
  describe('surfacePath', () => {
    const sphere = octaSphere(8);
    const adjacency = createMeshAdjacency(sphere);

    it('runs along the edges of a meridian, through its vertices, from the pole to the equator', () => {
      // x = 0 is a plane of symmetry: both vertex normals lie in it, so the plane is x = 0, which
      // holds the octahedron's edge from (0, 1, 0) to (0, 0, 1), cut in 8: the path is its 9 vertices
      // normalize(0, 1 - k/8, k/8)
      const from = vertexAt(sphere, 0, 1, 0), to = vertexAt(sphere, 0, 0, 1);
      const path = pointsOf(surfacePath(sphere, from, to));
      expect(path).toHaveLength(9);
      path.forEach((q, k) => {
        const l = Math.hypot(1 - k / 8, k / 8);
        expect(q[0]).toBe(0);
        expect(q[1]).toBeCloseTo((1 - k / 8) / l, 14);
        expect(q[2]).toBeCloseTo(k / 8 / l, 14);
      });
      // to the next vertex down the meridian: the edge between them is on the plane, the path that edge
      const next = vertexAt(sphere, 0, 7 / 8 / Math.hypot(7 / 8, 1 / 8), 1 / 8 / Math.hypot(7 / 8, 1 / 8));
      expect(pointsOf(surfacePath(sphere, from, next))).toEqual([vertex(sphere, from), vertex(sphere, next)]);
      // the other way round is three quarters of the meridian: the quarter is the shorter
      expect(polylineLength(surfacePath(sphere, from, to, { adjacency }))).toBeCloseTo(cutLength(sphere, from, to) / 4, 12);
    });

    it('on a sphere: on the great circle, on edges, the shorter way between its vertices (seeded)', () => {
      const count = sphere.positions.length / 3;
      const pair = fc.tuple(fc.integer({ min: 0, max: count - 1 }), fc.integer({ min: 0, max: count - 1 }))
        .filter(([a, b]) => a !== b && Math.hypot(...[0, 1, 2].map((d) => sphere.positions[3 * a + d]! + sphere.positions[3 * b + d]!)) > 0.2);
      const normals = vertexNormals(sphere);
      fc.assert(fc.property(pair, ([from, to]) => {
        const path = surfacePath(sphere, from, to, { adjacency, normals });
        expectContract(sphere, from, to, path);
        const pl = plane(sphere, from, to);
        // the vertex normals of this sphere (512 faces) are radial to within a few degrees, so the
        // plane passes within a few hundredths of the centre: a great circle, as the chapter says
        expect(Math.abs(signed(pl, [0, 0, 0]))).toBeLessThan(0.05);
        // every point inside the unit sphere and outside the octahedron's inscribed one
        for (const q of pointsOf(path)) {
          expect(Math.hypot(q[0]!, q[1]!, q[2]!)).toBeLessThanOrEqual(1 + 1e-12);
          expect(Math.hypot(q[0]!, q[1]!, q[2]!)).toBeGreaterThan(0.95);
        }
        // the shorter way round: at most half the whole cut, and no shorter than the chord
        const length = polylineLength(path), a = vertex(sphere, from), b = vertex(sphere, to);
        expect(length).toBeLessThanOrEqual(cutLength(sphere, from, to) / 2 + 1e-12);
        expect(length).toBeGreaterThanOrEqual(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!) - 1e-12);
        // near the great-circle arc r * angle (the polygon is inscribed, and the plane misses the centre a little)
        const angle = Math.acos(Math.min(1, a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!));
        expect(Math.abs(length / angle - 1)).toBeLessThan(0.05);
        // from to to and back: the same points reversed
        const back = surfacePath(sphere, to, from, { adjacency, normals });
        expect(back.length).toBe(path.length);
        expect(maxDifference(pointsOf(back).reverse().flat(), Array.from(path))).toBeLessThanOrEqual(1e-12);
      }), seeded(40));
    });

    it('on an open terrain: a path exactly when the brute-force cut joins the two, within it (seeded)', () => {
      const terrain = heightfield(12, 3, (x, z) => 0.4 * Math.sin(1.3 * x) * Math.cos(0.9 * z) + 0.1 * x);
      const adjacencyT = createMeshAdjacency(terrain), count = terrain.positions.length / 3;
      const pair = fc.tuple(fc.integer({ min: 0, max: count - 1 }), fc.integer({ min: 0, max: count - 1 })).filter(([a, b]) => a !== b);
      let joined = 0;
      fc.assert(fc.property(pair, ([from, to]) => {
        if (!cutJoins(terrain, from, to)) {
          expectInvalidInput(() => surfacePath(terrain, from, to, { adjacency: adjacencyT }), 'to');
          return;
        }
        joined++;
        const path = surfacePath(terrain, from, to, { adjacency: adjacencyT });
        expectContract(terrain, from, to, path);
        expect(polylineLength(path)).toBeLessThanOrEqual(cutLength(terrain, from, to) + 1e-12);
      }), seeded(60));
      expect(joined).toBeGreaterThan(30);
    });

    it('refuses from = to, indices that are not vertices, an undefined plane, and ends no walk joins', () => {
      const pole = vertexAt(sphere, 0, 1, 0), south = vertexAt(sphere, 0, -1, 0);
      expectInvalidInput(() => surfacePath(sphere, pole, pole), 'to');
      expectInvalidInput(() => surfacePath(sphere, -1, pole), 'from');
      expectInvalidInput(() => surfacePath(sphere, 1.5, pole), 'from');
      expectInvalidInput(() => surfacePath(sphere, pole, 1e6), 'to');
      // antipodes: the normals cancel
      expectInvalidInput(() => surfacePath(sphere, pole, south), 'to');
      // two triangles apart
      const apart = mesh([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0], [0, 1, 2, 3, 4, 5]);
      expectInvalidInput(() => surfacePath(apart, 0, 4), 'to');
      expectInvalidInput(() => surfacePath(sphere, pole, 3, { adjacency: createMeshAdjacency(octaSphere(2)) }), 'adjacency');
      expectInvalidInput(() => surfacePath(sphere, pole, 3, { normals: new Float64Array(3) }), 'normals');
    });
  });
});
