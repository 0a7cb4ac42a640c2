import fc from 'fast-check';
import { quat } from 'gl-matrix';
import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { nlerp, slerp } from '../../../src/engine/index';
import { slerpArc, slerpAsGiven } from '../../../src/engine/rotation/slerp';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, seeded } from '../../helpers/seeded';
import {
  angleBetween, axisAngle, dd, ddAtan2, ddSinCos, qdot, qmul, qneg, qnormalize, quatToNumbers, referenceSlerp,
  rotationAngleDD, toNumber, unitError, type Quat,
} from '../../reference/rotationReference';
import { axis, unitQuat } from './cases';

const out = () => new Float64Array(4);

/** b = a turned by `angle` about `axis` (in a's frame), renormalized in double. */
const turned = (a: Quat, ax: ArrayLike<number>, angle: number): Quat => qnormalize(qmul(a, axisAngle(ax, angle)));

/** The rotation-angle error of slerp(a, b, u) against the exact reference, and its distance from unit length. */
function slerpError(a: Quat, b: Quat, u: number): { angle: number; unit: number } {
  const q = slerp(out(), a, b, u);
  return { angle: rotationAngleDD(q, referenceSlerp(a, b, u)), unit: unitError(q) };
}

/** Pairs at a rotation angle drawn from [lo, hi] rad, and a u in [0, 1]. */
const pairAt = (lo: number, hi: number) => fc.tuple(unitQuat, axis, fc.double({ min: lo, max: hi, noNaN: true }), parameter)
  .map(([a, ax, angle, u]) => ({ a, b: turned(a, ax, angle), u }));

