import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createFfd, createLattice, deformPoints, ffdDeformer, ffdJacobian, registerPoints, type Lattice } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';
import { extentOf, latticeArb, skewAxes, latticePoint, naiveBernstein, naiveSum, pointsAt, stuArb, vec3, type V3 } from './helpers';

const unitCube = (divisions: [number, number, number]) =>
  createLattice({ origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], divisions });

/** Every control point moved by up to `size` in each coordinate (seeded). */
const jitter = (lat: Lattice, size: number) => fc.array(uniform(-size, size), { minLength: lat.restPoints.length, maxLength: lat.restPoints.length })
  .map((d) => { lat.controlPoints.set(lat.restPoints.map((x, k) => x + d[k]!)); return lat; });

const latticeWithPoints = (min: number, max: number) => latticeArb.chain((lat) =>
  fc.tuple(fc.constant(lat), fc.array(stuArb(min, max), { minLength: 1, maxLength: 30 })));

describe('deform/ffd/ffd', () => {
  describe('deformPoints', () => {
    it('is trilinear on a 1 x 1 x 1 lattice: one corner moved moves the centre by 1/8 of it', () => {
      // corner (1, 1, 1) is index 7; at (1/2, 1/2, 1/2) its weight is (1/2)^3 = 1/8: (0, 0, 1) / 8
      const lat = unitCube([1, 1, 1]);
      lat.controlPoints[3 * 7 + 2] = 2;
      const out = deformPoints(lat, Float64Array.of(0.5, 0.5, 0.5, 1, 1, 1, 0, 0, 0), new Float64Array(9));
      expect(Array.from(out)).toEqual([0.5, 0.5, 0.625, 1, 1, 2, 0, 0, 0]);
    });

    it('is the seed\'s trivariate Bernstein sum over the control points (seeded)', () => {
      fc.assert(fc.property(latticeArb.chain((lat) => fc.tuple(jitter(lat, 1), fc.array(stuArb(), { minLength: 1, maxLength: 10 }))), ([lat, coordinates]) => {
        const out = deformPoints(lat, Float64Array.from(coordinates.flat()), new Float64Array(3 * coordinates.length));
        const expected = coordinates.flatMap(([s, t, u]) => naiveSum(lat, lat.controlPoints, s, t, u));
        expectVecClose(out, expected, 1e-12 * extentOf(lat.controlPoints), 'deformed');
      }), seeded());
    });

    it('keeps points outside [0, 1] on any axis at their rest position P0 + s S + t T + u U', () => {
      const lat = unitCube([2, 2, 2]);
      lat.controlPoints.fill(5);
      // s = -0.25, t = 1.5, u = 1 + 1e-6: all outside; (0.5, 0.5, 0.5) inside moves
      const stu = Float64Array.of(-0.25, 0.5, 0.5, 0.5, 1.5, 0.5, 0.5, 0.5, 1 + 1e-6, 0.5, 0.5, 0.5);
      const out = deformPoints(lat, stu, new Float64Array(12));
      expect(Array.from(out.subarray(0, 9))).toEqual([-0.25, 0.5, 0.5, 0.5, 1.5, 0.5, 0.5, 0.5, 1 + 1e-6]);
      expect(Array.from(out.subarray(9))).toEqual([5, 5, 5]);
    });

    it('refuses non-finite stu, control points and a short out', () => {
      const lat = unitCube([1, 1, 1]);
      expectInvalidInput(() => deformPoints(lat, Float64Array.of(0, NaN, 0), new Float64Array(3)), 'stu');
      expectInvalidInput(() => deformPoints(lat, Float64Array.of(0, 0, 0), new Float64Array(6)), 'out');
      lat.controlPoints[4] = Infinity;
      expectInvalidInput(() => deformPoints(lat, Float64Array.of(0, 0, 0), new Float64Array(3)), 'lattice.controlPoints');
    });
  });

  describe('createFfd', () => {
    it('is the identity for an unmoved lattice, exactly (skew axes, unequal degrees, points inside and out) (seeded)', () => {
      fc.assert(fc.property(latticeWithPoints(-0.3, 1.3), ([lat, coordinates]) => {
        const p = pointsAt(lat, coordinates);
        const out = createFfd(lat, p).apply(new Float64Array(p.length));
        // the displacement form: p + sum B (P - P rest) with every difference 0
        expect(Array.from(out)).toEqual(Array.from(p));
        // the same through registration: P0 + s S + t T + u U reconstructs p to rounding
        const again = deformPoints(lat, registerPoints(lat, p), new Float64Array(p.length));
        expect(maxDifference(again, p)).toBeLessThanOrEqual(1e-12 * extentOf(p));
      }), seeded());
    });

    it('maps points exactly affinely when every control point moves by one affine map (seeded)', () => {
      const affine = fc.tuple(fc.array(uniform(-2, 2), { minLength: 9, maxLength: 9 }), vec3(3));
      fc.assert(fc.property(latticeWithPoints(0, 1), affine, ([lat, coordinates], [A, b]) => {
        const map = (x: ArrayLike<number>, o: number): V3 => [0, 1, 2].map((r) =>
          A[3 * r]! * x[o]! + A[3 * r + 1]! * x[o + 1]! + A[3 * r + 2]! * x[o + 2]! + b[r]!) as V3;
        for (let q = 0; q < lat.restPoints.length; q += 3) lat.controlPoints.set(map(lat.restPoints, q), q);
        const p = pointsAt(lat, coordinates);
        const out = createFfd(lat, p).apply(new Float64Array(p.length));
        const expected = Array.from({ length: coordinates.length }, (_, v) => map(p, 3 * v)).flat();
        expectVecClose(out, expected, 1e-12 * extentOf(Float64Array.from(expected)), 'affine');
      }), seeded());
    });

    it('moves a point by B_i(s) B_j(t) B_k(u) d when one control point moves by d (seeded)', () => {
      const arb = latticeWithPoints(0, 1).chain(([lat, coordinates]) => fc.tuple(fc.constant(lat), fc.constant(coordinates),
        fc.integer({ min: 0, max: lat.restPoints.length / 3 - 1 }), vec3(2)));
      fc.assert(fc.property(arb, ([lat, coordinates, index, d]) => {
        const [l, m, n] = lat.divisions;
        const k = index % (n + 1), j = Math.floor(index / (n + 1)) % (m + 1), i = Math.floor(index / ((n + 1) * (m + 1)));
        const p = pointsAt(lat, coordinates);
        const ffd = createFfd(lat, p);
        for (let c = 0; c < 3; c++) lat.controlPoints[3 * index + c]! += d[c]!;
        const out = ffd.apply(new Float64Array(p.length));
        coordinates.forEach(([s, t, u], v) => {
          const w = naiveBernstein(l, i, s) * naiveBernstein(m, j, t) * naiveBernstein(n, k, u);
          expectVecClose(out.subarray(3 * v, 3 * v + 3), [0, 1, 2].map((c) => p[3 * v + c]! + w * d[c]!), 1e-13 * extentOf(p), `point ${v}`);
        });
      }), seeded());
    });

    it('reads the control points at each apply, agrees with deformPoints, and leaves outside points exactly in place (seeded)', () => {
      fc.assert(fc.property(latticeWithPoints(-0.5, 1.5).chain(([lat, c]) => fc.tuple(jitter(lat, 0.8), fc.constant(c))), ([lat, coordinates]) => {
        const p = pointsAt(lat, coordinates);
        lat.controlPoints.set(lat.restPoints);
        const ffd = createFfd(lat, p);
        expect(Array.from(ffd.apply(new Float64Array(p.length)))).toEqual(Array.from(p));
        // move them after binding: apply sees the move
        for (let q = 0; q < lat.controlPoints.length; q++) lat.controlPoints[q]! += Math.sin(q);
        const out = ffd.apply(new Float64Array(p.length));
        const reference = deformPoints(lat, registerPoints(lat, p), new Float64Array(p.length));
        expect(maxDifference(out, reference)).toBeLessThanOrEqual(1e-12 * extentOf(p));
        const outside: number[] = [];
        coordinates.forEach(([s, t, u], v) => {
          if ([s, t, u].some((x) => x < 0 || x > 1)) {
            outside.push(v);
            expect(Array.from(out.subarray(3 * v, 3 * v + 3))).toEqual(Array.from(p.subarray(3 * v, 3 * v + 3)));
          }
        });
        expect(Array.from(ffd.outside)).toEqual(outside);
      }), seeded());
    });

    it('agrees with the seed\'s sum on the 4 x 4 x 4 cubic lattice (its own unrolled loop) and in the one-pass path (seeded)', () => {
      const cubic = fc.record({ origin: vec3(2), axes: skewAxes, divisions: fc.constant<[number, number, number]>([3, 3, 3]) })
        .map((o) => createLattice(o)).chain((lat) => fc.tuple(jitter(lat, 1), fc.array(stuArb(), { minLength: 1, maxLength: 20 })));
      fc.assert(fc.property(cubic, ([lat, coordinates]) => {
        const p = pointsAt(lat, coordinates);
        const out = createFfd(lat, p).apply(new Float64Array(p.length));
        const expected = coordinates.flatMap(([s, t, u]) => naiveSum(lat, lat.controlPoints, s, t, u));
        expectVecClose(out, expected, 1e-12 * extentOf(lat.controlPoints), 'createFfd');
        expectVecClose(ffdDeformer(lat).apply(p, new Float64Array(p.length)), expected, 1e-12 * extentOf(lat.controlPoints), 'ffdDeformer');
      }), seeded(100));
    });

    it('copies the positions it binds: changing them afterwards changes nothing', () => {
      const lat = unitCube([2, 1, 3]);
      const p = Float64Array.of(0.5, 0.5, 0.5);
      const ffd = createFfd(lat, p);
      p[0] = 9;
      expect(Array.from(ffd.apply(new Float64Array(3)))).toEqual([0.5, 0.5, 0.5]);
    });

    it('refuses non-finite positions, a non-finite control point at apply, an out of another length', () => {
      const lat = unitCube([3, 3, 3]);
      expectInvalidInput(() => createFfd(lat, Float64Array.of(0, 0, NaN)), 'positions');
      expectInvalidInput(() => createFfd(lat, Float64Array.of(0, 0)), 'positions');
      expectInvalidInput(() => createFfd({ divisions: [1, 1, 1] } as never, Float64Array.of(0, 0, 0)), 'lattice');
      const ffd = createFfd(lat, Float64Array.of(0.5, 0.5, 0.5));
      expectInvalidInput(() => ffd.apply(new Float64Array(6)), 'out');
      lat.controlPoints[10] = NaN;
      const error = expectInvalidInput(() => ffd.apply(new Float64Array(3)), 'lattice.controlPoints');
      expect(error.details.index).toBe(3);
    });
  });

  describe('ffdJacobian', () => {
    it('matches central differences of the deformation, and is I outside or at rest (seeded)', () => {
      fc.assert(fc.property(latticeArb.chain((lat) => fc.tuple(jitter(lat, 0.5), stuArb(0.05, 0.95))), ([lat, [s, t, u]]) => {
        const p = latticePoint(lat, s, t, u);
        const J = ffdJacobian(lat, p);
        const f = (x: V3) => deformPoints(lat, registerPoints(lat, Float64Array.from(x)), new Float64Array(3));
        const h = 1e-6;
        for (let c = 0; c < 3; c++) {
          const a = [...p] as V3, b = [...p] as V3;
          a[c] += h; b[c] -= h;
          const fa = f(a), fb = f(b);
          expectVecClose(J.subarray(3 * c, 3 * c + 3), [0, 1, 2].map((r) => (fa[r]! - fb[r]!) / (2 * h)), 1e-6, `column ${c}`);
        }
      }), seeded(100));
      const lat = unitCube([2, 2, 2]);
      expect(Array.from(ffdJacobian(lat, [0.3, 0.4, 0.5]))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
      lat.controlPoints.fill(1);
      expect(Array.from(ffdJacobian(lat, [1.5, 0.4, 0.5]))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
      expectInvalidInput(() => ffdJacobian(lat, [0, NaN, 0]), 'point');
    });
  });
});
