import { describe, expect, it } from 'vitest';
import {
  applyStack, bindToPolyline, createGrid2D, createWarp, deformByGrid2D, deformByPolyline, grid2DDeformer, polylineDeformer,
  warpDeformer, type Deformer,
} from '../../../src/engine/index';
import { expectVecClose } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { gridMesh, strip } from './meshes';

/** x, y of 3D positions (3 numbers a vertex) as 2D points. */
function xyOf(p: Float64Array): Float64Array {
  const out = new Float64Array((p.length / 3) * 2);
  for (let v = 0; v < p.length / 3; v++) { out[2 * v] = p[3 * v]!; out[2 * v + 1] = p[3 * v + 1]!; }
  return out;
}

describe('deform/deformer', () => {
  describe('grid2DDeformer', () => {
    it('moves x and y as deformByGrid2D does and keeps z; reads the moved grid when it applies', () => {
      const g = createGrid2D({ origin: [0, 0], size: [3, 3], divisions: [3, 3] });
      const moved = g.restPoints.slice();
      const d = grid2DDeformer(g, moved);
      const p = Float64Array.of(0.5, 0.5, 7, 2.25, 1.5, -3, 9, 9, 1);
      expect(Array.from(d.apply(p, new Float64Array(9)))).toEqual(Array.from(p).map((v, k) => (k % 3 === 2 ? v : expect.closeTo(v, 14))));
      moved[2 * 5] += 0.5;                                  // grid point (1, 1) to the right, after the deformer was made
      const out = d.apply(p, new Float64Array(9));
      const flat = deformByGrid2D(g, moved, xyOf(p), new Float64Array(6));
      for (let v = 0; v < 3; v++) {
        expect([out[3 * v], out[3 * v + 1]]).toEqual([flat[2 * v], flat[2 * v + 1]]);
        expect(out[3 * v + 2]).toBe(p[3 * v + 2]);
      }
      expect(out[0]).toBe(0.5 + 0.125);                      // (0.5, 0.5) is the middle of cell (0, 0): 1/4 of the move
    });
  });

  describe('polylineDeformer', () => {
    it('binds x, y to the rest polyline, re-places them on the moved one and keeps z', () => {
      const rest = Float64Array.of(0, 0, 2, 0, 4, 0), moved = Float64Array.of(0, 0, 2, 0, 2, 2);
      const d = polylineDeformer(rest, moved);
      const p = Float64Array.of(3, 0.5, 10, 1, -0.5, -20);   // (x, y, z) twice
      const out = d.apply(p, new Float64Array(6));
      const expected = deformByPolyline(bindToPolyline(rest, xyOf(p)), moved, new Float64Array(4));
      expect([out[0], out[1], out[3], out[4]]).toEqual(Array.from(expected));
      expect([out[2], out[5]]).toEqual([10, -20]);
      // (3, 0.5) is the chapter's bend inside the turn: (1.5, 1.25) (tests/engine/deform/polyline.test.ts)
      expectVecClose([out[0]!, out[1]!], [1.5, 1.25], 1e-15, 'the bend');
    });

    it('refuses rest and moved polylines that do not match or are degenerate', () => {
      expectInvalidInput(() => polylineDeformer(Float64Array.of(0, 0, 1, 0), Float64Array.of(0, 0, 1, 0, 2, 0)), 'moved');
      expectInvalidInput(() => polylineDeformer(Float64Array.of(0, 0, 0, 0), Float64Array.of(0, 0, 1, 0)), 'rest');
      const moved = Float64Array.of(0, 0, 1, 0);
      const d = polylineDeformer(Float64Array.of(0, 0, 1, 0), moved);
      moved[2] = 0;                                          // collapsed after the deformer was made
      expectInvalidInput(() => d.apply(new Float64Array(3), new Float64Array(3)), 'moved');
    });
  });

  describe('warpDeformer', () => {
    it('adds the warp to the positions it is given', () => {
      const m = strip(6), warp = createWarp(m, [0], { edges: 1, power: 0 });
      const displacement = [0, 0, 2];
      const d = warpDeformer(warp, displacement);
      const p = new Float64Array(18).fill(1);
      // S(0) = 1, S(1) = 1/2 for vertices 1 and 2, 0 beyond
      expect(Array.from(d.apply(p, new Float64Array(18))).filter((_, k) => k % 3 === 2)).toEqual([3, 2, 2, 1, 1, 1]);
      displacement[2] = 4;
      expect(d.apply(p, new Float64Array(18))[2]).toBe(5);
    });
  });

  describe('applyStack', () => {
    it('runs the deformers in order, each on what the one before left', () => {
      const double: Deformer = { apply: (p, out) => { for (let k = 0; k < p.length; k++) out[k] = 2 * p[k]!; return out; } };
      const plusOne: Deformer = { apply: (p, out) => { for (let k = 0; k < p.length; k++) out[k] = p[k]! + 1; return out; } };
      const p = Float64Array.of(1, 2, 3);
      expect(Array.from(applyStack([double, plusOne], p, new Float64Array(3)))).toEqual([3, 5, 7]);     // 2p + 1
      expect(Array.from(applyStack([plusOne, double], p, new Float64Array(3)))).toEqual([4, 6, 8]);     // 2(p + 1)
      expect(Array.from(p)).toEqual([1, 2, 3]);
      expect(Array.from(applyStack([], p, new Float64Array(3)))).toEqual([1, 2, 3]);
      expect(applyStack([double], p, p)).toBe(p);
      expect(Array.from(p)).toEqual([2, 4, 6]);
    });

    it('composes the real deformers: a grid, then a warp on the result', () => {
      const m = gridMesh(2, 2), g = createGrid2D({ origin: [0, 0], size: [2, 2], divisions: [1, 1] });
      const moved = Float64Array.of(0, 0, 4, 0, 0, 2, 4, 2);                   // stretched twice as wide
      const warp = createWarp(m, [4], { edges: 0, power: 0 });                // the middle vertex only
      const out = applyStack([grid2DDeformer(g, moved), warpDeformer(warp, [0, 0, 1])], m.positions, new Float64Array(27));
      expectVecClose(out.subarray(12, 15), [2, 1, 1], 1e-15, 'the middle vertex: x doubled, then lifted');
      expectVecClose(out.subarray(24, 27), [4, 2, 0], 1e-15, 'the far corner');
    });

    it('refuses a list that is not of deformers, and positions or out of the wrong shape', () => {
      const p = new Float64Array(3);
      expectInvalidInput(() => applyStack([{} as Deformer], p, new Float64Array(3)), 'deformers[0]');
      expectInvalidInput(() => applyStack(null as unknown as Deformer[], p, new Float64Array(3)), 'deformers');
      expectInvalidInput(() => applyStack([], Float64Array.of(0, NaN, 0), new Float64Array(3)), 'positions');
      expectInvalidInput(() => applyStack([], p, new Float64Array(6)), 'out');
    });
  });
});
