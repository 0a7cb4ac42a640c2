import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTrack, createVec3Track, trackToGltfSampler, tracksToCsv, type GltfSampler, type ScalarKey, type Track } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';

/**
 * The test's own glTF sampler, from the glTF 2.0 specification (Appendix C): clamped to the
 * first / last key outside the input; STEP the previous key's value; LINEAR the lerp;
 * CUBICSPLINE with t_d = t_k+1 - t_k, s = (t - t_k) / t_d, output per key (a_k, v_k, b_k):
 *   (2s^3 - 3s^2 + 1) v_k + t_d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + t_d (s^3 - s^2) a_k+1.
 */
function sampleGltf(sampler: GltfSampler, time: number, component = 0, size = 1): number {
  const { input, output, interpolation } = sampler;
  const n = input.length;
  const value = (k: number) => (interpolation === 'CUBICSPLINE' ? output[(3 * k + 1) * size + component]! : output[k * size + component]!);
  if (time <= input[0]!) return value(0);
  if (time >= input[n - 1]!) return value(n - 1);
  let k = 0;
  while (input[k + 1]! <= time) k++;
  const td = input[k + 1]! - input[k]!, s = (time - input[k]!) / td;
  if (interpolation === 'STEP') return value(k);
  if (interpolation === 'LINEAR') return value(k) + s * (value(k + 1) - value(k));
  const b = output[(3 * k + 2) * size + component]!, a = output[(3 * (k + 1)) * size + component]!;
  return (2 * s ** 3 - 3 * s ** 2 + 1) * value(k) + td * (s ** 3 - 2 * s ** 2 + s) * b + (-2 * s ** 3 + 3 * s ** 2) * value(k + 1) + td * (s ** 3 - s ** 2) * a;
}

/** The largest |glTF - track| at `count` times spread over the keys and a little beyond. */
function worstDifference(sampler: GltfSampler, evaluate: (t: number) => number, start: number, end: number, count = 2000, component = 0, size = 1): number {
  let worst = 0;
  for (let i = 0; i <= count; i++) {
    const t = start - 0.1 + ((end - start + 0.2) * i) / count;
    worst = Math.max(worst, Math.abs(sampleGltf(sampler, t, component, size) - evaluate(t)));
  }
  return worst;
}

/** float32 keeps 24 bits: a value rounds by 6e-8 of itself, a time likewise, moving the value by |slope| times that. */
function float32Tolerance(track: Track): number {
  let value = 0, slope = 0, time = 0;
  for (const k of track.keys) [value, time] = [Math.max(value, Math.abs(k.value)), Math.max(time, Math.abs(k.time))];
  for (let i = 0; i <= 1000; i++) slope = Math.max(slope, Math.abs(track.derivative(track.startTime + ((track.endTime - track.startTime) * i) / 1000)));
  return 4 * 2 ** -24 * (value + slope * time) + 1e-12;
}

const walk = (values: number[], patch: Partial<ScalarKey> = {}): ScalarKey[] => values.map((value, i) => ({ time: i * 0.75, value, ...patch }));

