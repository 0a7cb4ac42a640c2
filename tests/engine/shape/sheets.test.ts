import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  interpolateVertices, matchBoundaryCounts, mergeBySheets, mergeOnSphere, sheetsCorrespondence, sphericalEmbedding, type TriangleMesh,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { expectCommonTopology } from './correspondence';
import { cube, cubeSphere, mug, octahedron, radialMesh, rotated, torus } from './meshes';

const ball = radialMesh(() => 1, 5, 8);
const lump = rotated(radialMesh((x, y, z) => 1.5 + 0.3 * x * y + 0.2 * z, 7, 11), [0.3, 0.8, -0.5], 0.7);
const vertices = (m: TriangleMesh) => m.positions.length / 3;

describe('shape/sheets', () => {
  describe('matchBoundaryCounts', () => {
    it('fills the fewer at the middle of its largest gap, the first of equal gaps, one point at a time', () => {
      // gaps of [0, 0.5]: 0.5 and 0.5 (to 1): the first gets 0.25; then 0.5 -> 1 is the largest: 0.75
      const [a, b] = matchBoundaryCounts([0, 0.5], [0, 0.1, 0.2, 0.3]);
      expect(Array.from(a)).toEqual([0, 0.25, 0.5, 0.75]);
      expect(Array.from(b)).toEqual([0, 0.1, 0.2, 0.3]);
      // in argument order when the second has fewer; [0] has one gap, all of it
      const [c, d] = matchBoundaryCounts([0, 0.1, 0.2], [0]);
      expect(Array.from(c)).toEqual([0, 0.1, 0.2]);
      expect(Array.from(d)).toEqual([0, 0.25, 0.5]);
      // the gap after the last point runs to 1: [0, 0.2] has 0.2 and 0.8, so 0.6, then 0.4 (0.2 -> 0.6 is a rounding larger than 0.6 -> 1)
      const [e] = matchBoundaryCounts([0, 0.2], [0, 0.1, 0.2, 0.3]);
      [0, 0.2, 0.4, 0.6].forEach((d, i) => expect(e[i]).toBeCloseTo(d, 15));
    });

    it('returns new arrays and leaves equal counts as they are', () => {
      const a = [0, 0.3], b = new Float64Array([0, 0.9]);
      const [x, y] = matchBoundaryCounts(a, b);
      expect(Array.from(x)).toEqual(a);
      expect(y).not.toBe(b);
      expect(Array.from(y)).toEqual([0, 0.9]);
    });

    it('seeded: both end with the larger count, the larger unchanged, the smaller a superset, increasing, in [0, 1)', () => {
      const distances = fc.uniqueArray(fc.double({ min: 0.001, max: 0.999, noNaN: true }), { maxLength: 12 }).map((d) => [0, ...d.sort((p, q) => p - q)]);
      fc.assert(fc.property(distances, distances, (a, b) => {
        const [x, y] = matchBoundaryCounts(a, b);
        const n = Math.max(a.length, b.length);
        expect(x.length).toBe(n);
        expect(y.length).toBe(n);
        for (const [out, original] of [[x, a], [y, b]] as const) {
          for (const d of original) expect(Array.from(out)).toContain(d);
          for (let i = 1; i < n; i++) expect(out[i]!).toBeGreaterThan(out[i - 1]!);
          expect(out[0]).toBe(0);
          expect(out[n - 1]!).toBeLessThan(1);
        }
        if (a.length >= b.length) expect(Array.from(x)).toEqual(a); else expect(Array.from(y)).toEqual(b);
      }), seeded(100));
    });

    it('refuses distances that do not start at 0, do not increase, or reach 1, naming the list', () => {
      expectInvalidInput(() => matchBoundaryCounts([0.1, 0.2], [0]), 'a');
      expectInvalidInput(() => matchBoundaryCounts([0], [0, 0.5, 0.5]), 'b');
      expectInvalidInput(() => matchBoundaryCounts([0, 1], [0]), 'a');
      expectInvalidInput(() => matchBoundaryCounts([], [0]), 'a');
    });
  });

  describe('mergeBySheets', () => {
    it('gives two meshes one topology: one index buffer, each vertex on its own surface, every original kept, the same area', () => {
      for (const [a, b] of [[ball, lump], [cube(1), radialMesh(() => 1, 6, 10)], [mug(16, 3), radialMesh(() => 1, 6, 10, [0, 0, 1])]] as const) {
        const m = mergeBySheets(a, b);
        expectCommonTopology(a, b, m.a, m.b);
        // A's vertices keep their numbers; the counts of added vertices are the merged count less each original's
        expect(Array.from(m.a.positions.subarray(0, a.positions.length))).toEqual(Array.from(a.positions));
        expect(m.addedToA).toBe(vertices(m.a) - vertices(a));
        expect(m.addedToB).toBe(vertices(m.a) - vertices(b));
        // the new ones proper: merged vertices at none of A's positions on A and none of B's on B (counted by position)
        const keysOf = (p: Float64Array) => new Set(Array.from({ length: p.length / 3 }, (_, i) => `${p[3 * i]},${p[3 * i + 1]},${p[3 * i + 2]}`));
        const ownA = keysOf(a.positions), ownB = keysOf(b.positions);
        let neither = 0;
        for (let i = 0; i < vertices(m.a); i++) {
          const at = (q: Float64Array) => `${q[3 * i]},${q[3 * i + 1]},${q[3 * i + 2]}`;
          if (!ownA.has(at(m.a.positions)) && !ownB.has(at(m.b.positions))) neither++;
        }
        expect(m.created).toBe(neither);
        expect(m.created).toBeGreaterThan(0);
        expect(m.created).toBeLessThanOrEqual(Math.min(m.addedToA, m.addedToB));
      }
    });

    it('adds far fewer vertices than the sphere merge (the chapter\'s reason for it)', () => {
      const a = radialMesh(() => 1, 20, 24), b = rotated(radialMesh((x, y, z) => 1.5 + 0.3 * x * y + 0.2 * z, 21, 23), [0.3, 0.8, -0.5], 0.7);
      const sheets = mergeBySheets(a, b), sphere = mergeOnSphere(a, b, { centerA: [0, 0, 0], centerB: [0, 0, 0] });
      expectCommonTopology(a, b, sheets.a, sheets.b);
      // 482 + 485 vertices: the sphere merge keeps both and adds every crossing (about 3600 here); sheets pair them up
      expect(vertices(sheets.a)).toBeLessThan(vertices(sphere.a) / 2);
      expect(sheets.addedToA).toBeLessThan((vertices(sphere.a) - vertices(a)) / 2);
      const mugSheets = mergeBySheets(mug(16, 3), ball), mugSphere = mergeOnSphere(mug(16, 3), ball, { sphereA: sphericalEmbedding(mug(16, 3)), centerB: [0, 0, 0] });
      expect(vertices(mugSheets.a)).toBeLessThan(vertices(mugSphere.a) / 2);
    });

    it('adds nothing to two meshes of one topology (a sphere and the same sphere scaled): the paths match', () => {
      const a = radialMesh(() => 1, 10, 12), b = radialMesh(() => 2, 10, 12);
      const m = mergeBySheets(a, b);
      expect(m.addedToA).toBe(0);
      expect(m.addedToB).toBe(0);
      expectCommonTopology(a, b, m.a, m.b);
    });

    it('keeps the front-back loop simple: a stretch never runs through a corner still to come (an octahedron turned so one would)', () => {
      // turned like this, the shortest path from the octahedron's topmost to its rightmost vertex runs through its bottommost
      const b = rotated(octahedron(1), [-0.9983960383744275, 0.3516289194162255, 0.3507552752851621], 2.058);
      const m = mergeBySheets(cube(1), b);
      expectCommonTopology(cube(1), b, m.a, m.b);
    });

    it('seeded: coarse solids, mugs and blobs turned at random keep the contract', () => {
      const solids = [cube(1), octahedron(1), cubeSphere(2, 1.2), mug(5, 1), mug(8, 2), radialMesh(() => 1, 3, 5)];
      fc.assert(fc.property(
        fc.constantFrom(...solids), fc.constantFrom(...solids),
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.1, max: 1, noNaN: true })),
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        (a, b0, axis, angle) => {
          const b = rotated(b0, axis, angle);
          const m = mergeBySheets(a, b);
          expectCommonTopology(a, b, m.a, m.b);
        }), seeded(40));
    });

    it('seeded: random blob pairs of random resolutions keep the contract', () => {
      fc.assert(fc.property(
        fc.integer({ min: 2, max: 7 }), fc.integer({ min: 3, max: 10 }), fc.integer({ min: 2, max: 7 }), fc.integer({ min: 3, max: 10 }),
        fc.double({ min: -0.3, max: 0.3, noNaN: true }), fc.double({ min: 0.1, max: 3, noNaN: true }),
        (ra, sa, rb, sb, wobble, angle) => {
          const a = radialMesh((x, _y, z) => 1 + wobble * x * z, ra, sa);
          const b = rotated(radialMesh((_x, y) => 2 - wobble * y, rb, sb), [0.2, 0.5, 0.8], angle);
          const m = mergeBySheets(a, b);
          expectCommonTopology(a, b, m.a, m.b);
        }), seeded(25));
    });
  });

  describe('sheetsCorrespondence', () => {
    it("returns mergeBySheets' two meshes, which interpolate vertex by vertex", () => {
      const [a, b] = sheetsCorrespondence(ball, lump);
      const m = mergeBySheets(ball, lump);
      expect(Array.from(a.positions)).toEqual(Array.from(m.a.positions));
      expect(Array.from(b.positions)).toEqual(Array.from(m.b.positions));
      const half = interpolateVertices(a.positions, b.positions, 0.5, new Float64Array(a.positions.length));
      expect(half.length).toBe(a.positions.length);
    });

    it('refuses a mesh that is not closed, oriented and genus 0, naming it', () => {
      expect(expectInvalidInput(() => sheetsCorrespondence(torus(2, 0.5, 12, 8), ball), 'a').message).toMatch(/genus 0/);
      expectInvalidInput(() => sheetsCorrespondence(ball, { positions: lump.positions, indices: lump.indices.slice(3) }), 'b');
    });
  });
});
