import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createKeyedRotation, createQuaternionSpline, quatConjugate, quatLog, quatMultiply } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { keyWalk } from './cases';

/** 2 log(q(t)^-1 q(t + dt)): the rotation vector from q(t) to q(t + dt), in the body frame. */
function turn(at: (t: number, out: Float64Array) => Float64Array, t: number, dt: number): number[] {
  const a = at(t, new Float64Array(4)), b = at(t + dt, new Float64Array(4));
  const relative = quatMultiply(new Float64Array(4), quatConjugate(new Float64Array(4), a), b);
  if (relative[3]! < 0) for (let i = 0; i < 4; i++) relative[i] = -relative[i]!;
  return Array.from(quatLog(new Float64Array(3), relative), (x) => 2 * x);
}

/**
 * Angular velocity (rad/s) at t from one side only (dt > 0: after t, dt < 0: before), by
 * the second-order one-sided difference (4 R(dt) - R(2 dt)) / (2 dt), R the turn from q(t):
 * its error is O(dt^2), so a step in the velocity at t stands out from the curve's bending.
 */
function angularVelocity(at: (t: number, out: Float64Array) => Float64Array, t: number, dt: number): number[] {
  const one = turn(at, t, dt), two = turn(at, t, 2 * dt);
  return one.map((x, i) => (4 * x - two[i]!) / (2 * dt));
}

describe('rotation/quaternionSpline (uneven key times)', () => {
  describe("createQuaternionSpline(keys, { keyTimesSec })", () => {
    it('keeps angular velocity continuous in time at keys spaced unevenly (bezier, squad), where plain u would jump', () => {
      fc.assert(fc.property(
        keyWalk({ minLength: 4, maxLength: 6, minStep: 0.4, maxStep: 1.8 }),
        fc.array(fc.double({ min: 0.3, max: 3, noNaN: true }), { minLength: 5, maxLength: 5 }),
        (keys, gaps) => {
          const times = [0];
          for (let i = 1; i < keys.length; i++) times.push(times[i - 1]! + gaps[i - 1]!);
          for (const method of ['bezier', 'squad'] as const) {
            const spaced = createKeyedRotation(createQuaternionSpline(keys, { method, keyTimesSec: times }), times);
            const plain = createKeyedRotation(createQuaternionSpline(keys, { method }), times);
            const h = 1e-4;
            // jumps are measured against the track's mean angular speed: where the curve turns
            // back on itself the speed at a key can be ~0, and a jump relative to it is noise
            let turned = 0;
            for (let i = 1; i < keys.length; i++) turned += Math.hypot(...turn((s, out) => spaced.orientationAt(s, out), times[i - 1]!, times[i]! - times[i - 1]!));
            const meanSpeed = turned / times[times.length - 1]!;
            for (let k = 1; k < keys.length - 1; k++) {
              const t = times[k]!;
              const left = angularVelocity((s, out) => spaced.orientationAt(s, out), t, -h);
              const right = angularVelocity((s, out) => spaced.orientationAt(s, out), t, h);
              const scale = meanSpeed;
              const jump = Math.hypot(left[0]! - right[0]!, left[1]! - right[1]!, left[2]! - right[2]!) / scale;
              expect(jump, `${method} at key ${k}`).toBeLessThan(1e-3);
              // without the adjustment the speed steps by the ratio of the two gaps
              const ratio = (times[k + 1]! - t) / (t - times[k - 1]!);
              if (Math.abs(ratio - 1) > 0.3) {
                const l = angularVelocity((s, out) => plain.orientationAt(s, out), t, -h);
                const r = angularVelocity((s, out) => plain.orientationAt(s, out), t, h);
                // the step is (ratio - 1) times the speed at the key: only measurable where that speed is
                const atKey = Math.hypot(...l) + Math.hypot(...r);
                if (atKey > 0.2 * meanSpeed) {
                  const plainJump = Math.hypot(l[0]! - r[0]!, l[1]! - r[1]!, l[2]! - r[2]!) / atKey;
                  expect(plainJump, `${method} without key times at key ${k}`).toBeGreaterThan(1e-2);
                }
              }
            }
          }
        },
      ), { seed: 42, numRuns: 60 });
    });

    it('passes through every key exactly, as without key times', () => {
      const keys = [[0, 0, 0, 1], [0, Math.SQRT1_2, 0, Math.SQRT1_2], [Math.SQRT1_2, 0, 0, Math.SQRT1_2], [0, 0, 1, 0]];
      for (const method of ['bezier', 'squad'] as const) {
        const spline = createQuaternionSpline(keys, { method, keyTimesSec: [0, 0.5, 2.5, 3] });
        for (let i = 0; i < keys.length; i++) {
          const q = spline.at(i / 3);
          const key = spline.keys.subarray(i * 4, i * 4 + 4);
          expect(Array.from(q)).toEqual(Array.from(key));
        }
      }
    });

    it('refuses key times that do not increase or do not match the keys', () => {
      const keys = [[0, 0, 0, 1], [0, 1, 0, 0], [1, 0, 0, 0]];
      expectInvalidInput(() => createQuaternionSpline(keys, { keyTimesSec: [0, 1] }), 'keyTimesSec');
      expectInvalidInput(() => createQuaternionSpline(keys, { keyTimesSec: [0, 2, 2] }), 'keyTimesSec[2]');
      expectInvalidInput(() => createQuaternionSpline(keys, { keyTimesSec: [0, NaN, 2] }), 'keyTimesSec[1]');
    });
  });
});
