import { describe, expect, it } from 'vitest';
import { createTrack, type ScalarKey } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';

const ok: ScalarKey[] = [{ time: 0, value: 0 }, { time: 1, value: 1 }, { time: 2, value: 0 }];
const withKey = (i: number, patch: Record<string, unknown>) =>
  ok.map((k, j) => (j === i ? ({ ...k, ...patch } as unknown as ScalarKey) : k));

const close = (actual: number, expected: number, tolerance = 1e-15) =>
  expect(Math.abs(actual - expected), `got ${actual}, expected ${expected}`).toBeLessThanOrEqual(tolerance);

describe('keyframes/track', () => {
  describe('createTrack', () => {
    it('is the straight line between linear keys', () => {
      // (0,0) -> (2,4): v = 2 t, dv/dt = 2
      const track = createTrack([{ time: 0, value: 0, interpolation: 'linear' }, { time: 2, value: 4 }]);
      expect(track.evaluate(0.5)).toBe(1);
      expect(track.evaluate(1.5)).toBe(3);
      expect(track.derivative(0.5)).toBe(2);
      expect(track.derivative(2)).toBe(2); // endTime: the last segment's left limit
      expect([track.startTime, track.endTime]).toEqual([0, 2]);
    });

    it('holds the left value on a constant segment and jumps at the next key', () => {
      const track = createTrack([{ time: 0, value: 1, interpolation: 'constant' }, { time: 1, value: 5, interpolation: 'constant' }, { time: 2, value: -3 }]);
      expect(track.evaluate(0)).toBe(1);
      expect(track.evaluate(0.999999)).toBe(1);
      expect(track.evaluate(1)).toBe(5);
      expect(track.evaluate(1.5)).toBe(5);
      expect(track.evaluate(2)).toBe(-3);
      expect(track.derivative(0.5)).toBe(0);
    });

    it('holds the first and last value outside the keys, with derivative 0', () => {
      const track = createTrack([{ time: 1, value: 2, interpolation: 'linear' }, { time: 3, value: 6 }]);
      expect(track.evaluate(-100)).toBe(2);
      expect(track.evaluate(-Infinity)).toBe(2);
      expect(track.evaluate(3.0001)).toBe(6);
      expect(track.evaluate(Infinity)).toBe(6);
      expect(track.derivative(0.999)).toBe(0);
      expect(track.derivative(3.001)).toBe(0);
    });

    it('is a constant with one key', () => {
      const track = createTrack([{ time: 4, value: 7 }]);
      for (const t of [-1, 4, 9]) {
        expect(track.evaluate(t)).toBe(7);
        expect(track.derivative(t)).toBe(0);
      }
      expect([track.startTime, track.endTime]).toEqual([4, 4]);
      expect(track.keys[0]).toEqual({ time: 4, value: 7, interpolation: 'bezier', handleType: 'auto-clamped', inHandle: [0, 0], outHandle: [0, 0] });
    });

    it('runs an auto-clamped Bezier segment at s = tau, its handles at a third (closed form)', () => {
      // (0,0), (1,1), (2,3): key 1 lies between, m = (3 - 0) / 2 = 1.5 (bound 3 |secant| = 3 not reached);
      // segment 0: V = 0, 0 (first key flat), 1 - 1.5/3 = 0.5, 1 and X(s) = s, so
      // v(t) = 3 (1-t) t^2 0.5 + t^3 = 1.5 t^2 - 0.5 t^3: v(0.5) = 0.3125, v'(0.5) = 3 (0.5) - 1.5 (0.25) = 1.125
      const track = createTrack([{ time: 0, value: 0 }, { time: 1, value: 1 }, { time: 2, value: 3 }]);
      close(track.evaluate(0.5), 0.3125);
      close(track.derivative(0.5), 1.125);
      // v'(1-) = 3 - 1.5 = 1.5 = m, the slope of the right segment at its start (C1)
      close(track.derivative(1), 1.5, 1e-14);
      close(track.derivative(1 - 1e-9), 1.5, 1e-8);
    });

    it('solves a free Bezier segment for its time (closed form at a parameter)', () => {
      // (0,0) out [0.6, 0.3], (1,1) in [-0.1, 0]: x(s) = 1.8 (1-s)^2 s + 2.7 (1-s) s^2 + s^3,
      // at s = 0.5: 0.225 + 0.3375 + 0.125 = 0.6875; v(s) = 0.9 (1-s)^2 s + 3 (1-s) s^2 + s^3 = 0.1125 + 0.375 + 0.125
      const track = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [0.6, 0.3] },
        { time: 1, value: 1, handleType: 'free', inHandle: [-0.1, 0] },
      ]);
      close(track.evaluate(0.6875), 0.6125, 1e-15);
      // dv/dt = v'(s) / x'(s); x'(0.5) = 3 (0.25 (0.6) + 2 (0.25) (0.3) + 0.25 (0.1)) = 0.975,
      // v'(0.5) = 3 (0.25 (0.3) + 0.5 (0.7) + 0.25 (0)) = 1.275
      close(track.derivative(0.6875), 1.275 / 0.975, 1e-14);
    });

    it('scales an overlong pair of handles into the span, slopes kept (correct_bezpart), and reports them unscaled', () => {
      // span 1, out [3, 3], in [-1, 0]: dt sum 4, scaled by 1/4 to out [0.75, 0.75], in [-0.25, 0]:
      // u1 = u2 = 0.75. At s = 0.5: x = 3 (0.25)(0.5)(0.75) + 3 (0.5)(0.25)(0.75) + 0.125 = 0.6875,
      // v = 3 (0.25)(0.5)(0.75) + 3 (0.5)(0.25)(1) + 0.125 = 0.78125
      const track = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [3, 3] },
        { time: 1, value: 1, handleType: 'free', inHandle: [-1, 0] },
      ]);
      close(track.evaluate(0.6875), 0.78125, 1e-15);
      expect(track.keys[0]!.outHandle).toEqual([3, 3]);
      expect(track.keys[1]!.inHandle).toEqual([-1, 0]);
      close(track.derivative(0), 1); // the out handle's slope, 3 / 3
    });

    it('has a finite derivative at an end whose handle has length 0, and +-Infinity at a vertical one', () => {
      // out [0, 0], in [-0.5, 0]: u1 = 0, u2 = 0.5, V = 0, 0, 1, 1; x(s) = 1.5 s^2 - 0.5 s^3 and
      // v(s) = 3 s^2 - 2 s^3, so dv/dt -> 6 s / 3 s = 2 as s -> 0 (the limit e / b = 1 / 0.5)
      const zero = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [0, 0] },
        { time: 1, value: 1, handleType: 'free', inHandle: [-0.5, 0] },
      ]);
      expect(zero.derivative(0)).toBe(2);
      close(zero.derivative(1e-10), 2, 1e-4);
      // the mirror image at s = 1: out [0.5, 0], in [0, 0]: u1 = 0.5, u2 = 1, V = 0, 0, 1, 1,
      // dv/dt -> e / b = 1 / 0.5 = 2
      const end = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [0.5, 0] },
        { time: 1, value: 1, handleType: 'free', inHandle: [0, 0] },
      ]);
      expect(end.derivative(1)).toBe(2);
      const vertical = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [0, 1] },
        { time: 1, value: 1, handleType: 'free', inHandle: [0, 0] },
      ]);
      expect(vertical.derivative(0)).toBe(Infinity);
      expect(Number.isFinite(vertical.derivative(1e-12))).toBe(true);
      expect(vertical.derivative(1e-12)).toBeGreaterThan(1e5);
    });
  });

  describe('sampleInto', () => {
    it('gives the same values whatever order the segments are first read in (they are written when first read)', () => {
      const keys: ScalarKey[] = Array.from({ length: 40 }, (_, k) => ({
        time: k * 0.5 + (k % 3) * 0.1, value: Math.sin(k), handleType: k % 4 === 0 ? 'free' : 'auto-clamped',
        ...(k % 4 === 0 ? { inHandle: [-0.05, 0.3] as [number, number], outHandle: [0.3, -0.2] as [number, number] } : {}),
      }));
      const times = [...Array.from({ length: 400 }, (_, i) => -0.2 + i * 0.05), keys[keys.length - 1]!.time];
      const forwards = createTrack(keys).sampleInto(times, new Float64Array(times.length));
      // a fresh track read from the end back, its slopes first
      const backwards = createTrack(keys);
      const slopes = [...times].reverse().map((t) => backwards.derivative(t)).reverse();
      const reversed = backwards.sampleInto([...times].reverse(), new Float64Array(times.length)).reverse();
      expect(Array.from(reversed)).toEqual(Array.from(forwards));
      const read = createTrack(keys);
      read.sampleInto(times, new Float64Array(times.length));
      expect(slopes).toEqual(times.map((t) => read.derivative(t)));
      expect(forwards.some((v, i) => v !== forwards[0] && i > 0)).toBe(true);
    });

    it('writes evaluate at each time into out and returns it', () => {
      const track = createTrack([{ time: 0, value: 0 }, { time: 1, value: 2 }, { time: 3, value: -1 }]);
      const times = [2, -1, 0.5, 3, 1, 0.25];
      const out = new Float64Array(8).fill(9);
      expect(track.sampleInto(times, out)).toBe(out);
      expect(Array.from(out)).toEqual([...times.map((t) => track.evaluate(t)), 9, 9]);
    });
  });

  describe('segmentInto', () => {
    // de Casteljau on the four (time, value) points: an evaluation independent of the track's own
    const bezier = (p: Float64Array, s: number, d: 0 | 1) => {
      const r = 1 - s;
      return r * r * r * p[d]! + 3 * r * r * s * p[2 + d]! + 3 * r * s * s * p[4 + d]! + s * s * s * p[6 + d]!;
    };

    it('gives the Bezier the track follows, an overlong pair scaled into its segment', () => {
      const keys: ScalarKey[] = [
        { time: 0, value: 0, handleType: 'free', outHandle: [0.8, 2] },      // overlong with the next in handle: scaled
        { time: 1, value: 1, handleType: 'free', inHandle: [-0.9, 1], outHandle: [0.1, -0.5] },
        { time: 3, value: -1 },
        { time: 4, value: 2, interpolation: 'linear' },
        { time: 5, value: 0, interpolation: 'constant' },
        { time: 6, value: 3 },
      ];
      const track = createTrack(keys);
      const out = new Float64Array(8);
      for (let k = 0; k < keys.length - 1; k++) {
        const p = track.segmentInto(k, out);
        expect([p[0], p[6]]).toEqual([keys[k]!.time, keys[k + 1]!.time]);
        // time never runs backwards inside: t0 <= t1 <= t2 <= t3
        expect(p[0]! <= p[2]! && p[2]! <= p[4]! && p[4]! <= p[6]!).toBe(true);
        if (keys[k]!.interpolation === 'constant') {
          expect(Array.from(p.filter((_, i) => i % 2 === 1))).toEqual([0, 0, 0, 0]);
          continue;
        }
        expect([p[1], p[7]]).toEqual([keys[k]!.value, keys[k + 1]!.value]);
        for (let s = 0.05; s < 1; s += 0.1) close(track.evaluate(bezier(p, s, 0)), bezier(p, s, 1), 1e-9);
      }
      // the first pair: out 0.8 + in 0.9 > the span 1, both scaled by 1 / 1.7 (Blender's correction), so they meet at 0.8 / 1.7
      const first = track.segmentInto(0, out);
      close(first[2]!, 0.8 / 1.7, 1e-12);
      close(first[4]!, 0.8 / 1.7, 1e-12);
      close(first[3]!, 2 / 1.7, 1e-12);
    });

    it('refuses a segment that is not there and an out too short', () => {
      const track = createTrack([{ time: 0, value: 0 }, { time: 1, value: 1 }]);
      expectInvalidInput(() => track.segmentInto(1, new Float64Array(8)), 'k');
      expectInvalidInput(() => track.segmentInto(0.5, new Float64Array(8)), 'k');
      expectInvalidInput(() => track.segmentInto(0, new Float64Array(4)), 'out');
    });
  });

  describe('createTrack (refusals)', () => {
    it('refuses no keys, keys that are not an array and a key that is not an object', () => {
      expectInvalidInput(() => createTrack([]), 'keys');
      expectInvalidInput(() => createTrack(undefined as unknown as ScalarKey[]), 'keys');
      expectInvalidInput(() => createTrack([ok[0]!, null as unknown as ScalarKey]), 'keys[1]');
    });

    it('refuses unsorted keys and two keys at one time, naming the later key', () => {
      expectInvalidInput(() => createTrack(withKey(2, { time: 0.5 })), 'keys[2].time');
      expectInvalidInput(() => createTrack(withKey(1, { time: 0 })), 'keys[1].time');
    });

    it('refuses NaN and infinite times and values', () => {
      expectInvalidInput(() => createTrack(withKey(1, { time: NaN })), 'keys[1].time');
      expectInvalidInput(() => createTrack(withKey(2, { time: Infinity })), 'keys[2].time');
      expectInvalidInput(() => createTrack(withKey(0, { value: NaN })), 'keys[0].value');
      expectInvalidInput(() => createTrack(withKey(1, { value: -Infinity })), 'keys[1].value');
      expectInvalidInput(() => createTrack(withKey(1, { value: '1' })), 'keys[1].value');
    });

    it('refuses unknown interpolation and handle type names', () => {
      expectInvalidInput(() => createTrack(withKey(0, { interpolation: 'cubic' })), 'keys[0].interpolation');
      expectInvalidInput(() => createTrack(withKey(2, { handleType: 'smooth' })), 'keys[2].handleType');
    });

    it('refuses handles that are not two finite numbers', () => {
      expectInvalidInput(() => createTrack(withKey(1, { handleType: 'free', outHandle: [NaN, 0] })), 'keys[1].outHandle');
      expectInvalidInput(() => createTrack(withKey(1, { inHandle: [0, Infinity] })), 'keys[1].inHandle');
      expectInvalidInput(() => createTrack(withKey(0, { outHandle: [1, 2, 3] })), 'keys[0].outHandle');
      expectInvalidInput(() => createTrack(withKey(0, { inHandle: 5 })), 'keys[0].inHandle');
    });

    it('refuses keys whose segment overflows a double', () => {
      expectInvalidInput(() => createTrack([{ time: -1e308, value: 0 }, { time: 1e308, value: 1 }]), 'keys[1].time');
      // 1 / 5e-324 overflows: a segment keeps the inverse of its span
      expectInvalidInput(() => createTrack([{ time: 0, value: 0 }, { time: 5e-324, value: 1 }]), 'keys[1].time');
      expect(createTrack([{ time: 0, value: 0, interpolation: 'linear' }, { time: 1e-300, value: 1 }]).evaluate(5e-301)).toBeCloseTo(0.5, 15);
      expectInvalidInput(() => createTrack([
        { time: 0, value: 1e308, handleType: 'free', outHandle: [0.3, 1e308] }, { time: 1, value: -1e308 },
      ]), 'keys[0]');
    });

  });

  describe('evaluate, derivative and sampleInto (refusals)', () => {
    it('refuse a time that is not a number, naming it, and an out too short', () => {
      const track = createTrack(ok);
      expectInvalidInput(() => track.evaluate(NaN), 'time');
      expectInvalidInput(() => track.derivative(undefined as unknown as number), 'time');
      expectInvalidInput(() => track.sampleInto([0, 1, NaN], new Float64Array(3)), 'times[2]');
      expectInvalidInput(() => track.sampleInto([0, 1, 2], new Float64Array(2)), 'out');
      expectInvalidInput(() => track.sampleInto([0], [0] as unknown as Float64Array), 'out');
    });
  });
});
