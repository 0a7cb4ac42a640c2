import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createCylindricalFfd, createCylindricalLattice, cylindricalFfdDeformer, type CylindricalLattice, type CylindricalLatticeOptions,
} from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';
import { naiveBernstein, vec3, type V3 } from './helpers';

const ok = (): CylindricalLatticeOptions => ({ origin: [0, 0, 0], axis: [0, 0, 2], reference: [1, 0, 1], radius: 2, divisions: [2, 4, 1] });

/** Random cylinders: origin in [-2, 2]^3, any axis 0.5..5 long, a reference off the axis, radius 0.5..3, r 1..4, a 3..9, h 1..5. */
const cylinderArb: fc.Arbitrary<CylindricalLattice> = fc.record({
  origin: vec3(2), axis: vec3(3), reference: vec3(1), radius: uniform(0.5, 3),
  divisions: fc.tuple(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 3, max: 9 }), fc.integer({ min: 1, max: 5 })),
}).filter((o) => {
  const a = Math.hypot(...o.axis), r = Math.hypot(...o.reference);
  const along = (o.axis[0] * o.reference[0] + o.axis[1] * o.reference[1] + o.axis[2] * o.reference[2]) / (a * r);
  return a > 0.5 && a < 5 && r > 0.2 && Math.abs(along) < 0.95;
}).map((o) => createCylindricalLattice(o));

/** The point at (rho, phi, z) of the cylinder: rho radius from the axis, angle phi from the reference, height z of the axis. */
function cylinderPoint(c: CylindricalLattice, rho: number, phi: number, z: number): V3 {
  const a = c.axis, h = Math.hypot(a[0]!, a[1]!, a[2]!), e1 = c.reference;
  const e2 = [(a[1]! * e1[2]! - a[2]! * e1[1]!) / h, (a[2]! * e1[0]! - a[0]! * e1[2]!) / h, (a[0]! * e1[1]! - a[1]! * e1[0]!) / h];
  return [0, 1, 2].map((d) => c.origin[d]! + rho * c.radius * (Math.cos(phi) * e1[d]! + Math.sin(phi) * e2[d]!) + z * a[d]!) as V3;
}

const jitter = (c: CylindricalLattice, size: number) => fc.array(uniform(-size, size), { minLength: c.restPoints.length, maxLength: c.restPoints.length })
  .map((d) => { c.controlPoints.set(c.restPoints.map((x, k) => x + d[k]!)); return c; });
const deform = (c: CylindricalLattice, points: V3[]) => cylindricalFfdDeformer(c).apply(Float64Array.from(points.flat()), new Float64Array(3 * points.length));
const index = (c: CylindricalLattice, i: number, j: number, k: number) => {
  const [, a, h] = c.divisions;
  return i === 0 ? k : (h + 1) * (1 + (i - 1) * a + j) + k;
};

