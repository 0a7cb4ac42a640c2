import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mergeOnSphere, sphericalCorrespondence, sphericalEmbedding, type TriangleMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { expectCommonTopology, flippedSeenFrom } from './correspondence';
import { cube, mug, octahedron, radialMesh, torus } from './meshes';

/** The total signed spherical area of the triangles (Van Oosterom-Strackee, written out here), over 4 pi: 1 when covered once. */
function coverage(s: Float64Array, indices: Uint32Array): number {
  let area = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => [s[3 * indices[t + k]!]!, s[3 * indices[t + k]! + 1]!, s[3 * indices[t + k]! + 2]!]) as [number[], number[], number[]];
    const det = a[0]! * (b[1]! * c[2]! - b[2]! * c[1]!) - a[1]! * (b[0]! * c[2]! - b[2]! * c[0]!) + a[2]! * (b[0]! * c[1]! - b[1]! * c[0]!);
    const d = (u: number[], v: number[]) => u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
    area += 2 * Math.atan2(det, 1 + d(a, b) + d(b, c) + d(c, a));
  }
  return area / (4 * Math.PI);
}

/** The mesh with its vertices moved to the given sphere positions (to check the embedding with the shared helpers). */
const onSphere = (mesh: TriangleMesh, s: Float64Array): TriangleMesh => ({ positions: s, indices: mesh.indices });

const cup = mug(16, 3);

