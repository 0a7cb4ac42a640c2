import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createQuaternionSpline, QUATERNION_METHODS, slerp, type QuaternionMethod } from '../../../src/engine/index';
import { maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, seeded } from '../../helpers/seeded';
import { angleBetween, axisAngle, qmul, qneg, quatToNumbers, referenceSlerp, rotationAngleDD, unitError, type Quat } from '../../reference/rotationReference';
import { jumpsAtKeys, keyOf, keyWalk } from './cases';

/**
 * What each method promises: how close it comes to its keys (0: exactly, the key as used),
 * and whether its angular velocity (C1) and acceleration (C2) are continuous at the keys.
 */
const METHODS: ReadonlyArray<{ method: QuaternionMethod; keyError: number; c1: boolean; c2: boolean }> = [
  { method: 'lerp', keyError: 0, c1: false, c2: false },
  { method: 'slerp', keyError: 0, c1: false, c2: false },
  { method: 'bezier', keyError: 0, c1: true, c2: false },
  { method: 'squad', keyError: 0, c1: true, c2: false },
  // the C2 curve's control points are fitted by Newton's method: to rounding, not exactly
  { method: 'c2', keyError: 4e-15, c1: true, c2: true },
];

const walks = keyWalk({ minLength: 2, maxLength: 10 });

/**
 * The invariants every method shares, for one set of keys: unit quaternions, the keys met,
 * continuity (no step between close samples longer than the local pace allows, and the
 * limits at each key from both sides equal to the key).
 */
function checkSplineInvariants(method: QuaternionMethod, keyError: number, keys: ReadonlyArray<Quat>): void {
  const spline = createQuaternionSpline(keys, { method });
  const n = keys.length - 1;
  expect(spline.method).toBe(method);
  expect(spline.segmentCount).toBe(n);
  // the keys as used: normalized, each on the side of the 4D sphere nearer the key before
  for (let i = 0; i <= n; i++) {
    const k = keyOf(spline, i);
    expect(rotationAngleDD(k, keys[i]!)).toBeLessThan(3e-16);
    expect(unitError(k)).toBeLessThan(3e-16);
    if (i > 0) expect(k[0]! * spline.keys[i * 4 - 4]! + k[1]! * spline.keys[i * 4 - 3]! + k[2]! * spline.keys[i * 4 - 2]! + k[3]! * spline.keys[i * 4 - 1]!).toBeGreaterThanOrEqual(0);
  }
  // key interpolation
  for (let i = 0; i <= n; i++) {
    const q = spline.at(i / n);
    if (keyError === 0) expect(maxDifference(q, keyOf(spline, i))).toBe(0);
    else expect(rotationAngleDD(q, keyOf(spline, i))).toBeLessThan(keyError);
  }
  // unit length, and continuity: in every segment the largest step between samples halves
  // when the steps do (40, 80, 160 per segment; a smooth curve gives 1/2 + O(h)), where a
  // jump would stay the same size at every resolution. And the one-sided limits at each
  // key equal the key.
  let worstUnit = 0, worstRatio = 0;
  const q = new Float64Array(4), previous = new Float64Array(4);
  for (let s = 0; s < n; s++) {
    const largest = [40, 80, 160].map((count) => {
      let worst = 0;
      spline.at(s / n, previous);
      for (let k = 1; k <= count; k++) {
        spline.at((s + k / count) / n, q);
        worstUnit = Math.max(worstUnit, unitError(q));
        worst = Math.max(worst, angleBetween(previous, q));
        previous.set(q);
      }
      return worst;
    });
    worstRatio = Math.max(worstRatio, (largest[1]! - 1e-13) / largest[0]!, (largest[2]! - 1e-13) / largest[1]!);
  }
  expect(worstUnit).toBeLessThan(4e-15);
  expect(worstRatio).toBeLessThan(0.6);
  for (let i = 1; i < n; i++) {
    const key = keyOf(spline, i);
    expect(angleBetween(spline.at(i / n - 1e-9), key)).toBeLessThan(1e-7);
    expect(angleBetween(spline.at(i / n + 1e-9), key)).toBeLessThan(1e-7);
  }
}

