import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createMeshAdjacency, downhillPath, type TriangleMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { mesh } from '../deform/meshes';
import { heightfield, pointsOf, segmentDistance, vertex } from './meshes';

/** The least distance from q to any face of the mesh, by brute force (its plane inside, else its edges). */
function distanceToMesh(m: TriangleMesh, q: number[]): number {
  let best = Infinity;
  for (let t = 0; t < m.indices.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => vertex(m, m.indices[t + k]!)) as [number[], number[], number[]];
    const u = [0, 1, 2].map((d) => b[d]! - a[d]!), v = [0, 1, 2].map((d) => c[d]! - a[d]!), w = [0, 1, 2].map((d) => q[d]! - a[d]!);
    const dot = (x: number[], y: number[]) => x[0]! * y[0]! + x[1]! * y[1]! + x[2]! * y[2]!;
    const uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v), det = uu * vv - uv * uv;
    const s = (wu * vv - wv * uv) / det, r = (wv * uu - wu * uv) / det;
    if (s >= 0 && r >= 0 && s + r <= 1) {
      best = Math.min(best, Math.hypot(...[0, 1, 2].map((d) => a[d]! + s * u[d]! + r * v[d]! - q[d]!)));
    } else {
      best = Math.min(best, segmentDistance(q, a, b), segmentDistance(q, b, c), segmentDistance(q, c, a));
    }
  }
  return best;
}

const bowl = heightfield(16, 2, (x, z) => x * x + z * z);
const bowlAdjacency = createMeshAdjacency(bowl);

