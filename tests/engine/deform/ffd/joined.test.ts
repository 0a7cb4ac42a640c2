import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createLattice, ffdDeformer, ffdJacobian, joinLattices, type Lattice, type LatticeFace } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference, oneSidedFirst } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';
import { latticeArb, latticePoint, type V3 } from './helpers';

const add = (a: ArrayLike<number>, b: ArrayLike<number>, k = 1): V3 => [a[0]! + k * b[0]!, a[1]! + k * b[1]!, a[2]! + k * b[2]!];
const scaled = (a: ArrayLike<number>, k: number): V3 => [a[0]! * k, a[1]! * k, a[2]! * k];

interface Pair { a: Lattice; b: Lattice; faceA: LatticeFace; faceB: LatticeFace; ratio: number;
  /** A point of the shared face at face coordinates (p, q) in [0, 1]^2, and the unit direction from a into b. */
  facePoint(p: number, q: number): V3; across: V3 }

/**
 * Two lattices sharing a face, b's step across it `ratio` times a's:
 * 's1' / 's0': b continues a along S (the same T, U); 't0' / 'u1': b on the far side of a's t = 0 face, with
 * S_b = -U_a (flipped), T_b = S_a (swapped) and U_b along T_a, so its face u = 1 lies on a's.
 */
const pairArb: fc.Arbitrary<Pair> = fc.tuple(latticeArb, fc.integer({ min: 1, max: 5 }), uniform(0.5, 2), fc.boolean()).map(([a, nb, ratio, swapped]) => {
  const [S, T, U] = a.axes, [l, m, n] = a.divisions;
  if (!swapped) {
    const b = createLattice({ origin: add(a.origin, S), axes: [scaled(S, (ratio * nb) / l), T, U], divisions: [nb, m, n] });
    const len = Math.hypot(...S);
    return { a, b, faceA: 's1', faceB: 's0', ratio, facePoint: (p, q) => latticePoint(a, 1, p, q), across: scaled(S, 1 / len) };
  }
  const Ub = scaled(T, (ratio * nb) / m);
  const b = createLattice({ origin: add(add(a.origin, U), Ub, -1), axes: [scaled(U, -1), S, Ub], divisions: [n, l, nb] });
  const len = Math.hypot(...T);
  return { a, b, faceA: 't0', faceB: 'u1', ratio, facePoint: (p, q) => latticePoint(a, p, 0, q), across: scaled(T, -1 / len) };
});

const jitterInPlace = (lat: Lattice, values: number[]) => { for (let q = 0; q < lat.controlPoints.length; q++) lat.controlPoints[q] = lat.restPoints[q]! + values[q % values.length]!; };
const moves = fc.array(uniform(-0.6, 0.6), { minLength: 64, maxLength: 64 });

/** The derivative of the join's map along `v` at x, one-sided from behind (into a) or ahead (into b), 5 points exact to degree 4. */
function sideDerivative(apply: (p: Float64Array, out: Float64Array) => Float64Array, x: V3, v: V3, side: -1 | 1, h: number): number[] {
  const f = (k: number) => apply(Float64Array.from(add(x, v, k)), new Float64Array(3));
  return oneSidedFirst(f, 0, side * h);
}