describe('rotation/slerp', () => {
  describe('the reference (tests/reference/rotationReference.ts)', () => {
    it('has double-double sin, cos and atan2', () => {
      // sin^2 + cos^2 = 1 to double-double precision, and atan2(1, 1) = pi/4
      const { sin, cos } = ddSinCos(dd(0.7));
      expect(Math.abs(toNumber(sin) - Math.sin(0.7))).toBeLessThan(2e-16);
      const one = sin[0] * sin[0] + cos[0] * cos[0] - 1;
      expect(Math.abs(one)).toBeLessThan(4e-16);
      const quarterPi = ddAtan2(dd(1), dd(1));
      // pi/4 = 0.78539816339744830961566..., double 0.7853981633974483 + 3.06e-17
      expect(quarterPi[0]).toBe(Math.PI / 4);
      expect(Math.abs(quarterPi[1] - 3.061616997868383e-17)).toBeLessThan(1e-32);
    });

    it('gives the closed form: a third of the way from the identity to 90 degrees about z is 30 degrees', () => {
      // rot_z(30 deg) = [0, 0, sin 15, cos 15]; sin 15 = (sqrt6 - sqrt2)/4, cos 15 = (sqrt6 + sqrt2)/4
      const r = quatToNumbers(referenceSlerp([0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1 / 3));
      expect(maxDifference(r, [0, 0, (Math.sqrt(6) - Math.SQRT2) / 4, (Math.sqrt(6) + Math.SQRT2) / 4])).toBeLessThan(2e-16);
    });

    it('measures rotation angles down to 1e-12 rad and up to pi', () => {
      // rot_z(phi) against the identity: phi, for phi = 1e-12 and pi - 1e-9
      for (const phi of [1e-12, 1e-6, 1, Math.PI - 1e-9]) {
        expect(Math.abs(rotationAngleDD([0, 0, 0, 1], [0, 0, Math.sin(phi / 2), Math.cos(phi / 2)]) - phi)).toBeLessThan(1e-16 * Math.max(phi, 1e-4));
      }
    });

    it('catches the slerps the issue names: three.js and gl-matrix miss 1e-15 near their cut-offs', () => {
      // the bound this file asserts is a real one: the reference sees others' errors
      const a = qnormalize([0.3, -0.2, 0.5, 0.7]);
      const b = turned(a, [1, 2, 3], 2e-3);
      let threeError = 0, glUnitError = 0;
      for (let k = 1; k < 10; k++) {
        const u = k / 10;
        const t = new Quaternion(a[0], a[1], a[2], a[3]).slerp(new Quaternion(b[0], b[1], b[2], b[3]), u);
        threeError = Math.max(threeError, rotationAngleDD([t.x, t.y, t.z, t.w], referenceSlerp(a, b, u)));
        const g = new Float64Array(4);
        quat.slerp(g, a, b, u);
        glUnitError = Math.max(glUnitError, unitError(g));
        // and ours is within the bound on the same pair
        expect(slerpError(a, b, u).angle).toBeLessThan(1e-15);
      }
      expect(threeError).toBeGreaterThan(1e-12); // measured 3.2e-11 rad (acos near 1)
      expect(glUnitError).toBeGreaterThan(1e-8); // measured 1.2e-7 (linear fallback, not renormalized)
    });
  });

  describe('slerp', () => {
    it('a third of the way from the identity to 90 degrees about z is 30 degrees about z', () => {
      // [0, 0, sin 15, cos 15] with sin 15 = (sqrt6 - sqrt2)/4, cos 15 = (sqrt6 + sqrt2)/4
      const q = slerp(out(), [0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1 / 3);
      expect(maxDifference(q, [0, 0, (Math.sqrt(6) - Math.SQRT2) / 4, (Math.sqrt(6) + Math.SQRT2) / 4])).toBeLessThan(3e-16);
    });

    describe.each([
      { range: 'any angle', lo: 0, hi: Math.PI - 1e-9 },
      { range: 'tiny angles, 1e-12 to 1e-6 rad', lo: 1e-12, hi: 1e-6 },
      { range: 'small angles, 1e-6 to 1e-2 rad', lo: 1e-6, hi: 1e-2 },
      { range: 'near pi, pi - 1e-6 to pi - 1e-9', lo: Math.PI - 1e-6, hi: Math.PI - 1e-9 },
    ])('$range', ({ lo, hi }) => {
      it('is within 1e-15 rad of the exact reference and within 1e-15 of unit length (property)', () => {
        fc.assert(fc.property(pairAt(lo, hi), ({ a, b, u }) => {
          const e = slerpError(a, b, u);
          expect(e.angle).toBeLessThanOrEqual(1e-15);
          expect(e.unit).toBeLessThanOrEqual(1e-15);
        }), seeded());
      });
    });

    it('is exact at the edge angles: 1e-12 rad and pi - 1e-9, over 200 u each', () => {
      const a = qnormalize([0.1, -0.7, 0.4, 0.5]);
      for (const phi of [1e-12, Math.PI - 1e-9]) {
        const b = turned(a, [-0.3, 0.2, 0.9], phi);
        for (let k = 0; k <= 200; k++) {
          const e = slerpError(a, b, k / 200);
          expect(e.angle).toBeLessThanOrEqual(1e-15);
          expect(e.unit).toBeLessThanOrEqual(1e-15);
        }
      }
    });

    it('returns the key for equal keys, at every u', () => {
      fc.assert(fc.property(unitQuat, parameter, (a, u) => {
        expect(maxDifference(slerp(out(), a, a, u), a)).toBe(0);
      }), seeded());
    });

    it('gives the ends exactly: u = 0 is a, u = 1 is b (or -b, the sign nearer a)', () => {
      fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
        expect(maxDifference(slerp(out(), a, b, 0), a)).toBe(0);
        const end = slerp(out(), a, b, 1);
        // exactly b or exactly -b; which one is only a choice when a . b is rounding away from 0
        // (exactly half a turn apart, where both arcs are equally short)
        expect(Math.min(maxDifference(end, b), maxDifference(end, qneg(b)))).toBe(0);
        if (Math.abs(qdot(a, b)) > 1e-15) expect(maxDifference(end, qdot(a, b) < 0 ? qneg(b) : b)).toBe(0);
      }), seeded());
    });

    it('takes the shorter arc: turning u of the rotation angle between a and b, whichever sign b has (property)', () => {
      fc.assert(fc.property(unitQuat, unitQuat, parameter, fc.boolean(), (a, b, u, flip) => {
        const given = flip ? qneg(b) : b;
        const q = slerp(out(), a, given, u);
        const total = rotationAngleDD(a, b); // in [0, pi]: the shorter way
        expect(Math.abs(rotationAngleDD(a, q) - u * total)).toBeLessThan(1e-15);
        expect(Math.abs(rotationAngleDD(q, b) - (1 - u) * total)).toBeLessThan(1e-15);
        // and q is on a's side of the 4D sphere
        expect(qdot(a, q)).toBeGreaterThanOrEqual(0);
      }), seeded());
    });

    it('is the same rotation for q and -q at every step: slerp(a, -b) = slerp(a, b), slerp(-a, b) = -slerp(a, b)', () => {
      // (not for keys exactly half a turn apart, a . b = 0, where the two arcs are equally short)
      fc.assert(fc.property(unitQuat, unitQuat, parameter, (a, b, u) => {
        fc.pre(Math.abs(qdot(a, b)) > 1e-15);
        const q = slerp(out(), a, b, u);
        expect(maxDifference(slerp(out(), a, qneg(b), u), q)).toBe(0);
        expect(maxDifference(slerp(out(), qneg(a), b, u), qneg(q))).toBe(0);
        expect(maxDifference(slerp(out(), qneg(a), qneg(b), u), qneg(q))).toBe(0);
      }), seeded());
    });

    it('turns at constant angular speed: |u2 - u1| of the whole angle between any two inbetweens (property)', () => {
      fc.assert(fc.property(pairAt(1e-3, Math.PI - 1e-3), parameter, ({ a, b, u }, v) => {
        const total = rotationAngleDD(a, b);
        expect(Math.abs(rotationAngleDD(slerp(out(), a, b, u), slerp(out(), a, b, v)) - Math.abs(v - u) * total)).toBeLessThan(2e-15);
      }), seeded());
    });

    describe('below a rotation of 0.5 rad, where the ratios sin(u w) / sin w come from their series in |a - b|^2', () => {
      // |a - b|^2 = 4 sin^2(phi / 4) for a rotation of phi. slerp's near arcs, below 2^-17
      // (phi up to 5.5e-3 rad), take two terms; past them slerpArc takes six terms below
      // 2^-7 and nine below 2^-4, the angle and its sines above. nearLimit (|a . b| =
      // 1 - 2^-11, 0.0625 rad) was where slerp's four-term series ended: no branch now,
      // kept as a point to check
      const rotationAt = (x: number) => 4 * Math.asin(Math.sqrt(x) / 2);
      const nearLimit = 2 * Math.acos(1 - 2 ** -11);
      const limits = [rotationAt(2 ** -17), nearLimit, rotationAt(2 ** -7), rotationAt(2 ** -4)];
      const edges = limits.flatMap((phi) => [phi * (1 - 1e-6), phi * (1 + 1e-6)]);
      /** The 4D distance |q - reference|: the length error and the angle error together. */
      const distance = (a: Quat, b: Quat, u: number) => {
        const q = slerp(out(), a, b, u), r = quatToNumbers(referenceSlerp(a, b, u));
        return Math.hypot(q[0]! - r[0], q[1]! - r[1], q[2]! - r[2], q[3]! - r[3]);
      };

      it('is as accurate on both sides of each change in the number of terms: 6e-16 rad, 1e-15 of unit length', () => {
        for (const angle of edges) {
          fc.assert(fc.property(pairAt(angle, angle), ({ a, b, u }) => {
            const e = slerpError(a, b, u);
            expect(e.angle).toBeLessThanOrEqual(6e-16);
            expect(e.unit).toBeLessThanOrEqual(1e-15);
          }), seeded(100));
        }
      });

      it('lands within 6e-16 of the exact slerp in 4D just below each limit, where its last terms count most', () => {
        // what the tolerance catches: below 2^-17 the two terms are 1.3e-6 and 1.9e-12 of the
        // ratio, so a first or second coefficient off by 1e-3 (of itself) moves q by up to
        // 2e-15 or more (tried when slerp took four terms to 0.0625 rad: 1/42 -> 1/43 and
        // 1/20 -> 1/19.96 failed here). Measured worst about 4e-16 (inputs normalized in
        // double are themselves 1e-16 off unit)
        for (const phi of limits.slice(0, 2)) {
          fc.assert(fc.property(pairAt(phi * 0.999, phi * (1 - 1e-9)), ({ a, b, u }) => {
            expect(distance(a, b, u)).toBeLessThanOrEqual(6e-16);
          }), seeded(200));
        }
      });

      it('is within 1e-15 rad and of unit length from 1e-8 rad to pi, 40 angles log-spaced, 25 u each', () => {
        const a = qnormalize([0.3, -0.5, 0.1, 0.8]);
        for (let k = 0; k < 40; k++) {
          const phi = 1e-8 * (Math.PI / 1e-8) ** (k / 39) * (k === 39 ? 1 - 1e-9 : 1);
          const b = turned(a, [0.2, 0.9, -0.4], phi);
          for (let j = 1; j <= 25; j++) {
            const e = slerpError(a, b, j / 26);
            expect(e.angle).toBeLessThanOrEqual(1e-15);
            expect(e.unit).toBeLessThanOrEqual(1e-15);
          }
        }
      });

      it('turns evenly across them: the angle from a is u of the whole, to 1e-15 rad (property)', () => {
        fc.assert(fc.property(pairAt(1e-4, 0.6), ({ a, b, u }) => {
          const total = rotationAngleDD(a, b);
          expect(Math.abs(rotationAngleDD(a, slerp(out(), a, b, u)) - u * total)).toBeLessThan(1e-15);
        }), seeded());
      });

      it('has no step where the series hands over: u = 1/3 of nearly the same pair either side', () => {
        const a = qnormalize([0.2, -0.4, 0.1, 0.9]);
        for (const angle of edges) {
          const q = slerp(out(), a, turned(a, [1, -2, 0.5], angle), 1 / 3);
          const reference = referenceSlerp(a, turned(a, [1, -2, 0.5], angle), 1 / 3);
          expect(rotationAngleDD(q, reference)).toBeLessThan(6e-16);
        }
      });
    });

    it('writes into out and returns it', () => {
      const o = out();
      expect(slerp(o, [0, 0, 0, 1], [1, 0, 0, 0], 0.5)).toBe(o);
      // halfway to 180 degrees about x is 90 degrees about x: [sin 45, 0, 0, cos 45]
      expect(maxDifference(o, [Math.SQRT1_2, 0, 0, Math.SQRT1_2])).toBeLessThan(4e-16);
    });
  });

  describe('slerpArc (the Bezier\'s inner steps, and slerp past its near arcs)', () => {
    const far = (a: Quat, b: Quat) => Math.abs(qdot(a, b)) < 1 - 2 ** -11;

    it('is slerp to the bit past the near arcs and at the ends (property)', () => {
      const pairs = fc.oneof(pairAt(0.07, Math.PI - 1e-9), fc.tuple(unitQuat, unitQuat, parameter).map(([a, b, u]) => ({ a, b, u })));
      fc.assert(fc.property(pairs, ({ a, b, u }) => {
        fc.pre(far(a, b));
        expect(Array.from(slerpArc(out(), a, b, u))).toEqual(Array.from(slerp(out(), a, b, u)));
      }), seeded(500));
      const a = qnormalize([0.3, 0.1, -0.2, 0.9]);
      for (const b of [a, qneg(a), turned(a, [1, 0, 0], 1e-3)]) {
        for (const u of [0, 1]) expect(Array.from(slerpArc(out(), a, b, u))).toEqual(Array.from(slerp(out(), a, b, u)));
      }
    });

    it('is within 1e-15 rad and of unit length of the exact reference on near arcs too (its six-term series)', () => {
      fc.assert(fc.property(pairAt(1e-9, 0.0625), ({ a, b, u }) => {
        const q = slerpArc(out(), a, b, u);
        expect(rotationAngleDD(q, referenceSlerp(a, b, u))).toBeLessThanOrEqual(1e-15);
        expect(unitError(q)).toBeLessThanOrEqual(1e-15);
      }), seeded(300));
    });

    it('checks its input as slerp does, naming the field', () => {
      const unit: Quat = [0, 0, 0, 1];
      expectInvalidInput(() => slerpArc(out(), [0, 0, 0, 2], unit, 0.5), 'a');
      expectInvalidInput(() => slerpArc(out(), unit, [0, 0, NaN, 1], 0.5), 'b');
      expectInvalidInput(() => slerpArc(out(), unit, unit, 1.5), 'u');
    });
  });

  describe('slerpAsGiven (squad\'s blends)', () => {
    it('is slerp to the bit where b is on the shorter arc already', () => {
      fc.assert(fc.property(unitQuat, unitQuat, parameter, (a, b, u) => {
        const given = qdot(a, b) < 0 ? qneg(b) : b;
        expect(Array.from(slerpAsGiven(out(), a, given, u))).toEqual(Array.from(slerp(out(), a, given, u)));
      }), seeded());
    });

    it('takes the longer arc when b is across it: u of the 4D angle from a, the ends exactly', () => {
      const angle4 = (p: ArrayLike<number>, q: ArrayLike<number>) => 2 * Math.atan2(
        Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!, p[3]! - q[3]!),
        Math.hypot(p[0]! + q[0]!, p[1]! + q[1]!, p[2]! + q[2]!, p[3]! + q[3]!));
      fc.assert(fc.property(unitQuat, unitQuat, parameter, (a, b, u) => {
        // (not for a and b nearly opposite on the 4D sphere, where no one great circle joins them)
        fc.pre(Math.abs(qdot(a, b)) > 1e-3 && Math.abs(qdot(a, b)) < 0.999);
        const far = qdot(a, b) < 0 ? b : qneg(b); // a . far < 0: the arc from a to far is past a quarter turn
        const q = slerpAsGiven(out(), a, far, u);
        const whole = angle4(a, far);
        expect(whole).toBeGreaterThan(Math.PI / 2);
        expect(Math.abs(angle4(a, q) - u * whole)).toBeLessThan(4e-15);
        expect(Math.abs(angle4(q, far) - (1 - u) * whole)).toBeLessThan(4e-15);
        // a longer arc divides by sin w < 1 of a w nearer pi: the error grows as 1 / sin w
        expect(unitError(q)).toBeLessThan(4e-15);
        expect(Array.from(slerpAsGiven(out(), a, far, 0))).toEqual(Array.from(a));
        expect(Array.from(slerpAsGiven(out(), a, far, 1))).toEqual(Array.from(far));
      }), seeded());
    });
  });

  describe('nlerp', () => {
    it('is on the same arc as slerp: nlerp(u) = slerp(u\') for the u\' of the angle it turned (property)', () => {
      fc.assert(fc.property(pairAt(1e-3, Math.PI - 1e-3), ({ a, b, u }) => {
        const q = nlerp(out(), a, b, u);
        const along = rotationAngleDD(a, q) / rotationAngleDD(a, b);
        expect(rotationAngleDD(q, referenceSlerp(a, b, Math.min(1, along)))).toBeLessThan(4e-15);
        expect(unitError(q)).toBeLessThan(1e-15);
      }), seeded());
    });

    it('is unevenly spaced: from the identity to 180 degrees about z, equal u steps turn 2 atan(1/3), then more mid-arc', () => {
      const a: Quat = [0, 0, 0, 1], b: Quat = [0, 0, 1, 0];
      // nlerp(1/4) = (3/4 a + 1/4 b) / sqrt(10/16) = [0, 0, 1/sqrt10, 3/sqrt10]: half-angle atan(1/3)
      const quarter = nlerp(out(), a, b, 0.25);
      expect(maxDifference(quarter, [0, 0, 1 / Math.sqrt(10), 3 / Math.sqrt(10)])).toBeLessThan(2e-16);
      // steps over u = 0, 1/4, 1/2, 3/4, 1: 2 atan(1/3) = 0.6435, pi/2 - 2 atan(1/3) = 0.9273, 0.9273, 0.6435
      const us = [0, 0.25, 0.5, 0.75, 1];
      const steps = us.slice(1).map((u, i) => angleBetween(nlerp(out(), a, b, us[i]!), nlerp(out(), a, b, u)));
      const first = 2 * Math.atan(1 / 3), middle = Math.PI / 2 - first;
      expect(maxDifference(steps, [first, middle, middle, first])).toBeLessThan(1e-15);
      // slerp's steps are all pi/4
      const even = us.slice(1).map((u, i) => angleBetween(slerp(out(), a, b, us[i]!), slerp(out(), a, b, u)));
      expect(maxDifference(even, [Math.PI / 4, Math.PI / 4, Math.PI / 4, Math.PI / 4])).toBeLessThan(1e-15);
    });

    it('takes the shorter arc and gives the ends exactly', () => {
      fc.assert(fc.property(unitQuat, unitQuat, parameter, (a, b, u) => {
        expect(maxDifference(nlerp(out(), a, qneg(b), u), nlerp(out(), a, b, u))).toBe(0);
        expect(maxDifference(nlerp(out(), a, b, 0), a)).toBe(0);
        expect(maxDifference(nlerp(out(), a, b, 1), qdot(a, b) < 0 ? qneg(b) : b)).toBe(0);
      }), seeded());
    });
  });

  describe('bad input', () => {
    const unit: Quat = [0, 0, 0, 1];
    const other = qnormalize([1, 2, 3, 4]);
    describe.each([{ name: 'slerp', fn: slerp }, { name: 'nlerp', fn: nlerp }])('$name', ({ fn }) => {
      it('refuses NaN in either quaternion, naming it', () => {
        expectInvalidInput(() => fn(out(), [NaN, 0, 0, 1], other, 0.5), 'a');
        expectInvalidInput(() => fn(out(), unit, [0, 0, NaN, 1], 0.5), 'b');
        expectInvalidInput(() => fn(out(), unit, [0, 0, 0, Infinity], 0.5), 'b');
      });

      it('refuses quaternions that are not unit length', () => {
        expectInvalidInput(() => fn(out(), [0, 0, 0, 2], other, 0.5), 'a');
        expectInvalidInput(() => fn(out(), unit, [1, 2, 3, 4], 0.5), 'b');
        expectInvalidInput(() => fn(out(), [0, 0, 0, 0], other, 0.5), 'a');
        // a long a with a short b: |a|^2 + |b|^2 = 1.44 + 0.56 = 2, as for two unit quaternions
        expectInvalidInput(() => fn(out(), [0, 0, 0, 1.2], [0, 0, Math.sqrt(0.56), 0], 0.5), 'a');
        // 1e-5 off unit length is too far (the tolerance is 1e-6, as everywhere)
        expectInvalidInput(() => fn(out(), unit, [0, 0, 0, 1 + 1e-5], 0.5), 'b');
      });

      it('refuses them on near arcs too (a and b within 1e-3 rad of each other)', () => {
        expectInvalidInput(() => fn(out(), [0, 0, 0, 1 + 1e-5], unit, 0.5), 'a');
        expectInvalidInput(() => fn(out(), unit, [0, 0, 1e-4, 0.99], 0.5), 'b');
        expectInvalidInput(() => fn(out(), unit, [0, 0, 1e-4, 1], NaN), 'u');
      });

      it('refuses u outside [0, 1] or NaN', () => {
        for (const u of [-1e-9, 1 + 1e-9, NaN, Infinity]) expectInvalidInput(() => fn(out(), unit, other, u), 'u');
      });
    });
  });
});
