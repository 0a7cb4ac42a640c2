import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createEulerSpline, createKeyedRotation, EULER_ORDERS, eulerNear, parameterizeByAngle, quatFromAxisAngle, quatFromEuler, rotationAngle,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';

const TURN = 2 * Math.PI;

describe('engine/rotation/eulerSpline', () => {
  describe('createEulerSpline', () => {
    it('spins a whole turn from 0 to 360 degrees on one channel, where orientations cannot', () => {
      // two keys: Catmull-Rom slopes at both ends are the chord, 2 pi per segment, so the
      // Hermite cubic is the straight line y(u) = 2 pi u: a quarter turn at u = 1/4
      const spline = createEulerSpline([[0, 0, 0], [0, TURN, 0]], { order: 'YXZ' });
      expect(Array.from(spline.anglesAt(0.5))).toEqual([0, Math.PI, 0]);
      expect(rotationAngle(spline.at(0.25), quatFromAxisAngle(new Float64Array(4), [0, 1, 0], Math.PI / 2))).toBeLessThan(1e-15);
      // the angle turned along it is the whole turn (a quaternion spline on equal keys turns 0)
      expect(parameterizeByAngle(spline).totalAngle).toBeCloseTo(TURN, 9);
      expect(parameterizeByAngle(createEulerSpline([[0, 0, 0], [0, 2 * TURN, 0]])).totalAngle).toBeCloseTo(2 * TURN, 9);
    });

    it('passes through every key, in every order', () => {
      const keys: [number, number, number][] = [[0.1, 0.2, 0.3], [1, -0.5, 2], [0.4, 1.2, -3], [-1, 0, 7]];
      for (const order of EULER_ORDERS) {
        const spline = createEulerSpline(keys, { order });
        keys.forEach((k, i) => expect(rotationAngle(spline.at(i / 3), quatFromEuler(new Float64Array(4), k, order))).toBeLessThan(1e-7));
      }
    });

    it('is smooth in time at the keys with uneven key times (each channel C1 in seconds)', () => {
      const times = [0, 0.5, 3, 3.5];
      const spline = createEulerSpline([[0, 0, 0], [0, 1, 0], [0, 4, 0.5], [0, 4.5, 1]], { keyTimesSec: times });
      const track = createKeyedRotation(spline, times);
      const h = 1e-6;
      const channelAt = (t: number) => spline.anglesAt(track.parameterAt(t))[1]!;
      for (const key of [0.5, 3]) {
        const before = (channelAt(key) - channelAt(key - h)) / h, after = (channelAt(key + h) - channelAt(key)) / h;
        expect(Math.abs(before - after)).toBeLessThan(1e-4);
      }
    });

    it('refuses fewer than two keys, angles that are not numbers and times out of order', () => {
      expect(expectInvalidInput(() => createEulerSpline([[0, 0, 0]]), 'angles').code).toBe('too-few-points');
      expectInvalidInput(() => createEulerSpline([[0, 0, 0], [0, NaN, 0]]), 'angles[1][1]');
      expectInvalidInput(() => createEulerSpline([[0, 0, 0], [0, 1, 0]], { keyTimesSec: [1, 1] }), 'keyTimesSec[1]');
      expectInvalidInput(() => createEulerSpline([[0, 0, 0], [0, 1, 0]]).anglesAt(1.5), 'u');
    });
  });

  describe('eulerNear', () => {
    it('gives angles of the same rotation, each channel within half a turn of the ones near it (seeded)', () => {
      const angle = fc.double({ min: -20, max: 20, noNaN: true });
      fc.assert(fc.property(fc.constantFrom(...EULER_ORDERS), fc.tuple(angle, angle, angle), fc.tuple(angle, angle, angle), (order, truth, near) => {
        const q = quatFromEuler(new Float64Array(4), truth, order);
        const found = eulerNear(new Float64Array(3), q, order, near);
        expect(rotationAngle(quatFromEuler(new Float64Array(4), found, order), q)).toBeLessThan(1e-9);
        // each channel moved by whole turns to within half a turn of near
        for (const d of [0, 1, 2]) expect(Math.abs(found[d]! - near[d]!)).toBeLessThanOrEqual(Math.PI + 1e-9);
      }), seeded());
    });

    it('continues a spin: 350 degrees then an orientation of 10 degrees reads as 370', () => {
      const deg = Math.PI / 180;
      const q = quatFromEuler(new Float64Array(4), [0, 10 * deg, 0], 'YXZ');
      expect(eulerNear(new Float64Array(3), q, 'YXZ', [0, 350 * deg, 0])[1]! / deg).toBeCloseTo(370, 9);
    });
  });
});