describe('deform/ffd/joined', () => {
  describe('joinLattices', () => {
    it('keeps C1 across the face while a is edited: the rule, the same Jacobian on both sides, one-sided differences agree (seeded)', () => {
      fc.assert(fc.property(pairArb, moves, fc.tuple(uniform(0, 1), uniform(0, 1)), (pair, values, [p, q]) => {
        const join = joinLattices(pair.a, pair.b, { faceA: pair.faceA, faceB: pair.faceB, continuity: 'C1' });
        expect(join.ratio).toBeCloseTo(pair.ratio, 12);
        jitterInPlace(pair.a, values);
        join.enforce('a');
        const x = pair.facePoint(p, q);
        const Ja = ffdJacobian(pair.a, x), Jb = ffdJacobian(pair.b, x);
        const scale = Math.max(1, ...Array.from(Ja).map(Math.abs));
        expect(maxDifference(Ja, Jb)).toBeLessThanOrEqual(1e-10 * scale);
        // numerically, from each side along the direction across the face (a step of 1e-4 of a unit)
        const apply = (pts: Float64Array, out: Float64Array) => join.apply(pts, out);
        const behind = sideDerivative(apply, x, pair.across, -1, 1e-4), ahead = sideDerivative(apply, x, pair.across, 1, 1e-4);
        expectVecClose(ahead, behind, 1e-6 * scale, 'd/d(across) from a and from b');
      }), seeded(150));
    });

    it('keeps C1 while b is edited: a\'s face and next layer follow by P_a_in = P_f - (P_b_in - P_f) / c (seeded)', () => {
      fc.assert(fc.property(pairArb, moves, fc.tuple(uniform(0, 1), uniform(0, 1)), (pair, values, [p, q]) => {
        const join = joinLattices(pair.a, pair.b, { faceA: pair.faceA, faceB: pair.faceB, continuity: 'C1' });
        jitterInPlace(pair.b, values);
        join.enforce('b');
        const x = pair.facePoint(p, q);
        const Ja = ffdJacobian(pair.a, x), Jb = ffdJacobian(pair.b, x);
        expect(maxDifference(Ja, Jb)).toBeLessThanOrEqual(1e-10 * Math.max(1, ...Array.from(Jb).map(Math.abs)));
        // the face points are the same numbers, and the value is continuous across
        for (let k = 0; k < join.pairs.length; k += 2) {
          const fa = 3 * join.pairs[k]!, fb = 3 * join.pairs[k + 1]!;
          expect(Array.from(pair.a.controlPoints.subarray(fa, fa + 3))).toEqual(Array.from(pair.b.controlPoints.subarray(fb, fb + 3)));
        }
        const e = 1e-9, before = join.apply(Float64Array.from(add(x, pair.across, -e)), new Float64Array(3));
        const after = join.apply(Float64Array.from(add(x, pair.across, e)), new Float64Array(3));
        expect(maxDifference(before, after)).toBeLessThan(1e-6);
      }), seeded(150));
    });

    it('puts the three points collinear, spaced as at rest: the closed form for two unit cubes', () => {
      // a = [0,1]^3 and b = [1,2] x [0,1]^2, both 2 x 1 x 1; c = 1. Move a's (1, 0, 0) layer point (index 4: i=1, j=0, k=0)
      // to (0.5, -0.5, 0): b's face point (index 0) copies the face point (1, 0, 0) unmoved, and b's next layer point
      // (i = 1, index 4) becomes P_f + (P_f - P_a_in) = (1, 0, 0) + ((1, 0, 0) - (0.5, -0.5, 0)) = (1.5, 0.5, 0)
      const a = createLattice({ origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 1, 1] });
      const b = createLattice({ origin: [1, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 1, 1] });
      const join = joinLattices(a, b, { faceA: 's1', faceB: 's0', continuity: 'C1' });
      a.controlPoints.set([0.5, -0.5, 0], 12);
      join.enforce('a');
      expect(Array.from(b.controlPoints.subarray(0, 3))).toEqual([1, 0, 0]);
      expect(Array.from(b.controlPoints.subarray(12, 15))).toEqual([1.5, 0.5, 0]);
      // b's far face (i = 2) is not a dependent point: it stays
      expect(Array.from(b.controlPoints.subarray(24, 27))).toEqual([2, 0, 0]);
    });

    it('with C0 keeps the face shared (values continuous) but not the derivative, which C1 adds (the check can tell)', () => {
      const a = createLattice({ origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 2, 2] });
      const b = createLattice({ origin: [1, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 2, 2] });
      const join = joinLattices(a, b, { faceA: 's1', faceB: 's0', continuity: 'C0' });
      // lift a's middle layer (i = 1) by 0.3 in y: the surface of a rises towards the face, b's does not
      for (let q = 9; q < 18; q++) a.controlPoints[3 * q + 1]! += 0.3;
      join.enforce('a');
      const x: V3 = [1, 0.5, 0.5], apply = (p: Float64Array, o: Float64Array) => join.apply(p, o);
      const behind = sideDerivative(apply, x, [1, 0, 0], -1, 1e-4), ahead = sideDerivative(apply, x, [1, 0, 0], 1, 1e-4);
      // a: d/ds = 2 (P_f - P_a_in) = 2 (0.5, -0.3, 0) -> dy/dx = -0.6; b: 0
      expectVecClose(behind, [1, -0.6, 0], 1e-8, 'a side');
      expectVecClose(ahead, [1, 0, 0], 1e-8, 'b side');
      expect(maxDifference(join.apply(Float64Array.of(1 - 1e-12, 0.5, 0.5), new Float64Array(3)), join.apply(Float64Array.of(1 + 1e-12, 0.5, 0.5), new Float64Array(3)))).toBeLessThan(1e-11);
    });

    it('deforms each point by the lattice holding it: a, else b, else not at all', () => {
      const a = createLattice({ origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [3, 2, 1] });
      const b = createLattice({ origin: [1, 0, 0], axes: [[2, 0, 0], [0, 1, 0], [0, 0, 1]], divisions: [2, 2, 1] });
      const join = joinLattices(a, b, { faceA: 's1', faceB: 's0', continuity: 'C1' });
      for (let q = 0; q < a.controlPoints.length; q++) a.controlPoints[q]! += 0.1 * Math.cos(q);
      join.enforce('a');
      const p = Float64Array.of(0.3, 0.4, 0.5, 2.2, 0.6, 0.1, 5, 5, 5);
      const out = join.apply(p, new Float64Array(9));
      expect(Array.from(out.subarray(0, 3))).toEqual(Array.from(ffdDeformer(a).apply(p.subarray(0, 3), new Float64Array(3))));
      expect(Array.from(out.subarray(3, 6))).toEqual(Array.from(ffdDeformer(b).apply(p.subarray(3, 6), new Float64Array(3))));
      expect(Array.from(out.subarray(6))).toEqual([5, 5, 5]);
    });

    it('refuses faces that do not meet, a C1 join across unparallel steps, bad names, the field named', () => {
      const unit = (origin: V3, S: V3 = [1, 0, 0]) => createLattice({ origin, axes: [S, [0, 1, 0], [0, 0, 1]], divisions: [2, 2, 2] });
      const a = unit([0, 0, 0]);
      expectInvalidInput(() => joinLattices(a, unit([1.5, 0, 0]), { faceA: 's1', faceB: 's0', continuity: 'C0' }), 'faceB');
      expectInvalidInput(() => joinLattices(a, unit([1, 0, 0]), { faceA: 's1', faceB: 's1', continuity: 'C0' }), 'faceB');
      // b's S leans over (0.5 in y): the faces meet, C0 is fine, C1 is refused
      const leaning = unit([1, 0, 0], [1, 0.5, 0]);
      expect(joinLattices(a, leaning, { faceA: 's1', faceB: 's0', continuity: 'C0' }).continuity).toBe('C0');
      expectInvalidInput(() => joinLattices(a, unit([1, 0, 0], [1, 0.5, 0]), { faceA: 's1', faceB: 's0', continuity: 'C1' }), 'faceB');
      expectInvalidInput(() => joinLattices(a, a, { faceA: 's1', faceB: 's0', continuity: 'C0' }), 'b');
      expectInvalidInput(() => joinLattices(a, unit([1, 0, 0]), { faceA: 'x1' as LatticeFace, faceB: 's0', continuity: 'C0' }), 'faceA');
      expectInvalidInput(() => joinLattices(a, unit([1, 0, 0]), { faceA: 's1', faceB: 's0', continuity: 'C2' as 'C1' }), 'continuity');
      const join = joinLattices(a, unit([1, 0, 0]), { faceA: 's1', faceB: 's0', continuity: 'C1' });
      expectInvalidInput(() => join.enforce('c' as 'a'), 'edited');
      a.controlPoints[0] = NaN;
      expectInvalidInput(() => join.enforce('a'), 'a.controlPoints');
      expectInvalidInput(() => join.apply(Float64Array.of(0, 0, 0), new Float64Array(3)), 'a.controlPoints');
    });
  });
});
