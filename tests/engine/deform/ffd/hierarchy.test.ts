import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createFfdHierarchy, createLattice, ffdDeformer, type Lattice } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';
import { extentOf, pointsAt, stuArb, vec3, type V3 } from './helpers';

/** A coarse parent over [-2, 2]^3 (skew), a finer child inside it, a grandchild inside the child. */
const parentOf = () => createLattice({ origin: [-2, -2, -2], axes: [[4, 0.3, 0], [0, 4, 0.2], [0.4, 0, 4]], divisions: [2, 2, 3] });
const childOf = () => createLattice({ origin: [-1, -0.8, -1], axes: [[1.8, 0, 0], [0.2, 1.6, 0], [0, 0, 2]], divisions: [4, 3, 5] });
const grandchildOf = () => createLattice({ origin: [-0.6, -0.5, -0.5], axes: [[0.8, 0, 0], [0, 0.8, 0], [0, 0.1, 0.9]], divisions: [3, 3, 3] });

const moves = (size: number) => fc.array(uniform(-size, size), { minLength: 3 * 144, maxLength: 3 * 144 });
const move = (lat: Lattice, values: number[]) => { for (let q = 0; q < lat.controlPoints.length; q++) lat.controlPoints[q] = lat.restPoints[q]! + values[q]!; };
/** Points all over the parent, many inside the child and grandchild. */
const positionsArb = fc.array(fc.tuple(uniform(-2.2, 2.2), uniform(-2.2, 2.2), uniform(-2.2, 2.2)), { minLength: 1, maxLength: 40 })
  .map((ps) => Float64Array.from(ps.flat()));
const composed = (lattices: Lattice[], p: Float64Array) => lattices.reduce((x, lat) => ffdDeformer(lat).apply(x, new Float64Array(x.length)), p);

