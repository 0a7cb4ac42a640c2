import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { interpolateVertices, mergeOnSphere, sphericalCorrespondence, type TriangleMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { expectCommonTopology, flippedSeenFrom } from './correspondence';
import { cube, cubeSphere, octahedron, radialMesh, rotated, signedVolume6, tetrahedron, torus } from './meshes';

type V3 = [number, number, number];

const direction = (m: TriangleMesh, v: number, c: V3): V3 => {
  const x = m.positions[3 * v]! - c[0], y = m.positions[3 * v + 1]! - c[1], z = m.positions[3 * v + 2]! - c[2], l = Math.hypot(x, y, z);
  return [x / l, y / l, z / l];
};
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

function undirectedEdges(indices: Uint32Array): Array<[number, number]> {
  const seen = new Set<string>(), out: Array<[number, number]> = [];
  for (let t = 0; t < indices.length; t += 3) for (let k = 0; k < 3; k++) {
    const u = indices[t + k]!, w = indices[t + ((k + 1) % 3)]!, key = u < w ? `${u},${w}` : `${w},${u}`;
    if (!seen.has(key)) { seen.add(key); out.push([u, w]); }
  }
  return out;
}

/**
 * Every crossing of an arc of A with an arc of B on the unit sphere, brute force (every edge
 * against every edge): the great circles' planes meet along n_a x n_b, and +-that direction is
 * a crossing when it lies within both arcs ((p x x) . n >= 0 and (x x q) . n >= 0).
 */
function bruteForceCrossings(a: TriangleMesh, ca: V3, b: TriangleMesh, cb: V3): V3[] {
  const out: V3[] = [];
  const edgesB = undirectedEdges(b.indices).map(([u, w]) => [direction(b, u, cb), direction(b, w, cb)] as const);
  for (const [u, w] of undirectedEdges(a.indices)) {
    const p = direction(a, u, ca), q = direction(a, w, ca), na = cross(p, q);
    for (const [r, s] of edgesB) {
      const nb = cross(r, s), x = cross(na, nb), l = Math.hypot(...x);
      if (l < 1e-14) continue;
      for (const sign of [1, -1]) {
        const y: V3 = [(sign * x[0]) / l, (sign * x[1]) / l, (sign * x[2]) / l];
        if (dot(cross(p, y), na) >= 0 && dot(cross(y, q), na) >= 0 && dot(cross(r, y), nb) >= 0 && dot(cross(y, s), nb) >= 0) out.push(y);
      }
    }
  }
  return out;
}

const CA: V3 = [0.2, -0.1, 0.3], CB: V3 = [-0.4, 0.5, 0.1];
// two star-shaped blobs in general position (B turned about a generic axis so no direction of one is the other's)
const blobA = radialMesh((x, y, z) => 1 + 0.2 * x * y - 0.15 * z, 5, 9, CA);
const blobB = rotated(radialMesh((x, y, z) => 1.4 + 0.3 * Math.sin(2 * x + y) + 0.1 * z * z, 7, 11, CB), [0.3, 0.8, -0.5], 0.7, CB);

describe('shape/spherical', () => {
  describe('mergeOnSphere', () => {
    it('cuts two star-shaped meshes alike: one index buffer, every vertex on its own surface, every original vertex kept, the same area', () => {
      const m = mergeOnSphere(blobA, blobB, { centerA: CA, centerB: CB });
      expect(m.perturbations).toBe(0);
      expectCommonTopology(blobA, blobB, m.a, m.b);
      // the numbering of the contract: A's vertices first, as they were, then B's
      const nA = blobA.positions.length / 3, nB = blobB.positions.length / 3;
      expect(Array.from(m.a.positions.subarray(0, 3 * nA))).toEqual(Array.from(blobA.positions));
      expect(Array.from(m.b.positions.subarray(3 * nA, 3 * (nA + nB)))).toEqual(Array.from(blobB.positions));
      expect(m.a.positions.length / 3).toBe(nA + nB + m.crossings);
      // the correspondence is the central projection's: B's vertex j sits on A where the ray from A's center along
      // B's direction of j meets A, and A's vertex i on B likewise
      let worst = 0;
      for (let j = 0; j < nB; j++) {
        const want = direction(blobB, j, CB), got = direction(m.a, nA + j, CA);
        worst = Math.max(worst, Math.hypot(want[0] - got[0], want[1] - got[1], want[2] - got[2]));
      }
      for (let i = 0; i < nA; i++) {
        const want = direction(blobA, i, CA), got = direction(m.b, i, CB);
        worst = Math.max(worst, Math.hypot(want[0] - got[0], want[1] - got[1], want[2] - got[2]));
      }
      expect(worst).toBeLessThan(1e-12);
      // both still enclose what they did (the signed volume of a closed mesh)
      expect(Math.abs(signedVolume6(m.a) - signedVolume6(blobA)) / signedVolume6(blobA)).toBeLessThan(1e-9);
      expect(Math.abs(signedVolume6(m.b) - signedVolume6(blobB)) / signedVolume6(blobB)).toBeLessThan(1e-9);
    });

    it('triangulates the sphere: seen from each center no triangle is turned over', () => {
      const m = mergeOnSphere(blobA, blobB, { centerA: CA, centerB: CB });
      expect(flippedSeenFrom(m.a, CA)).toBe(0);
      expect(flippedSeenFrom(m.b, CB)).toBe(0);
    });

    it("makes one new vertex per crossing of an A arc with a B arc, the brute force's crossings (every edge against every edge)", () => {
      const m = mergeOnSphere(blobA, blobB, { centerA: CA, centerB: CB });
      const reference = bruteForceCrossings(blobA, CA, blobB, CB);
      expect(reference.length).toBeGreaterThan(100);
      expect(m.crossings).toBe(reference.length);
      const nA = blobA.positions.length / 3, nB = blobB.positions.length / 3;
      // each new vertex (seen from A's center on A, and from B's on B) is one of the brute force's crossings, each used once
      const used = new Set<number>();
      for (let v = nA + nB; v < nA + nB + m.crossings; v++) {
        for (const [mesh, c] of [[m.a, CA], [m.b, CB]] as const) {
          const d = direction(mesh, v, c);
          let best = -1, bestDistance = Infinity;
          reference.forEach((x, i) => { const e = Math.hypot(x[0] - d[0], x[1] - d[1], x[2] - d[2]); if (e < bestDistance) { bestDistance = e; best = i; } });
          expect(bestDistance).toBeLessThan(1e-9);
          if (mesh === m.a) used.add(best);
        }
      }
      expect(used.size).toBe(reference.length);
    });

    it("finds the brute force's crossings of long arcs too (coarse solids turned at random: edges up to 109 degrees)", () => {
      fc.assert(fc.property(
        fc.constantFrom(tetrahedron(1), cube(1), octahedron(1)), fc.constantFrom(tetrahedron(2), cube(1.5), octahedron(0.8)),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.1, max: 1, noNaN: true })),
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        (a, b0, axis, angle) => {
          const b = rotated(b0, axis, angle);
          const m = mergeOnSphere(a, b, { centerA: [0, 0, 0], centerB: [0, 0, 0] });
          if (m.perturbations === 0) expect(m.crossings).toBe(bruteForceCrossings(a, [0, 0, 0], b, [0, 0, 0]).length);
          expectCommonTopology(a, b, m.a, m.b);
          expect(flippedSeenFrom(m.a, [0, 0, 0])).toBe(0);
        }), seeded(60));
    });

    it('seeded: random blobs about random centers, turned at random, keep every property', () => {
      fc.assert(fc.property(
        fc.integer({ min: 2, max: 6 }), fc.integer({ min: 3, max: 9 }), fc.integer({ min: 2, max: 6 }), fc.integer({ min: 3, max: 9 }),
        fc.double({ min: -0.3, max: 0.3, noNaN: true }), fc.double({ min: 0.1, max: 3, noNaN: true }),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.1, max: 1, noNaN: true })),
        (ra, sa, rb, sb, wobble, angle, axis) => {
          const a = radialMesh((x, _y, z) => 1 + wobble * x * z, ra, sa, CA);
          const b = rotated(radialMesh((_x, y) => 2 - wobble * y, rb, sb, CB), axis, angle, CB);
          const m = mergeOnSphere(a, b, { centerA: CA, centerB: CB });
          expectCommonTopology(a, b, m.a, m.b);
          expect(flippedSeenFrom(m.a, CA)).toBe(0);
          expect(flippedSeenFrom(m.b, CB)).toBe(0);
        }), seeded(25));
    });

    it('perturbs degenerate pairs instead of failing: shared directions, vertices on arcs, arcs along one great circle', () => {
      const cases: Array<[string, TriangleMesh, TriangleMesh]> = [
        ['a cube and a cube-sphere cut along its edges and diagonals', cube(1), cubeSphere(4, 1.3)],
        ['a mesh and itself', blobA, blobA],
        ['an octahedron and a UV sphere sharing its poles and meridians', octahedron(1), radialMesh(() => 1, 3, 8)],
      ];
      for (const [name, a, b] of cases) {
        const ca: V3 = a === blobA ? CA : [0, 0, 0], cb: V3 = b === blobA ? CA : [0, 0, 0];
        const m = mergeOnSphere(a, b, { centerA: ca, centerB: cb });
        expect(m.perturbations, name).toBeGreaterThan(0);
        expectCommonTopology(a, b, m.a, m.b);
        expect(flippedSeenFrom(m.a, ca), name).toBe(0);
      }
    });
  });

  describe('sphericalCorrespondence', () => {
    it("returns mergeOnSphere's two meshes, which interpolate vertex by vertex", () => {
      const [a, b] = sphericalCorrespondence(blobA, blobB, { centerA: CA, centerB: CB });
      const m = mergeOnSphere(blobA, blobB, { centerA: CA, centerB: CB });
      expect(Array.from(a.positions)).toEqual(Array.from(m.a.positions));
      expect(Array.from(b.positions)).toEqual(Array.from(m.b.positions));
      const half = interpolateVertices(a.positions, b.positions, 0.5, new Float64Array(a.positions.length));
      for (let i = 0; i < half.length; i++) expect(half[i]).toBeCloseTo((a.positions[i]! + b.positions[i]!) / 2, 14);
    });

    it('refuses a mesh not star-shaped from its center, naming the center and how many triangles turn over', () => {
      const e = expectInvalidInput(() => sphericalCorrespondence(torus(2, 0.5, 12, 8), blobB, { centerA: [0, 0, 0], centerB: CB }), 'centerA');
      expect(e.message).toMatch(/not star-shaped from \(0, 0, 0\): \d+ of 192 triangles are turned over/);
      // a center outside: every triangle seen, but the sphere is not covered once
      expectInvalidInput(() => sphericalCorrespondence(blobA, cube(1, [5, 0, 0]), { centerA: CA, centerB: [5, 0, 2] }), 'centerB');
    });

    it('refuses an open mesh, sphere positions that do not embed it, and a mesh given both or neither map', () => {
      const open: TriangleMesh = { positions: blobA.positions, indices: blobA.indices.slice(3) };
      expect(expectInvalidInput(() => sphericalCorrespondence(open, blobB, { centerA: CA, centerB: CB }), 'a').message).toMatch(/not closed/);
      const squashed = new Float64Array(blobA.positions.length).fill(1);
      expectInvalidInput(() => sphericalCorrespondence(blobA, blobB, { sphereA: squashed, centerB: CB }), 'sphereA');
      expectInvalidInput(() => sphericalCorrespondence(blobA, blobB, { centerA: CA, sphereA: squashed, centerB: CB }), 'centerA');
      expectInvalidInput(() => sphericalCorrespondence(blobA, blobB, { centerA: CA }), 'centerB');
      expectInvalidInput(() => sphericalCorrespondence(blobA, blobB, { centerA: [0, Number.NaN, 0], centerB: CB }), 'centerA');
    });
  });
});
