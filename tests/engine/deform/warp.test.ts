import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { attenuation, createWarp, edgeDistances, warpVertices, type TriangleMesh } from '../../../src/engine/index';
import { expectVecClose, maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { gridMesh, mesh, randomMesh, strip } from './meshes';

/** Fewest edges between every pair of vertices by Floyd-Warshall on the mesh's edges (the brute force). */
function floyd(m: TriangleMesh): number[][] {
  const n = m.positions.length / 3;
  const d = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 0 : Infinity)));
  for (let t = 0; t < m.indices.length; t += 3) {
    const tri = [m.indices[t]!, m.indices[t + 1]!, m.indices[t + 2]!];
    for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) if (a !== b) d[tri[a]!]![tri[b]!] = Math.min(d[tri[a]!]![tri[b]!]!, 1);
  }
  for (let k = 0; k < n; k++) for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    const via = d[i]![k]! + d[k]![j]!;
    if (via < d[i]![j]!) d[i]![j] = via;
  }
  return d;
}

describe('deform/warp', () => {
  describe('attenuation', () => {
    it("is the chapter's power functions, in closed form", () => {
      // k >= 0: S(i) = 1 - (i / (n + 1))^(k + 1)
      expect(attenuation(0, 3, 0)).toBe(1);
      expect(attenuation(1, 3, 0)).toBe(0.75);          // 1 - 1/4
      expect(attenuation(3, 3, 0)).toBe(0.25);          // 1 - 3/4: linear, k = 0
      expect(attenuation(2, 3, 1)).toBe(0.75);          // 1 - (2/4)^2
      expect(attenuation(1, 1, 2)).toBe(0.875);         // 1 - (1/2)^3
      // k < 0: S(i) = (1 - i / (n + 1))^(-k + 1)
      expect(attenuation(2, 3, -1)).toBe(0.25);         // (1 - 2/4)^2
      expect(attenuation(1, 1, -2)).toBe(0.125);        // (1 - 1/2)^3
      expect(attenuation(0, 5, -3)).toBe(1);
      // beyond n: 0
      expect(attenuation(4, 3, 0)).toBe(0);
      expect(attenuation(100, 3, -2)).toBe(0);
      expect(attenuation(1, 0, 0)).toBe(0);
      expect(attenuation(0, 0, 0)).toBe(1);
    });

    it('falls from 1 at the seed to 0 one edge past n, rigid above k = 0 and elastic below (seeded)', () => {
      fc.assert(fc.property(fc.integer({ min: 0, max: 40 }), fc.double({ min: -6, max: 6, noNaN: true }), (n, k) => {
        let previous = Infinity;
        for (let i = 0; i <= n + 1; i++) {
          const s = attenuation(i, n, k);
          expect(s).toBeLessThanOrEqual(previous);
          if (i <= n) expect(s).toBeGreaterThan(0);
          expect(s).toBeLessThanOrEqual(1);
          previous = s;
          // against the linear k = 0 falloff: above it for k > 0, below for k < 0
          const linear = 1 - i / (n + 1);
          if (i > 0 && i <= n) {
            if (k > 0) expect(s).toBeGreaterThanOrEqual(linear);
            if (k < 0) expect(s).toBeLessThanOrEqual(linear);
          }
        }
        expect(attenuation(n + 1, n, k)).toBe(0);
      }), seeded());
    });

    it('refuses i and n that are not whole numbers >= 0 and a k that is not finite', () => {
      expectInvalidInput(() => attenuation(-1, 3, 0), 'i');
      expectInvalidInput(() => attenuation(1.5, 3, 0), 'i');
      expectInvalidInput(() => attenuation(1, NaN, 0), 'n');
      expectInvalidInput(() => attenuation(1, -2, 0), 'n');
      expectInvalidInput(() => attenuation(1, 3, Infinity), 'k');
    });
  });

  describe('edgeDistances', () => {
    it('counts the fewest edges from the nearest seed: ceil(j / 2) along a strip, -1 beyond maxEdges', () => {
      // strip triangles (j, j+1, j+2): edges (j, j+1) and (j, j+2)
      expect(Array.from(edgeDistances(strip(9), [0], 10))).toEqual([0, 1, 1, 2, 2, 3, 3, 4, 4]);
      expect(Array.from(edgeDistances(strip(9), [0], 2))).toEqual([0, 1, 1, 2, 2, -1, -1, -1, -1]);
      expect(Array.from(edgeDistances(strip(9), [0], 0))).toEqual([0, -1, -1, -1, -1, -1, -1, -1, -1]);
      // two seeds: the nearer counts; a repeated seed is one seed
      expect(Array.from(edgeDistances(strip(9), [0, 8, 8], 10))).toEqual([0, 1, 1, 2, 2, 2, 1, 1, 0]);
    });

    it('gives -1 to vertices not joined to a seed', () => {
      // two separate triangles and a vertex in none
      const m = mesh(new Array(21).fill(0), [0, 1, 2, 3, 4, 5]);
      expect(Array.from(edgeDistances(m, [4], 5))).toEqual([-1, -1, -1, 1, 0, 1, -1]);
    });

    it('matches Floyd-Warshall on random meshes, cut at maxEdges (seeded)', () => {
      const arbitrary = randomMesh(14).chain((m) => {
        const n = m.positions.length / 3;
        return fc.record({
          m: fc.constant(m),
          seeds: fc.uniqueArray(fc.integer({ min: 0, max: n - 1 }), { minLength: 1, maxLength: 3 }),
          maxEdges: fc.integer({ min: 0, max: n }),
        });
      });
      fc.assert(fc.property(arbitrary, ({ m, seeds, maxEdges }) => {
        const all = floyd(m);
        const expected = all.map((_, v) => {
          const d = Math.min(...seeds.map((s) => all[s]![v]!));
          return d <= maxEdges ? d : -1;
        });
        expect(Array.from(edgeDistances(m, seeds, maxEdges))).toEqual(expected);
      }), seeded());
    });

    it('sees a new topology in a new index array (the adjacency is kept per index array)', () => {
      const m = strip(6);
      expect(Array.from(edgeDistances(m, [0], 9))).toEqual([0, 1, 1, 2, 2, 3]);
      // moving positions changes nothing; a new index array with one more triangle does
      m.positions[3] = 100;
      expect(Array.from(edgeDistances(m, [0], 9))).toEqual([0, 1, 1, 2, 2, 3]);
      const joined = { positions: m.positions, indices: Uint32Array.from([...m.indices, 0, 4, 5]) };
      expect(Array.from(edgeDistances(joined, [0], 9))).toEqual([0, 1, 1, 2, 1, 1]);
    });

    it('refuses a bad mesh, seeds or maxEdges', () => {
      const m = strip(5);
      expectInvalidInput(() => edgeDistances(m, [], 2), 'seeds');
      expectInvalidInput(() => edgeDistances(m, [0, 5], 2), 'seeds[1]');
      expectInvalidInput(() => edgeDistances(m, [0.5], 2), 'seeds[0]');
      expectInvalidInput(() => edgeDistances(m, [0], -1), 'maxEdges');
      expectInvalidInput(() => edgeDistances(m, [0], 1.5), 'maxEdges');
      expectInvalidInput(() => edgeDistances(mesh([0, 0, 0, 1, 0, 0], [0, 1, 2]), [0], 1), 'mesh.indices');
    });
  });

  describe('warpVertices', () => {
    it('moves each vertex by S(i) d: the seed by d, vertices past n not at all', () => {
      // strip(8), seed 0, n = 2, k = 0: distances 0,1,1,2,2,3,3,4 -> S = 1, 2/3, 2/3, 1/3, 1/3, 0, 0, 0
      const m = strip(8);
      const out = warpVertices(m, [0], [3, 0, -6], { edges: 2, power: 0 }, new Float64Array(24));
      const S = [1, 2 / 3, 2 / 3, 1 / 3, 1 / 3, 0, 0, 0];
      for (let v = 0; v < 8; v++) {
        const p = m.positions.subarray(3 * v, 3 * v + 3);
        expectVecClose(out.subarray(3 * v, 3 * v + 3), [p[0]! + 3 * S[v]!, p[1]!, p[2]! - 6 * S[v]!], 1e-15, `vertex ${v}`);
      }
      for (let v = 5; v < 8; v++) expect(Array.from(out.subarray(3 * v, 3 * v + 3))).toEqual(Array.from(m.positions.subarray(3 * v, 3 * v + 3)));
    });

    it('is p + attenuation(distance) d at every vertex of random meshes, and the identity for d = 0 (seeded)', () => {
      const arbitrary = randomMesh(14).chain((m) => fc.record({
        m: fc.constant(m),
        seed: fc.integer({ min: 0, max: m.positions.length / 3 - 1 }),
        edges: fc.integer({ min: 0, max: 5 }),
        power: fc.integer({ min: -3, max: 3 }),
        d: fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })),
      }));
      fc.assert(fc.property(arbitrary, ({ m, seed, edges, power, d }) => {
        const out = warpVertices(m, [seed], d, { edges, power }, new Float64Array(m.positions.length));
        const dist = edgeDistances(m, [seed], edges);
        for (let v = 0; v < dist.length; v++) {
          const s = dist[v]! < 0 ? 0 : attenuation(dist[v]!, edges, power);
          // exactly p + S d (a vertex that does not move keeps p, so -0 and 0 count as one)
          for (let c = 0; c < 3; c++) expect(Math.abs(out[3 * v + c]! - (m.positions[3 * v + c]! + s * d[c]!))).toBe(0);
        }
        expect(maxDifference(warpVertices(m, [seed], [0, 0, 0], { edges, power }, new Float64Array(m.positions.length)), m.positions)).toBe(0);
      }), seeded(100));
    });

    it('picks up new seeds, edges and power between calls (it keeps its distances only while they repeat)', () => {
      const m = strip(6);
      const out = new Float64Array(18);
      const seeds = [0];
      warpVertices(m, seeds, [1, 0, 0], { edges: 1, power: 0 }, out);
      expect(out[3 * 2]! - m.positions[3 * 2]!).toBe(0.5);               // S(1) = 1 - 1/2
      warpVertices(m, seeds, [1, 0, 0], { edges: 1, power: 1 }, out);
      expect(out[3 * 2]! - m.positions[3 * 2]!).toBe(0.75);              // 1 - (1/2)^2
      warpVertices(m, seeds, [1, 0, 0], { edges: 3, power: 1 }, out);
      expect(out[3 * 2]! - m.positions[3 * 2]!).toBe(1 - (1 / 4) ** 2);
      seeds[0] = 5;                                                       // the same array, changed in place
      warpVertices(m, seeds, [1, 0, 0], { edges: 3, power: 1 }, out);
      expect(out[0]! - m.positions[0]!).toBe(0.4375);                    // vertex 0 is 3 edges from 5: S(3) = 1 - (3/4)^2
      expect(out[3 * 5]! - m.positions[3 * 5]!).toBe(1);
      expect(out[3 * 4]! - m.positions[3 * 4]!).toBe(0.9375);            // 4 is 1 edge from 5: 1 - (1/4)^2
    });

    it('may write over the mesh positions (out === mesh.positions)', () => {
      const a = strip(7), b = strip(7);
      const separate = warpVertices(a, [3], [0, 2, 1], { edges: 2, power: -1 }, new Float64Array(21));
      const inPlace = warpVertices(b, [3], [0, 2, 1], { edges: 2, power: -1 }, b.positions);
      expect(inPlace).toBe(b.positions);
      expect(Array.from(inPlace)).toEqual(Array.from(separate));
    });

    it('refuses a bad displacement, options or out', () => {
      const m = strip(5), out = new Float64Array(15);
      expectInvalidInput(() => warpVertices(m, [0], [0, NaN, 0], { edges: 1, power: 0 }, out), 'displacement');
      expectInvalidInput(() => warpVertices(m, [0], [0, 0], { edges: 1, power: 0 }, out), 'displacement');
      expectInvalidInput(() => warpVertices(m, [0], [0, 0, 0], { edges: -1, power: 0 }, out), 'options.edges');
      expectInvalidInput(() => warpVertices(m, [0], [0, 0, 0], { edges: 1, power: NaN }, out), 'options.power');
      expectInvalidInput(() => warpVertices(m, [0], [0, 0, 0], { edges: 1, power: 0 }, new Float64Array(12)), 'out');
      expectInvalidInput(() => warpVertices(m, [7], [0, 0, 0], { edges: 1, power: 0 }, out), 'seeds[0]');
      expectInvalidInput(() => warpVertices(mesh([0, 0, 0, 1, 0, 0], [0, 1, 2]), [0], [0, 0, 0], { edges: 1, power: 0 }, new Float64Array(6)), 'mesh.indices');
      // a second call (indices known) still checks the positions
      warpVertices(m, [0], [0, 0, 1], { edges: 1, power: 0 }, out);
      m.positions[4] = NaN;
      expectInvalidInput(() => warpVertices(m, [0], [0, 0, 1], { edges: 1, power: 0 }, out), 'mesh.positions');
    });
  });

  describe('createWarp', () => {
    it('re-evaluates for any displacement from the rest shape it copied, as warpVertices does', () => {
      const m = gridMesh(6, 5);
      const warp = createWarp(m, [8, 20], { edges: 3, power: 1 });
      const rest = m.positions.slice();
      expect(Array.from(warp.distances)).toEqual(Array.from(edgeDistances(m, [8, 20], 3)));
      for (const d of [[1, 2, 3], [0, -0.5, 4], [0, 0, 0]]) {
        const out = warp.apply(d, new Float64Array(m.positions.length));
        expect(Array.from(out)).toEqual(Array.from(warpVertices({ positions: rest, indices: m.indices }, [8, 20], d, { edges: 3, power: 1 }, new Float64Array(rest.length))));
      }
      // moving the mesh afterwards does not move the warp's rest shape; applyTo takes positions as given
      m.positions.fill(0);
      expect(Array.from(warp.apply([0, 0, 0], new Float64Array(rest.length)))).toEqual(Array.from(rest));
      const moved = warp.applyTo(m.positions, [0, 0, 1], new Float64Array(rest.length));
      for (let v = 0; v < warp.vertexCount; v++) expect(moved[3 * v + 2]).toBe(warp.weights[v]);
    });

    it('is p + S(i) d whether few vertices move (a list of them) or most do (one dense pass), in place too', () => {
      for (const [m, seeds, edges] of [[gridMesh(20, 20), [220], 2], [gridMesh(20, 20), [220, 0], 30], [strip(40), [39], 3]] as const) {
        const warp = createWarp(m, seeds, { edges, power: -1 });
        const moved = warp.weights.filter((w) => w !== 0).length;
        const d = [0.5, -1, 2];
        const out = warp.apply(d, new Float64Array(m.positions.length));
        for (let v = 0; v < warp.vertexCount; v++) {
          for (let c = 0; c < 3; c++) expect(Math.abs(out[3 * v + c]! - (m.positions[3 * v + c]! + warp.weights[v]! * d[c]!))).toBe(0);
        }
        const inPlace = m.positions.slice();
        expect(Array.from(warp.applyTo(inPlace, d, inPlace))).toEqual(Array.from(out));
        // the three cases: 1 + 6 + 12 = 19 of 441 within 2 edges of the triangulated grid (a list),
        // all 441 (dense), 7 of 40 along the strip (a list)
        expect(moved).toBe(edges === 2 ? 19 : edges === 30 ? 441 : 7);
      }
    });

    it('has weights S(i) and 0 where the distance is -1', () => {
      const warp = createWarp(strip(8), [0], { edges: 2, power: 0 });
      // S(i) = 1 - i/3 for k = 0, n = 2
      expect(Array.from(warp.weights)).toEqual([1, 1 - 1 / 3, 1 - 1 / 3, 1 - 2 / 3, 1 - 2 / 3, 0, 0, 0]);
    });

    it('refuses out or positions of another length', () => {
      const warp = createWarp(strip(5), [0], { edges: 1, power: 0 });
      expectInvalidInput(() => warp.apply([0, 0, 0], new Float64Array(3)), 'out');
      expectInvalidInput(() => warp.applyTo(new Float64Array(12), [0, 0, 0], new Float64Array(12)), 'positions');
      expectInvalidInput(() => createWarp(strip(5), [0], { edges: 1.5, power: 0 }), 'options.edges');
    });
  });
});