describe('shape/sphereEmbed', () => {
  describe('sphericalEmbedding', () => {
    it('embeds a mug (genus 0, not star-shaped) on the sphere: unit positions, no triangle turned over, the sphere covered once', () => {
      // the mug is not star-shaped: central projection from a point of its wall turns triangles over
      expectInvalidInput(() => sphericalCorrespondence(cup, cube(1), { centerA: [0.875, 0, 1], centerB: [0, 0, 0] }), 'centerA');
      const s = sphericalEmbedding(cup);
      expect(s.length).toBe(cup.positions.length);
      for (let v = 0; v < s.length / 3; v++) expect(Math.abs(Math.hypot(s[3 * v]!, s[3 * v + 1]!, s[3 * v + 2]!) - 1)).toBeLessThan(1e-14);
      expect(flippedSeenFrom(onSphere(cup, s), [0, 0, 0])).toBe(0);
      expect(Math.abs(coverage(s, cup.indices) - 1)).toBeLessThan(1e-9);
    });

    it("re-centers against the collapse: the vertices' mean ends near the center, and the triangles' spherical areas stay within a factor of 100", () => {
      const s = sphericalEmbedding(cup);
      let x = 0, y = 0, z = 0;
      for (let i = 0; i < s.length; i += 3) { x += s[i]!; y += s[i + 1]!; z += s[i + 2]!; }
      expect(Math.hypot(x, y, z) / (s.length / 3)).toBeLessThan(0.01);
      // with no relaxation Tutte's start crowds all but one vertex's star into the southern hemisphere
      const start = sphericalEmbedding(cup, { iterations: 0 });
      let sz = 0;
      for (let i = 2; i < start.length; i += 3) sz += start[i]!;
      expect(sz / (start.length / 3)).toBeLessThan(-0.5);
      const areas = (p: Float64Array) => Array.from({ length: cup.indices.length / 3 }, (_, t) => coverage(p, cup.indices.subarray(3 * t, 3 * t + 3)));
      const relaxed = areas(s);
      expect(Math.max(...relaxed) / Math.min(...relaxed)).toBeLessThan(100);
      const crowded = areas(start);
      expect(Math.max(...crowded) / Math.min(...crowded)).toBeGreaterThan(1000);
    });

    it('does not collapse low-valence meshes: an octahedron and a cube relaxed from an off-center start keep their vertices apart', () => {
      const closest = (p: Float64Array) => {
        let d = Infinity;
        for (let i = 0; i < p.length; i += 3) for (let j = i + 3; j < p.length; j += 3) d = Math.min(d, Math.hypot(p[i]! - p[j]!, p[i + 1]! - p[j + 1]!, p[i + 2]! - p[j + 2]!));
        return d;
      };
      for (const [m, spacing] of [[octahedron(1), Math.SQRT2], [cube(1), 2 / Math.sqrt(3)]] as const) {
        // the central projection from (0.3, 0.2, 0.1): an embedding, crowded toward one side
        const start = new Float64Array(m.positions.length);
        for (let v = 0; v < start.length / 3; v++) {
          const x = m.positions[3 * v]! - 0.3, y = m.positions[3 * v + 1]! - 0.2, z = m.positions[3 * v + 2]! - 0.1, l = Math.hypot(x, y, z);
          start[3 * v] = x / l; start[3 * v + 1] = y / l; start[3 * v + 2] = z / l;
        }
        const s = sphericalEmbedding(m, { start });
        // the regular solid's spacing, nearly: a relaxation that drifted to one point ended 1e-6 apart
        expect(closest(s)).toBeGreaterThan(0.8 * spacing);
        expect(flippedSeenFrom(onSphere(m, s), [0, 0, 0])).toBe(0);
      }
    });

    it('feeds the sphere merge in place of central projection: a mug and a sphere, and two mugs, get one topology', () => {
      const ball = radialMesh(() => 1.2, 6, 10, [0, 0, 1]);
      const m = mergeOnSphere(cup, ball, { sphereA: sphericalEmbedding(cup), centerB: [0, 0, 1] });
      expectCommonTopology(cup, ball, m.a, m.b);
      const tall = mug(12, 4, { R: 0.8, H: 3, w: 0.1, b: 0.5 });
      const [a, b] = sphericalCorrespondence(cup, tall, { sphereA: sphericalEmbedding(cup), sphereB: sphericalEmbedding(tall) });
      expectCommonTopology(cup, tall, a, b);
    });

    it('seeded: mugs of random proportions and resolutions (4 to 20 around) embed with no triangle turned over', () => {
      fc.assert(fc.property(
        fc.integer({ min: 4, max: 20 }), fc.integer({ min: 1, max: 4 }),
        fc.double({ min: 0.3, max: 2, noNaN: true }), fc.double({ min: 0.5, max: 4, noNaN: true }), fc.double({ min: 0.05, max: 0.9, noNaN: true }),
        (n, steps, R, H, wall) => {
          const m = mug(n, steps, { R, H, w: wall * R, b: wall * H * 0.5 });
          const s = sphericalEmbedding(m, { iterations: 30 });
          expect(flippedSeenFrom(onSphere(m, s), [0, 0, 0])).toBe(0);
          expect(Math.abs(coverage(s, m.indices) - 1)).toBeLessThan(1e-9);
        }), seeded(20));
    });

    it('refuses, naming how many triangles stay turned over, when a start it is given does not relax into an embedding', () => {
      // the Gauss map from the mug's axis: the inside wall faces the center, so its triangles are turned over
      const gauss = new Float64Array(cup.positions.length);
      for (let v = 0; v < gauss.length / 3; v++) {
        const x = cup.positions[3 * v]!, y = cup.positions[3 * v + 1]!, z = cup.positions[3 * v + 2]! - 1.2, l = Math.hypot(x, y, z);
        gauss[3 * v] = x / l; gauss[3 * v + 1] = y / l; gauss[3 * v + 2] = z / l;
      }
      const flipped = flippedSeenFrom(onSphere(cup, gauss), [0, 0, 0]);
      expect(flipped).toBeGreaterThan(50);
      const e = expectInvalidInput(() => sphericalEmbedding(cup, { start: gauss, iterations: 0 }), 'mesh');
      expect(e.message).toContain(`ends with ${flipped} of ${cup.indices.length / 3} triangles turned over and 0 too thin`);
      expect(e.details.flipped).toBe(flipped);
    });

    it('refuses, in words, a long part too few edges around: a mug 3 around and 19 rings along its profile crowds past 1e-12', () => {
      const e = expectInvalidInput(() => sphericalEmbedding(mug(3, 4, { R: 0.3, H: 0.5, w: 0.015, b: 0.0125 })), 'mesh');
      expect(e.message).toMatch(/ends with \d+ of 114 triangles turned over and [1-9]\d* too thin to tell/);
    });

    it('refuses a mesh that is not genus 0 (naming its genus), not closed, or given bad options', () => {
      expect(expectInvalidInput(() => sphericalEmbedding(torus(2, 0.5, 12, 8)), 'mesh').message).toMatch(/genus 1/);
      expectInvalidInput(() => sphericalEmbedding({ positions: cup.positions, indices: cup.indices.slice(3) }), 'mesh');
      expectInvalidInput(() => sphericalEmbedding(cup, { iterations: -1 }), 'iterations');
      expectInvalidInput(() => sphericalEmbedding(cup, { start: new Float64Array(3) }), 'start');
    });
  });
});
