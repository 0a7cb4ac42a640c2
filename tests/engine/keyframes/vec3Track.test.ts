import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTrack, createVec3Track, type Vec3Key } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { keyList } from './reference';

describe('keyframes/vec3Track', () => {
  describe('createVec3Track', () => {
    it('is the line between linear keys, coordinate by coordinate', () => {
      // (0, [0, 1, 2]) -> (2, [4, 1, -2]): at t = 0.5 a quarter of the way, [1, 1, 1]; slope [2, 0, -2]
      const track = createVec3Track([{ time: 0, value: [0, 1, 2], interpolation: 'linear' }, { time: 2, value: [4, 1, -2] }]);
      expect(Array.from(track.evaluate(0.5))).toEqual([1, 1, 1]);
      expect(Array.from(track.derivative(0.5))).toEqual([2, 0, -2]);
      expect([track.startTime, track.endTime]).toEqual([0, 2]);
    });

    it('resolves auto-clamped handles per coordinate: flat where that coordinate turns', () => {
      // key 1 at [1, 1, 0]: x turns (0, 1, 0) and is flat; y runs on (0, 1, 2), m = 2 / 2 = 1; z holds 0
      const track = createVec3Track([{ time: 0, value: [0, 0, 0] }, { time: 1, value: [1, 1, 0] }, { time: 2, value: [0, 2, 0] }]);
      const [dx, dy, dz] = track.derivative(1);
      expect([dx, dz]).toEqual([0, 0]);
      expect(Math.abs(dy! - 1)).toBeLessThan(1e-15); // 3 (1/3 of the interval times m) / 1, rounded
      expect(track.components[1].keys[1]!.outHandle).toEqual([1 / 3, 1 / 3]);
    });

    it('is, in each coordinate, the scalar track of that coordinate\'s keys, handles split per coordinate (property)', () => {
      const keys = fc.tuple(keyList({ minLength: 1, maxLength: 6, missingHandles: true }), fc.array(fc.double({ min: -5, max: 5, noNaN: true }), { minLength: 12, maxLength: 12 }));
      fc.assert(fc.property(keys, fc.array(fc.double({ min: -2, max: 20, noNaN: true }), { maxLength: 20 }), ([scalar, other], times) => {
        // x from the generated scalar keys, y and z from them with other values and handle slopes
        const vec: Vec3Key[] = scalar.map((k, i) => ({
          time: k.time, value: [k.value, other[i % 12]!, -k.value], interpolation: k.interpolation, handleType: k.handleType,
          ...(k.inHandle ? { inHandle: [k.inHandle[0], k.inHandle[1], other[(i + 1) % 12]!, 0] as const } : {}),
          ...(k.outHandle ? { outHandle: [k.outHandle[0], k.outHandle[1], other[(i + 2) % 12]!, 0.5] as const } : {}),
        }));
        const track = createVec3Track(vec);
        const coordinate = (d: number) => createTrack(vec.map((k) => ({
          time: k.time, value: k.value[d]!, interpolation: k.interpolation, handleType: k.handleType,
          ...(k.inHandle ? { inHandle: [k.inHandle[0], k.inHandle[d + 1]!] as const } : {}),
          ...(k.outHandle ? { outHandle: [k.outHandle[0], k.outHandle[d + 1]!] as const } : {}),
        })));
        const refs = [coordinate(0), coordinate(1), coordinate(2)];
        const out = track.sampleInto(times, new Float64Array(3 * times.length));
        times.forEach((t, i) => {
          const v = track.evaluate(t), dv = track.derivative(t);
          for (let d = 0; d < 3; d++) {
            expect(v[d]).toBe(refs[d]!.evaluate(t));
            expect(out[3 * i + d]).toBe(v[d]);
            expect(dv[d]).toBe(refs[d]!.derivative(t));
          }
        });
      }), seeded(100));
    });

    it('refuses a value without 3 coordinates, a handle without 4 numbers, and bad numbers with the field named', () => {
      expectInvalidInput(() => createVec3Track([{ time: 0, value: [0, 1] }]), 'keys[0].value');
      expectInvalidInput(() => createVec3Track([{ time: 0, value: [0, 1, 2] }, { time: 1, value: [0, NaN, 2] }]), 'keys[1].value');
      expectInvalidInput(() => createVec3Track([{ time: 0, value: [0, 1, 2], outHandle: [1, 2] as unknown as readonly [number, number, number, number] }]), 'keys[0].outHandle');
      expectInvalidInput(() => createVec3Track([{ time: 1, value: [0, 1, 2] }, { time: 1, value: [0, 1, 2] }]), 'keys[1].time');
      expectInvalidInput(() => createVec3Track([]), 'keys');
      const track = createVec3Track([{ time: 0, value: [0, 1, 2] }]);
      expectInvalidInput(() => track.evaluate(0, new Float64Array(2)), 'out');
      expectInvalidInput(() => track.sampleInto([0, NaN], new Float64Array(6)), 'times[1]');
    });
  });
});