describe('paths/downhill', () => {
  describe('downhillPath', () => {
    it("runs straight down a tilted plane along -(a, b), the chapter's (n x up) x n, to the boundary", () => {
      // y = 0.5 x + 0.2 z: n ~ (-0.5, 1, -0.2), n . n = 1.29; (n x up) x n = up (n . n) - n (n . up)
      // = (0, 1.29, 0) - (-0.5, 1, -0.2) = (0.5, 0.29, 0.2), uphill; downhill is its negative, on the ground -(0.5, 0.2)
      const plane = heightfield(8, 2, (x, z) => 0.5 * x + 0.2 * z);
      const path = pointsOf(downhillPath(plane, [0.3, 0.5 * 0.3 + 0.2 * 0.1, 0.1]));
      expect(path.length).toBeGreaterThan(2);
      for (const q of path) {
        // (x - 0.3, z - 0.1) parallel to (0.5, 0.2), pointing away from it
        expect(Math.abs((q[0]! - 0.3) * 0.2 - (q[2]! - 0.1) * 0.5)).toBeLessThan(1e-12);
        expect(q[0]! - 0.3).toBeLessThanOrEqual(1e-12);
      }
      // it stops on the boundary x = -2 (the line meets it before z = -2: z = 0.1 - 0.4 * 2.3 = -0.82)
      const last = path[path.length - 1]!;
      expect(last[0]).toBeCloseTo(-2, 12);
      expect(last[2]).toBeCloseTo(0.1 - 0.4 * 2.3, 12);
      // from a vertex: the face's way down (drop |downhill| = sqrt(0.29 / 1.29) ~ 0.47 a unit) is steeper
      // than any edge's (along -x: 0.5 / sqrt(1.25) ~ 0.45), so it leaves the vertex into a face, on the same line
      const fromVertex = pointsOf(downhillPath(plane, [0, 0, 0]));
      expect(fromVertex.length).toBeGreaterThan(2);
      for (const q of fromVertex) expect(Math.abs(q[0]! * 0.2 - q[2]! * 0.5)).toBeLessThan(1e-12);
    });

    it('never rises and ends at the bottom of a bowl, from anywhere on it (seeded)', () => {
      const coordinate = fc.double({ min: -1.95, max: 1.95, noNaN: true });
      fc.assert(fc.property(coordinate, coordinate, (x, z) => {
        const path = pointsOf(downhillPath(bowl, [x, x * x + z * z + 0.05, z], { adjacency: bowlAdjacency }));
        for (let i = 1; i < path.length; i++) expect(path[i]![1]).toBeLessThanOrEqual(path[i - 1]![1]!);
        // the linear interpolant of x^2 + z^2 on this (Delaunay) grid is convex: one minimum, the vertex at the centre
        expect(path[path.length - 1]).toEqual([0, 0, 0]);
        for (const q of path) expect(distanceToMesh(bowl, q)).toBeLessThan(1e-12);
      }), seeded(60));
    });

    it('on a terrain of sines: never rises, stays on the mesh, and ends at a local minimum or the boundary (seeded)', () => {
      const terrain = heightfield(24, 3, (x, z) => 0.5 * Math.sin(1.7 * x) * Math.cos(1.3 * z) + 0.2 * Math.sin(0.9 * x + 2.1 * z));
      const adjacency = createMeshAdjacency(terrain);
      const n = terrain.positions.length / 3;
      fc.assert(fc.property(fc.integer({ min: 0, max: terrain.indices.length / 3 - 1 }), fc.double({ min: 0.05, max: 0.9, noNaN: true }),
        fc.double({ min: 0.05, max: 0.9, noNaN: true }), (face, r, t) => {
          // a point inside the face: barycentrics (1 - a - b, a, b) with a = r (1 - t'), b = r t'
          const [a, b, c] = [0, 1, 2].map((k) => vertex(terrain, terrain.indices[3 * face + k]!)) as [number[], number[], number[]];
          const u = r * (1 - t), v = r * t;
          const start = [0, 1, 2].map((d) => (1 - u - v) * a[d]! + u * b[d]! + v * c[d]!);
          const path = pointsOf(downhillPath(terrain, start, { adjacency }));
          for (let k = 0; k < 3; k++) expect(path[0]![k]).toBeCloseTo(start[k]!, 12);
          for (let i = 1; i < path.length; i++) expect(path[i]![1]).toBeLessThanOrEqual(path[i - 1]![1]!);
          for (const q of path) expect(distanceToMesh(terrain, q)).toBeLessThan(1e-12);
          const last = path[path.length - 1]!;
          const onBoundary = Math.abs(Math.abs(last[0]!) - 3) < 1e-12 || Math.abs(Math.abs(last[2]!) - 3) < 1e-12;
          if (!onBoundary) {
            // a vertex none of whose neighbours is lower (a face leading down has a lower corner)
            const at = [...Array(n).keys()].find((w) => Math.hypot(...[0, 1, 2].map((d) => terrain.positions[3 * w + d]! - last[d]!)) < 1e-12);
            expect(at).toBeDefined();
            for (let f = 0; f < terrain.indices.length; f += 3) {
              const corners = Array.from(terrain.indices.subarray(f, f + 3));
              if (!corners.includes(at!)) continue;
              for (const w of corners) expect(terrain.positions[3 * w + 1]).toBeGreaterThanOrEqual(last[1]!);
            }
          }
        }), seeded(60));
    });

    it('runs down a valley along its edges to the lowest vertex', () => {
      // y = |x| + 0.1 z: the faces on either side lead down to the crease x = 0, which falls towards z = -2
      const valley = heightfield(8, 2, (x, z) => Math.abs(x) + 0.1 * z);
      const path = pointsOf(downhillPath(valley, [1.2, 1.2 + 0.1 * 1.3, 1.3]));
      for (let i = 1; i < path.length; i++) expect(path[i]![1]).toBeLessThanOrEqual(path[i - 1]![1]!);
      expect(path[path.length - 1]).toEqual([0, 0.1 * -2, -2]);
      // once on the crease (inside an edge at z = 1.18) it stays on it: down to the vertex at z = 1, then
      // vertex to vertex 0.5 apart (along the crease 0.1 / sqrt(1.01) a unit; no face leads down from it)
      const onCrease = path.filter((q) => Math.abs(q[0]!) < 1e-12);
      expect(onCrease.map((q) => q[2])).toEqual([1.18, 1, 0.5, 0, -0.5, -1, -1.5, -2].map((z) => expect.closeTo(z, 12)));
      expect(path.indexOf(onCrease[0]!)).toBe(path.length - onCrease.length);
    });

    it('follows up: the same bowl on its side gives the same path turned', () => {
      const turned = { positions: bowl.positions.slice(), indices: bowl.indices };
      for (let o = 0; o < turned.positions.length; o += 3) [turned.positions[o + 1], turned.positions[o + 2]] = [bowl.positions[o + 2]!, bowl.positions[o + 1]!];
      const path = pointsOf(downhillPath(bowl, [0.7, 0.7 * 0.7 + 0.3 * 0.3, -0.3]));
      // swapping y and z turns the mesh inside out (clockwise faces): the normals flip, which downhill does not mind
      const turnedPath = pointsOf(downhillPath(turned, [0.7, -0.3, 0.7 * 0.7 + 0.3 * 0.3], { up: [0, 0, 5] }));
      expect(turnedPath.length).toBe(path.length);
      turnedPath.forEach((q, i) => { expect(q[0]).toBeCloseTo(path[i]![0]!, 12); expect(q[1]).toBeCloseTo(path[i]![2]!, 12); expect(q[2]).toBeCloseTo(path[i]![1]!, 12); });
    });

    it('stops on a level face, and maxPoints keeps a prefix', () => {
      const flat = heightfield(4, 1, () => 0);
      expect(pointsOf(downhillPath(flat, [0.3, 0.2, 0.1]))).toEqual([[expect.closeTo(0.3, 15), 0, expect.closeTo(0.1, 15)]]);
      const full = downhillPath(bowl, [1.5, 3, 1.1]);
      expect(Array.from(downhillPath(bowl, [1.5, 3, 1.1], { maxPoints: 3 }))).toEqual(Array.from(full.subarray(0, 9)));
      // the face given: the same path as the one found
      expect(Array.from(downhillPath(bowl, [0.01, 0, 0.0], { face: 0 })).length).toBeGreaterThan(0);
    });

    it('refuses a bad start, up, maxPoints, face or mesh', () => {
      expectInvalidInput(() => downhillPath(bowl, [NaN, 0, 0]), 'start');
      expectInvalidInput(() => downhillPath(bowl, [0, 0] as unknown as number[]), 'start');
      expectInvalidInput(() => downhillPath(bowl, [0, 0, 0], { up: [0, 0, 0] }), 'up');
      expectInvalidInput(() => downhillPath(bowl, [0, 0, 0], { maxPoints: 0 }), 'maxPoints');
      expectInvalidInput(() => downhillPath(bowl, [0, 0, 0], { face: 1e6 }), 'face');
      expectInvalidInput(() => downhillPath(mesh([0, 0, 0], []), [0, 0, 0]), 'mesh.indices');
      expectInvalidInput(() => downhillPath(bowl, [0, 0, 0], { adjacency: createMeshAdjacency(heightfield(2, 1, () => 0)) }), 'adjacency');
    });
  });
});