describe('keyframes/export', () => {
  describe('trackToGltfSampler', () => {
    it('writes STEP for a constant track, jumping at each key as the track does', () => {
      const track = createTrack(walk([1, 5, -3], { interpolation: 'constant' }));
      const sampler = trackToGltfSampler(track, 30);
      expect(sampler.interpolation).toBe('STEP');
      expect(Array.from(sampler.input)).toEqual([0, 0.75, 1.5]);
      expect(Array.from(sampler.output)).toEqual([1, 5, -3]);
      expect(worstDifference(sampler, (t) => track.evaluate(t), 0, 1.5)).toBe(0);
    });

    it('writes LINEAR for a linear track', () => {
      const track = createTrack(walk([0, 2, 1, 4], { interpolation: 'linear' }));
      const sampler = trackToGltfSampler(track, 30);
      expect([sampler.interpolation, sampler.baked]).toEqual(['LINEAR', false]);
      expect(Array.from(sampler.output)).toEqual([0, 2, 1, 4]);
      expect(worstDifference(sampler, (t) => track.evaluate(t), 0, 2.25)).toBeLessThanOrEqual(float32Tolerance(track));
    });

    it('converts handles at a third to CUBICSPLINE tangents, the handle slope in value per second', () => {
      // (0, 0) out [1/3, 1/3] to (1, 1) in [-1/3, 0]: b_0 = 3 (1/3) / 1 = 1, a_1 = -3 (0) / 1 = 0
      const track = createTrack([
        { time: 0, value: 0, handleType: 'free', outHandle: [1 / 3, 1 / 3] },
        { time: 1, value: 1, handleType: 'free', inHandle: [-1 / 3, 0] },
      ]);
      const sampler = trackToGltfSampler(track, 24);
      expect(sampler.interpolation).toBe('CUBICSPLINE');
      // per key (in-tangent, value, out-tangent); the first in and last out are unused
      expect(Array.from(sampler.output)).toEqual([0, 0, 1, 0, 1, 0]);
      // at s = 1/2: h01 = -2/8 + 3/4 = 1/2 and h10 b_0 = (1/8 - 2/4 + 1/2) 1 = 1/8, so 5/8; the Bezier of
      // control values 0, 1/3, 1, 1 there: (0 + 3 (1/3) + 3 (1) + 1) / 8 = 5/8
      expect(sampleGltf(sampler, 0.5)).toBeCloseTo(0.625, 7);
      expect(track.evaluate(0.5)).toBeCloseTo(0.625, 14);
    });

    it('agrees with the track wherever it converts (auto-clamped, auto, vector, mixed with linear), to float32', () => {
      fc.assert(fc.property(
        fc.array(fc.double({ min: -5, max: 5, noNaN: true }), { minLength: 2, maxLength: 12 }),
        fc.array(fc.double({ min: 0.1, max: 2, noNaN: true }), { minLength: 12, maxLength: 12 }),
        fc.constantFrom('auto-clamped', 'auto', 'vector'),
        fc.array(fc.constantFrom('bezier', 'linear'), { minLength: 12, maxLength: 12 }),
        (values, gaps, handleType, interpolations) => {
          let time = 0;
          const keys = values.map((value, i): ScalarKey => ({ time: (time += gaps[i]!), value, handleType, interpolation: interpolations[i] }));
          const track = createTrack(keys);
          const sampler = trackToGltfSampler(track, 30);
          const linear = keys.slice(0, -1).every((k) => k.interpolation === 'linear');
          expect(sampler.interpolation).toBe(linear ? 'LINEAR' : 'CUBICSPLINE');
          expect(sampler.baked).toBe(false);
          expect(worstDifference(sampler, (t) => track.evaluate(t), track.startTime, track.endTime, 500)).toBeLessThanOrEqual(float32Tolerance(track));
        }), seeded(100));
    });

    it('bakes free handles off the thirds at the frame rate, within h^2/8 max |v\'\'|', () => {
      fc.assert(fc.property(fc.array(fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: 0.1, max: 0.3, noNaN: true })), { minLength: 2, maxLength: 8 }), (spec) => {
        // keys 0.71 s apart, off the 30 fps frames; handles of 0.1 to 0.3 of 0.71 in time, never a third
        const track = createTrack(spec.map(([value, a], i) => ({ time: 0.71 * i, value, handleType: 'free', inHandle: [-0.71 * a, a * value], outHandle: [0.71 * a, -a * value] })));
        const fps = 30, h = 1 / fps;
        const sampler = trackToGltfSampler(track, fps);
        expect([sampler.interpolation, sampler.baked]).toEqual(['LINEAR', true]);
        // every key time is an input time: the keys themselves are kept
        for (const k of track.keys) expect(Array.from(sampler.input)).toContain(Math.fround(k.time));
        // |v''| bounded by second differences on a grid 10 times finer than the frames, doubled for what falls between
        let curvature = 0;
        const d = h / 10;
        for (let t = d; t < track.endTime - d; t += d) curvature = Math.max(curvature, Math.abs(track.evaluate(t + d) - 2 * track.evaluate(t) + track.evaluate(t - d)) / (d * d));
        const bound = (h * h / 8) * 2 * curvature + float32Tolerance(track);
        expect(worstDifference(sampler, (t) => track.evaluate(t), 0, track.endTime, 3000)).toBeLessThanOrEqual(bound);
      }), seeded(50));
    });

    it('bakes a handle just off a third (0.34 of its interval), as the track then solves its time', () => {
      const track = createTrack([{ time: 0, value: 0, handleType: 'free', outHandle: [0.34, 1] }, { time: 1, value: 1 }]);
      expect(trackToGltfSampler(track, 30).baked).toBe(true);
    });

    it('bakes a constant jump beside a Bezier segment (no Hermite holds the jump)', () => {
      const track = createTrack([{ time: 0, value: 0, interpolation: 'constant' }, { time: 1, value: 2 }, { time: 2, value: 0 }]);
      const sampler = trackToGltfSampler(track, 10);
      expect(sampler.baked).toBe(true);
      // 21 frames 0, 0.1, .., 2, the key times among them
      expect(sampler.input.length).toBe(21);
      expect(sampleGltf(sampler, Math.fround(0.9))).toBe(0); // at the frame itself (0.9 in double is a little past its float32)
      expect(sampleGltf(sampler, 1)).toBe(2);
    });

    it('writes a vec3 track three numbers a key, CUBICSPLINE in glTF\'s (a, v, b) layout', () => {
      const track = createVec3Track([{ time: 0, value: [0, 1, 2] }, { time: 1, value: [3, -1, 2] }, { time: 3, value: [1, 1, 0] }]);
      const sampler = trackToGltfSampler(track, 30);
      expect(sampler.interpolation).toBe('CUBICSPLINE');
      expect(sampler.output.length).toBe(3 * 3 * 3);
      expect(Array.from(sampler.output.subarray(3, 6))).toEqual([0, 1, 2]); // key 0's value after its in-tangent
      for (let d = 0; d < 3; d++) {
        const component = track.components[d]!;
        expect(worstDifference(sampler, (t) => component.evaluate(t), 0, 3, 600, d, 3)).toBeLessThanOrEqual(float32Tolerance(component));
      }
    });

    it('writes one key as STEP and refuses a bad frame rate', () => {
      expect(trackToGltfSampler(createTrack([{ time: 2, value: 7 }]), 30)).toEqual({ interpolation: 'STEP', input: Float32Array.of(2), output: Float32Array.of(7), baked: false });
      const track = createTrack([{ time: 0, value: 0 }, { time: 1, value: 1 }]);
      for (const fps of [0, -1, NaN, Infinity]) expectInvalidInput(() => trackToGltfSampler(track, fps), 'fps');
      const free = createTrack([{ time: 0, value: 0, handleType: 'free', outHandle: [0.1, 0] }, { time: 1e6, value: 1 }]);
      expectInvalidInput(() => trackToGltfSampler(free, 1000), 'fps'); // 1e9 frames
    });
  });

  describe('tracksToCsv', () => {
    it('samples every frame of every track, a vec3 track in three columns', () => {
      // v = 2 t on [0, 1] at 2 fps: 0, 1, 2; the vec3 holds its one key
      const line = createTrack([{ time: 0, value: 0, interpolation: 'linear' }, { time: 1, value: 2 }]);
      const still = createVec3Track([{ time: 0.5, value: [1, 2, 3] }]);
      expect(tracksToCsv([{ name: 'x', track: line }, { name: 'cube, "A"', track: still }], 2)).toBe(
        'time,x,"cube, ""A"".x","cube, ""A"".y","cube, ""A"".z"\n0,0,1,2,3\n0.5,1,1,2,3\n1,2,1,2,3\n');
      expect(tracksToCsv([{ name: 'x', track: line }], 4, { start: 0.5, end: 1 })).toBe('time,x\n0.5,1\n0.75,1.5\n1,2\n');
    });

    it('refuses no columns, a column without a track and a bad range', () => {
      const line = createTrack([{ time: 0, value: 0 }, { time: 1, value: 2 }]);
      expectInvalidInput(() => tracksToCsv([], 30), 'columns');
      expectInvalidInput(() => tracksToCsv([{ name: 'a' } as never], 30), 'columns[0]');
      expectInvalidInput(() => tracksToCsv([{ name: 'a', track: line }], 0), 'fps');
      expectInvalidInput(() => tracksToCsv([{ name: 'a', track: line }], 30, { start: 1, end: 0 }), 'end');
    });
  });
});