describe('deform/ffd/cylindrical', () => {
  describe('createCylindricalLattice', () => {
    it('lays out the axis points first, then ring i >= 1, angle j at (h+1)(1 + (i-1) a + j) + k', () => {
      // axis (0, 0, 2), reference (1, 0, 1) made perpendicular: (1, 0, 0); e2 = axis/|axis| x e1 = (0, 1, 0); r, a, h = 2, 4, 1
      const c = createCylindricalLattice(ok());
      expect(c.restPoints.length).toBe(3 * 2 * (1 + 2 * 4));
      expect(Array.from(c.reference)).toEqual([1, 0, 0]);
      const at = (q: number) => Array.from(c.restPoints.subarray(3 * q, 3 * q + 3));
      expect(at(0)).toEqual([0, 0, 0]);
      expect(at(1)).toEqual([0, 0, 2]);
      // ring 1, angle 1 (pi / 2), height 0: index 2 (1 + 0 + 1) = 4, radius 1: (0, 1, 0)
      expectVecClose(at(4), [0, 1, 0], 1e-15, 'ring 1 angle 1');
      // ring 2, angle 2 (pi), height 1: index 2 (1 + 4 + 2) + 1 = 15, radius 2: (-2, 0, 2)
      expectVecClose(at(15), [-2, 0, 2], 1e-15, 'ring 2 angle 2');
      expect(Array.from(c.controlPoints)).toEqual(Array.from(c.restPoints));
    });

    it('refuses a zero axis, a reference along it, a radius not above 0, divisions out of range, the field named', () => {
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), axis: [0, 0, 0] }), 'axis');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), reference: [0, 0, 5] }), 'reference');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), reference: [0, 0, 0] }), 'reference');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), radius: 0 }), 'radius');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), radius: NaN }), 'radius');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), divisions: [0, 4, 1] }), 'divisions[0]');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), divisions: [1, 2, 1] }), 'divisions[1]');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), divisions: [1, 4, 17] }), 'divisions[2]');
      expectInvalidInput(() => createCylindricalLattice({ ...ok(), origin: [NaN, 0, 0] }), 'origin');
    });
  });

  describe('createCylindricalFfd', () => {
    it('is exactly the identity while no control point has moved (seeded)', () => {
      const points = fc.array(fc.tuple(uniform(0, 1.3), uniform(0, 7), uniform(-0.3, 1.3)), { minLength: 1, maxLength: 20 });
      fc.assert(fc.property(cylinderArb, points, (c, ps) => {
        const p = Float64Array.from(ps.flatMap(([rho, phi, z]) => cylinderPoint(c, rho, phi, z)));
        expect(Array.from(createCylindricalFfd(c, p).apply(new Float64Array(p.length)))).toEqual(Array.from(p));
      }), seeded());
    });

    it('weighs the angles by the periodic cubic B-spline: 2/3 at a control angle, 1/6 at its neighbours, across the seam too', () => {
      // r, a, h = 1, 6, 1: move ring point (1, 0, 1) (angle 0, top) by (0, 0, 1). At rho = 1 and z = 1 the
      // Bernstein weights are B_1(1) B_1(1) = 1, so a point at angle 0 moves by 2/3, at +-60 degrees by 1/6, at 120 by 0
      const c = createCylindricalLattice({ origin: [0, 0, 0], axis: [0, 0, 1], reference: [1, 0, 0], radius: 1, divisions: [1, 6, 1] });
      c.controlPoints[3 * index(c, 1, 0, 1) + 2]! += 1;
      const angles = [0, Math.PI / 3, -Math.PI / 3, (2 * Math.PI) / 3, Math.PI / 6];
      const out = deform(c, angles.map((phi) => cylinderPoint(c, 1, phi, 1)));
      // at 30 degrees (half a step, g = 1/2 between control angles 0 and 1): the weight of angle 0 is (3 g^3 - 6 g^2 + 4) / 6 = 23/48
      const dz = angles.map((_, q) => out[3 * q + 2]! - 1);
      expectVecClose(dz, [2 / 3, 1 / 6, 1 / 6, 0, 23 / 48], 1e-15, 'angular weights');
    });

    it('moves a point by B_i(rho) W_j(phi) B_k(z) d for one ring point, B_0(rho) B_k(z) d for an axis point (seeded)', () => {
      const arb = cylinderArb.chain((c) => fc.tuple(fc.constant(c), fc.integer({ min: 1, max: c.divisions[0] }),
        fc.integer({ min: 0, max: c.divisions[1] - 1 }), fc.integer({ min: 0, max: c.divisions[2] }), uniform(0, 1), uniform(0, 1), vec3(1)));
      fc.assert(fc.property(arb, ([c, i, j, k, rho, z, d]) => {
        const [r, a, h] = c.divisions;
        // at the control angle j itself and at its neighbour j + 1 (2/3 and 1/6 of the ring point's move)
        const ps = [cylinderPoint(c, rho, (2 * Math.PI * j) / a, z), cylinderPoint(c, rho, (2 * Math.PI * (j + 1)) / a, z)];
        const ffd = createCylindricalFfd(c, Float64Array.from(ps.flat()));
        const q = index(c, i, j, k);
        for (let e = 0; e < 3; e++) c.controlPoints[3 * q + e]! += d[e]!;
        const out = ffd.apply(new Float64Array(6));
        const base = naiveBernstein(r, i, rho) * naiveBernstein(h, k, z);
        [2 / 3, 1 / 6].forEach((wj, p) => expectVecClose(out.subarray(3 * p, 3 * p + 3), ps[p]!.map((x, e) => x + base * wj * d[e]!), 1e-12, `angle ${p}`));
        c.controlPoints.set(c.restPoints);
        c.controlPoints[3 * k + 0]! += d[0]!; c.controlPoints[3 * k + 1]! += d[1]!; c.controlPoints[3 * k + 2]! += d[2]!;
        const axisOut = ffd.apply(new Float64Array(6));
        const w0 = naiveBernstein(r, 0, rho) * naiveBernstein(h, k, z);
        expectVecClose(axisOut.subarray(0, 3), ps[0]!.map((x, e) => x + w0 * d[e]!), 1e-12, 'axis point');
      }), seeded());
    });

    it('is continuous across the angle seam (and its angular derivative too) for any moved lattice (seeded)', () => {
      fc.assert(fc.property(cylinderArb.chain((c) => fc.tuple(jitter(c, 0.5), uniform(0.05, 1), uniform(0, 1))), ([c, rho, z]) => {
        const e = 1e-7;
        // points just before and just after the reference angle, and at 2 pi - e written as -e
        const out = deform(c, [cylinderPoint(c, rho, -e, z), cylinderPoint(c, rho, e, z), cylinderPoint(c, rho, 2 * Math.PI - e, z),
          cylinderPoint(c, rho, -3 * e, z), cylinderPoint(c, rho, 3 * e, z), cylinderPoint(c, rho, 0.5, z)]);
        const at = (q: number) => Array.from(out.subarray(3 * q, 3 * q + 3));
        // |p(e) - p(-e)| ~ |dp/dphi| 2e: a jump across the seam would be of the size of the moves (0.1 .. 1)
        expect(maxDifference(at(0), at(1))).toBeLessThan(1e-5);
        expect(maxDifference(at(0), at(2))).toBeLessThan(1e-12);
        // one-sided differences across the seam agree: (p(3e) - p(e)) vs (p(-e) - p(-3e)), to O(e) of the second derivative
        const right = at(4).map((x, d) => (x - at(1)[d]!) / (2 * e)), left = at(0).map((x, d) => (x - at(3)[d]!) / (2 * e));
        expectVecClose(right, left, 1e-4, 'd/dphi across the seam');
      }), seeded());
    });

    it('is continuous at the axis: every angle tends to the axis points\' own move (seeded)', () => {
      fc.assert(fc.property(cylinderArb.chain((c) => fc.tuple(jitter(c, 0.5), uniform(0, 1))), ([c, z]) => {
        const onAxis = deform(c, [cylinderPoint(c, 0, 0, z)]);
        const near = deform(c, [0.3, 2, 4, 6].map((phi) => cylinderPoint(c, 1e-9, phi, z)));
        for (let q = 0; q < 4; q++) expect(maxDifference(near.subarray(3 * q, 3 * q + 3), onAxis)).toBeLessThan(1e-7);
        // on the axis the move is sum_k B_k(z) (axis point k's move), whatever the rings do
        const [, , h] = c.divisions;
        const expected = cylinderPoint(c, 0, 0, z);
        for (let k = 0; k <= h; k++) for (let d = 0; d < 3; d++) expected[d] += naiveBernstein(h, k, z) * (c.controlPoints[3 * k + d]! - c.restPoints[3 * k + d]!);
        expectVecClose(onAxis, expected, 1e-12, 'on the axis');
      }), seeded());
    });

    it('translates exactly when every control point moves by the same vector, keeps outside points in place (seeded)', () => {
      fc.assert(fc.property(cylinderArb, vec3(3), (c, d) => {
        const ps = [cylinderPoint(c, 0.5, 1, 0.5), cylinderPoint(c, 1, 3, 0), cylinderPoint(c, 1.01, 1, 0.5), cylinderPoint(c, 0.5, 1, 1.01)];
        const p = Float64Array.from(ps.flat());
        const ffd = createCylindricalFfd(c, p);
        for (let q = 0; q < c.controlPoints.length; q++) c.controlPoints[q] = c.restPoints[q]! + d[q % 3]!;
        const out = ffd.apply(new Float64Array(p.length));
        expectVecClose(out.subarray(0, 6), [...ps[0]!, ...ps[1]!].map((x, q) => x + d[q % 3]!), 1e-12, 'translated');
        expect(Array.from(out.subarray(6))).toEqual(Array.from(p.subarray(6)));
        expect(Array.from(ffd.outside)).toEqual([2, 3]);
        expect(Array.from(cylindricalFfdDeformer(c).apply(p, new Float64Array(p.length)))).toEqual(Array.from(out));
      }), seeded(100));
    });

    it('refuses non-finite positions, a non-finite control point at apply, an out of another length', () => {
      const c = createCylindricalLattice(ok());
      expectInvalidInput(() => createCylindricalFfd(c, Float64Array.of(0, NaN, 0)), 'positions');
      const ffd = createCylindricalFfd(c, Float64Array.of(0.5, 0.5, 0.5));
      expectInvalidInput(() => ffd.apply(new Float64Array(6)), 'out');
      c.controlPoints[7] = -Infinity;
      expectInvalidInput(() => ffd.apply(new Float64Array(3)), 'lattice.controlPoints');
      expectInvalidInput(() => createCylindricalFfd({} as never, Float64Array.of(0, 0, 0)), 'lattice');
    });
  });
});