describe('rotation/quaternionSpline', () => {
  describe('createQuaternionSpline: invariants shared by every method', () => {
    describe.each(METHODS)('$method', ({ method, keyError, c1, c2 }) => {
      it('is unit length, meets its keys, is continuous (seeded random keys, property)', () => {
        fc.assert(fc.property(walks, (keys) => checkSplineInvariants(method, keyError, keys)), seeded(100)); // 280 samples per segment, up to 9 segments
      });

      it('meets every key however many there are (2 to 60: u = i/(N-1) rounds, e.g. (15/22) 22 < 15)', () => {
        fc.assert(fc.property(keyWalk({ minLength: 2, maxLength: 60 }), (keys) => {
          const spline = createQuaternionSpline(keys, { method });
          const n = keys.length - 1;
          for (let i = 0; i <= n; i++) {
            const q = spline.at(i / n);
            if (keyError === 0) expect(maxDifference(q, keyOf(spline, i))).toBe(0);
            else expect(rotationAngleDD(q, keyOf(spline, i))).toBeLessThan(keyError);
          }
        }), seeded(30)); // up to 60 keys per run
      });

      it('picks each key\'s sign relative to the previous one: keys of random signs give the same curve (property)', () => {
        fc.assert(fc.property(walks, fc.array(fc.boolean(), { minLength: 10, maxLength: 10 }), parameter, (keys, flips, u) => {
          const consistent = createQuaternionSpline(keys, { method });
          const mixed = createQuaternionSpline(keys.map((k, i) => (flips[i] ? qneg(k) : k)), { method });
          if (!flips[0]) {
            // the first key fixes the side; the others follow it, so the curves are the same numbers
            expect(maxDifference(mixed.keys, consistent.keys)).toBe(0);
            expect(maxDifference(mixed.at(u), consistent.at(u))).toBe(0);
          } else {
            // starting from -q_0 the whole curve is negated: the same rotations
            expect(maxDifference(mixed.keys, consistent.keys.map((x) => -x))).toBe(0);
            expect(rotationAngleDD(mixed.at(u), consistent.at(u))).toBeLessThan(2e-15);
          }
        }), seeded());
      });

      it('treats keys of any length as their rotation: keys scaled by 3 give the same curve', () => {
        const keys = [[0, 0, 0, 1], axisAngle([1, 0, 0], 1), qmul(axisAngle([1, 0, 0], 1), axisAngle([0, 1, 0], 1))] as Quat[];
        const scaled = keys.map((k) => k.map((x) => 3 * x));
        const a = createQuaternionSpline(keys, { method }), b = createQuaternionSpline(scaled, { method });
        for (let k = 0; k <= 20; k++) expect(rotationAngleDD(a.at(k / 20), b.at(k / 20))).toBeLessThan(2e-15);
      });

      it(`${c1 ? 'has' : 'does not have'} continuous angular velocity at the keys${c1 ? `; ${c2 ? 'has' : 'does not have'} continuous acceleration` : ''}`, () => {
        // turns about changing axes (no two segments on one great circle)
        const keys = [[0, 0, 0, 1], axisAngle([1, 0, 0], 1)] as Quat[];
        keys.push(qmul(keys[1]!, axisAngle([0, 1, 0], 1.2)), qmul(qmul(keys[1]!, axisAngle([0, 1, 0], 1.2)), axisAngle([0, 0, 1], 0.8)));
        const jumps = jumpsAtKeys(createQuaternionSpline(keys, { method }), 1e-3);
        // smooth: below h^2 = 1e-6 (velocity) and 10 h^2 (acceleration); corners are O(1)
        if (c1) expect(jumps.velocity).toBeLessThan(1e-6);
        else expect(jumps.velocity).toBeGreaterThan(0.05);
        // (with a corner the acceleration is moot: slerp's is 0 on both sides)
        if (c2) expect(jumps.acceleration).toBeLessThan(1e-5);
        else if (c1) expect(jumps.acceleration).toBeGreaterThan(0.05);
      });

      it('with two keys, is the great arc from one to the other', () => {
        const a = axisAngle([1, 2, 3], 0.4), b = axisAngle([-1, 0, 2], 2.2);
        const spline = createQuaternionSpline([a, b], { method });
        for (let k = 0; k <= 20; k++) {
          const q = spline.at(k / 20);
          // on the arc: as far from a plus as far from b as a is from b
          expect(Math.abs(rotationAngleDD(a, q) + rotationAngleDD(q, b) - rotationAngleDD(a, b))).toBeLessThan(4e-15);
          // and at slerp's even pace, except for lerp
          if (method !== 'lerp') expect(rotationAngleDD(q, quatToNumbers(referenceSlerp(a, b, k / 20)))).toBeLessThan(4e-15);
        }
      });

      it('writes into out and returns it', () => {
        const spline = createQuaternionSpline([[0, 0, 0, 1], axisAngle([0, 0, 1], 1), axisAngle([0, 1, 0], 1)], { method });
        const out = new Float64Array(4);
        expect(spline.at(0.3, out)).toBe(out);
        expect(maxDifference(out, spline.at(0.3))).toBe(0);
      });

      describe('bad input', () => {
        const good = [[0, 0, 0, 1], axisAngle([0, 0, 1], 1), axisAngle([0, 1, 0], 1)] as Quat[];
        it('refuses fewer than two keys, and keys that are not an array', () => {
          expectInvalidInput(() => createQuaternionSpline([], { method }), 'keys');
          expectInvalidInput(() => createQuaternionSpline([[0, 0, 0, 1]], { method }), 'keys');
          expectInvalidInput(() => createQuaternionSpline(undefined as never, { method }), 'keys');
        });

        it('refuses a key with NaN, a zero key and a key of the wrong length, naming it', () => {
          expectInvalidInput(() => createQuaternionSpline([good[0]!, [0, NaN, 0, 1], good[2]!], { method }), 'keys[1]');
          expectInvalidInput(() => createQuaternionSpline([good[0]!, good[1]!, [0, 0, 0, 0]], { method }), 'keys[2]');
          expectInvalidInput(() => createQuaternionSpline([[0, 0, 1], good[1]!], { method }), 'keys[0]');
          expectInvalidInput(() => createQuaternionSpline([good[0]!, [Infinity, 0, 0, 1]], { method }), 'keys[1]');
        });

        it('refuses u outside [0, 1] and NaN', () => {
          const spline = createQuaternionSpline(good, { method });
          for (const u of [-1e-12, 1 + 1e-12, NaN, -Infinity]) expectInvalidInput(() => spline.at(u), 'u');
        });
      });
    });
  });

  describe('createQuaternionSpline', () => {
    it('lists its methods and defaults to bezier', () => {
      expect([...QUATERNION_METHODS]).toEqual(METHODS.map((m) => m.method));
      const keys = [[0, 0, 0, 1], axisAngle([0, 0, 1], 1), axisAngle([0, 1, 0], 1)] as Quat[];
      const byDefault = createQuaternionSpline(keys);
      expect(byDefault.method).toBe('bezier');
      expect(maxDifference(byDefault.at(0.3), createQuaternionSpline(keys, { method: 'bezier' }).at(0.3))).toBe(0);
    });

    it('slerp: each segment is slerp between its keys (segment i on [i/n, (i+1)/n])', () => {
      const keys = [[0, 0, 0, 1], axisAngle([0, 0, 1], 1), axisAngle([0, 1, 0], 1)] as Quat[];
      const spline = createQuaternionSpline(keys, { method: 'slerp' });
      // u = 0.75 is v = 0.5 in segment 1
      const expected = slerp(new Float64Array(4), keyOf(spline, 1), keyOf(spline, 2), 0.5);
      expect(maxDifference(spline.at(0.75), expected)).toBe(0);
    });

    it('refuses an unknown method, naming method', () => {
      const keys = [[0, 0, 0, 1], [1, 0, 0, 0]];
      expectInvalidInput(() => createQuaternionSpline(keys, { method: 'catmull-rom' as QuaternionMethod }), 'method');
      expectInvalidInput(() => createQuaternionSpline(keys, { method: '' as QuaternionMethod }), 'method');
    });
  });
});