describe('deform/ffd/hierarchy', () => {
  describe('createFfdHierarchy', () => {
    it('equals the composed maps: F_parent o F_child, and F_root o F_child o F_grandchild (seeded)', () => {
      fc.assert(fc.property(moves(0.5), moves(0.2), moves(0.1), positionsArb, (mp, mc, mg, p) => {
        const parent = parentOf(), child = childOf(), grandchild = grandchildOf();
        move(parent, mp); move(child, mc); move(grandchild, mg);
        const two = createFfdHierarchy({ lattice: parent, children: [{ lattice: child }] });
        expect(Array.from(two.apply(p, new Float64Array(p.length)))).toEqual(Array.from(composed([child, parent], p)));
        const three = createFfdHierarchy({ lattice: parent, children: [{ lattice: child, children: [{ lattice: grandchild }] }] });
        expect(Array.from(three.apply(p, new Float64Array(p.length)))).toEqual(Array.from(composed([grandchild, child, parent], p)));
      }), seeded(100));
    });

    it('keeps the child\'s edits well defined when the parent changes: they are untouched, and followed (seeded)', () => {
      fc.assert(fc.property(moves(0.5), moves(0.5), moves(0.2), positionsArb, (first, second, mc, p) => {
        const parent = parentOf(), child = childOf();
        move(child, mc);
        const edits = child.controlPoints.slice();
        const h = createFfdHierarchy({ lattice: parent, children: [{ lattice: child }] });
        move(parent, first);
        const a = h.apply(p, new Float64Array(p.length));
        move(parent, second);
        const b = h.apply(p, new Float64Array(p.length));
        expect(Array.from(child.controlPoints)).toEqual(Array.from(edits));
        expect(Array.from(b)).toEqual(Array.from(composed([child, parent], p)));
        // and undoing the parent's change gives the first shape back exactly
        move(parent, first);
        expect(Array.from(h.apply(p, new Float64Array(p.length)))).toEqual(Array.from(a));
      }), seeded(100));
    });

    it('draws the child through its parent: where the parent moves the child\'s control points; an affine parent move makes that exactly the child\'s sum (seeded)', () => {
      const affine = fc.tuple(fc.array(uniform(-0.4, 0.4), { minLength: 9, maxLength: 9 }), vec3(1));
      fc.assert(fc.property(affine, moves(0.2), fc.array(stuArb(), { minLength: 1, maxLength: 20 }), ([A, b], mc, stu) => {
        const parent = parentOf(), child = childOf();
        move(child, mc);
        // every parent point by x -> (I + A) x + b
        const map = (x: ArrayLike<number>, o: number): V3 => [0, 1, 2].map((r) =>
          x[o + r]! + A[3 * r]! * x[o]! + A[3 * r + 1]! * x[o + 1]! + A[3 * r + 2]! * x[o + 2]! + b[r]!) as V3;
        for (let q = 0; q < parent.restPoints.length; q += 3) parent.controlPoints.set(map(parent.restPoints, q), q);
        const h = createFfdHierarchy({ lattice: parent, children: [{ lattice: child }] });
        const shown = h.displayedControlPoints(child);
        const expectedShown = Array.from({ length: child.controlPoints.length / 3 }, (_, q) => map(child.controlPoints, 3 * q)).flat();
        expectVecClose(shown, expectedShown, 1e-12 * extentOf(shown), 'displayed child points');
        // the chapter's reading: the child's own Bernstein sum over the points the parent moved
        const p = pointsAt(child, stu);
        const carried = createLattice({ origin: child.origin, axes: child.axes as unknown as [V3, V3, V3], divisions: child.divisions as [number, number, number] });
        carried.controlPoints.set(shown);
        expectVecClose(h.apply(p, new Float64Array(p.length)), ffdDeformer(carried).apply(p, new Float64Array(p.length)), 1e-12 * extentOf(shown), 'hierarchy vs child over carried points');
      }), seeded(100));
    });

    it('moves a child point to where it is to be drawn: moveDisplayedPoint inverts the parents\' map (seeded)', () => {
      // the child's outer points stay (a lattice whose boundary moves jumps there, and a target in the jump is out of reach)
      fc.assert(fc.property(moves(0.3), moves(0.1), fc.integer({ min: 0, max: 63 }), vec3(0.2), (mp, mg, q, d) => {
        const parent = parentOf(), child = childOf(), grandchild = grandchildOf();
        move(parent, mp); move(child, mg);
        const [l, m, n] = child.divisions;
        for (let i = 0; i <= l; i++) for (let j = 0; j <= m; j++) for (let k = 0; k <= n; k++) {
          if (i % l === 0 || j % m === 0 || k % n === 0) {
            const o = 3 * ((i * (m + 1) + j) * (n + 1) + k);
            child.controlPoints.set(child.restPoints.subarray(o, o + 3), o);
          }
        }
        const h = createFfdHierarchy({ lattice: parent, children: [{ lattice: child, children: [{ lattice: grandchild }] }] });
        const before = h.displayedControlPoints(grandchild);
        const target: V3 = [before[3 * q]! + d[0], before[3 * q + 1]! + d[1], before[3 * q + 2]! + d[2]];
        h.moveDisplayedPoint(grandchild, q, target);
        const after = h.displayedControlPoints(grandchild);
        expectVecClose(after.subarray(3 * q, 3 * q + 3), target, 1e-10, 'moved point');
        // the other points are where they were
        after.set(before.subarray(3 * q, 3 * q + 3), 3 * q);
        expect(maxDifference(after, before)).toBe(0);
      }), seeded(60));
    });

    it('leaves points outside the child to the parent alone', () => {
      const parent = parentOf(), child = childOf();
      for (let q = 0; q < child.controlPoints.length; q++) child.controlPoints[q]! += 0.05;
      for (let q = 0; q < parent.controlPoints.length; q++) parent.controlPoints[q]! += 0.1 * Math.sin(q);
      const p = Float64Array.of(1.5, 1.5, 1.5, -1.9, 1.8, 0);
      const h = createFfdHierarchy({ lattice: parent, children: [{ lattice: child }] });
      expect(Array.from(h.apply(p, new Float64Array(6)))).toEqual(Array.from(ffdDeformer(parent).apply(p, new Float64Array(6))));
    });

    it('refuses a node without a lattice, a lattice twice, a lattice not in it, bad indices and unreachable targets', () => {
      const parent = parentOf(), child = childOf();
      expectInvalidInput(() => createFfdHierarchy({ lattice: parent, children: [{ lattice: {} as Lattice }] }), 'root.children[0].lattice');
      expectInvalidInput(() => createFfdHierarchy({ lattice: parent, children: [{ lattice: parent }] }), 'root.children[0].lattice');
      expectInvalidInput(() => createFfdHierarchy({ lattice: parent, children: {} as never }), 'root.children');
      const h = createFfdHierarchy({ lattice: parent, children: [{ lattice: child }] });
      expectInvalidInput(() => h.displayedControlPoints(childOf()), 'lattice');
      expectInvalidInput(() => h.moveDisplayedPoint(child, 120, [0, 0, 0]), 'index');
      expectInvalidInput(() => h.moveDisplayedPoint(child, 0, [0, NaN, 0]), 'target');
      // a parent squashed flat onto x = 0: inside its box everything lands on x = 0, outside nothing moves, so (1, 0, 0) (inside) is out of reach
      for (let q = 0; q < parent.controlPoints.length; q += 3) parent.controlPoints[q] = 0;
      expectInvalidInput(() => h.moveDisplayedPoint(child, 0, [1, 0, 0]), 'target');
      child.controlPoints[2] = Infinity;
      expectInvalidInput(() => h.apply(Float64Array.of(0, 0, 0), new Float64Array(3)), 'root.children[0].lattice.controlPoints');
    });
  });
});
