import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTrack, type Track } from '../../../src/engine/index';
import { seeded } from '../../helpers/seeded';
import { keyList, referenceValue, sampleTimes, valueScale } from './reference';

/**
 * One-sided derivative at a key from inside one segment: the five-point one-sided
 * difference of evaluate, (-25 f(t) + 48 f(t+h) - 36 f(t+2h) + 16 f(t+3h) - 3 f(t+4h)) / 12h
 * with h < 0 for the left side, exact for quartics. f(t) is the segment's own limit
 * (evaluate at a key belongs to the right segment; from the left the curve's value there
 * is the same, the track being continuous at Bezier keys).
 */
function oneSided(track: Track, t: number, h: number): number {
  const w = [-25, 48, -36, 16, -3];
  return w.reduce((sum, wk, k) => sum + wk * track.evaluate(t + k * h), 0) / (12 * h);
}

/**
 * The largest mismatch of the left and right derivative at the interior keys, relative to
 * 1 + |slope|: from derivative() just left of the key and at it, or from one-sided
 * differences, each taken at h and h/2 so that the change between the two (an estimate of
 * the truncation error, which short or steep handles make large) is allowed for. A corner
 * still shows: each side is smooth, so its estimate stays small while the sides disagree.
 */
function worstJoin(track: Track, useDerivative: boolean): number {
  const keys = track.keys;
  let worst = 0;
  for (let i = 1; i + 1 < keys.length; i++) {
    const key = keys[i]!, t = key.time;
    // the curve bends on the time scale of the handles, so steps are fractions of the shortest
    const scale = Math.min(t - keys[i - 1]!.time, keys[i + 1]!.time - t, -key.inHandle[0], key.outHandle[0]);
    let mismatch: number, right: number;
    if (useDerivative) {
      right = track.derivative(t);
      mismatch = Math.abs(track.derivative(t - 1e-12 * scale) - right);
    } else {
      const h = 1e-4 * scale;
      const l1 = oneSided(track, t, -h), l2 = oneSided(track, t, -h / 2);
      const r1 = oneSided(track, t, h), r2 = oneSided(track, t, h / 2);
      right = r2;
      mismatch = Math.max(0, Math.abs(l2 - r2) - 2 * (Math.abs(l1 - l2) + Math.abs(r1 - r2)));
    }
    worst = Math.max(worst, mismatch / (1 + Math.abs(right)));
  }
  return worst;
}

describe('keyframes/track (properties)', () => {
  describe('evaluate', () => {
    it('passes through its keys, exactly, whatever the types and handles (property)', () => {
      fc.assert(fc.property(keyList({ missingHandles: true }), (keys) => {
        const track = createTrack(keys);
        for (const k of keys) expect(track.evaluate(k.time)).toBe(k.value);
      }), seeded());
    });

    it('never has tau past 1 inside a segment, the product it takes without a clamp (property)', () => {
      // t - t_a <= span by rounding's monotonicity, and |span RN(1 / span) - 1| <= 2^-53, which rounds to at most 1
      fc.assert(fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.double({ min: 1e-9, max: 1e6, noNaN: true }), (ta, span) => {
        const tb = ta + span;
        if (!(tb > ta)) return;
        const below = tb - Math.max(Math.abs(tb) * Number.EPSILON, Number.MIN_VALUE);
        for (const t of [below, tb - (tb - ta) * 1e-16, (ta + tb) / 2]) if (t >= ta && t < tb) expect((t - ta) * (1 / (tb - ta))).toBeLessThanOrEqual(1);
      }), seeded(2000));
    });

    it('never overshoots a key with auto-clamped keys: every segment within [min(va, vb), max(va, vb)] (property)', () => {
      fc.assert(fc.property(keyList({ minLength: 2, maxLength: 10, handleTypes: ['auto-clamped'], interpolations: ['bezier'] }), (keys) => {
        const track = createTrack(keys);
        const outside: string[] = [];
        for (let k = 0; k + 1 < keys.length; k++) {
          const a = keys[k]!, b = keys[k + 1]!;
          const lo = Math.min(a.value, b.value), hi = Math.max(a.value, b.value);
          for (let j = 0; j <= 200; j++) {
            // min: a + (b - a) may round past b, into the next segment
            const v = track.evaluate(Math.min(b.time, a.time + ((b.time - a.time) * j) / 200));
            // no tolerance: the control values lie within in exact arithmetic and the engine keeps rounding inside
            if (!(v >= lo && v <= hi)) outside.push(`segment ${k}: ${v} outside [${lo}, ${hi}]`);
          }
        }
        expect(outside).toEqual([]);
      }), seeded());
    });

    it('is the independent 2D Bezier solve of its reported keys, overlong and wrong-way handles included (property)', () => {
      fc.assert(fc.property(keyList({ minLength: 2, missingHandles: true }), fc.double({ min: 0, max: 1, noNaN: true }), (keys, f) => {
        const track = createTrack(keys);
        const scale = valueScale(track.keys);
        const times = sampleTimes(track);
        times.push(track.startTime + f * (track.endTime - track.startTime));
        for (const t of times) {
          const expected = referenceValue(track.keys, t), actual = track.evaluate(t);
          expect(Math.abs(actual - expected), `at ${t}: ${actual} vs ${expected}`).toBeLessThanOrEqual(1e-12 * scale);
        }
      }), seeded());
    });

    it('gives the same numbers in order and in random order (the cached segment changes nothing) (property)', () => {
      fc.assert(fc.property(keyList({ minLength: 2, maxLength: 12 }), fc.array(fc.double({ min: -2, max: 40, noNaN: true }), { minLength: 1, maxLength: 60 }), (keys, randomTimes) => {
        const ordered = sampleTimes(createTrack(keys), 25);
        const inOrder = createTrack(keys), shuffled = createTrack(keys);
        const forward = ordered.map((t) => inOrder.evaluate(t));
        // the other track sees the times in random order first, then the ordered ones backwards
        for (const t of randomTimes) shuffled.evaluate(t);
        for (let i = ordered.length - 1; i >= 0; i--) expect(shuffled.evaluate(ordered[i]!)).toBe(forward[i]);
        for (const t of randomTimes) expect(inOrder.evaluate(t)).toBe(createTrack(keys).evaluate(t));
      }), seeded());
    });
    it('finds the segment in any order on evenly spaced keys (the first probe) and on clustered ones (bisection) (property)', () => {
      const times = fc.array(fc.double({ min: -1, max: 30, noNaN: true }), { minLength: 1, maxLength: 80 });
      fc.assert(fc.property(keyList({ minLength: 5, maxLength: 12 }), fc.boolean(), times, (keys, even, randomTimes) => {
        // even: one key a frame of 1/24 s; else gaps doubling from key to key after a cluster
        // of three keys 1e-3 s apart, so that the even probe mostly lands on the wrong segment
        const spaced = keys.map((k, i) => ({ ...k, time: even ? i / 24 : i < 3 ? i * 1e-3 : 2 ** i }));
        const track = createTrack(spaced);
        const scale = valueScale(track.keys);
        const span = track.endTime - track.startTime;
        for (const r of randomTimes) {
          const t = track.startTime + (r / 30) * span;
          expect(Math.abs(track.evaluate(t) - referenceValue(track.keys, t)), `at ${t}`).toBeLessThanOrEqual(1e-12 * scale);
        }
      }), seeded());
    });
  });

  describe('sampleInto', () => {
    it('equals evaluate at each time (property)', () => {
      fc.assert(fc.property(keyList({ missingHandles: true }), fc.array(fc.double({ min: -2, max: 30, noNaN: true }), { maxLength: 50 }), (keys, times) => {
        const track = createTrack(keys);
        const out = track.sampleInto(times, new Float64Array(times.length));
        const reference = createTrack(keys);
        times.forEach((t, i) => expect(out[i]).toBe(reference.evaluate(t)));
      }), seeded());
    });
  });

  describe('derivative', () => {
    // handles between 0.05 and 1.5 of their interval: overlong pairs are scaled, but no handle is vertical
    const smooth = keyList({ minLength: 2, handleDt: [0.05, 1.5], interpolations: ['bezier', 'linear'] });

    it('matches central differences of evaluate inside every segment (property)', () => {
      fc.assert(fc.property(smooth, fc.double({ min: 0.05, max: 0.95, noNaN: true }), (keys, f) => {
        const track = createTrack(keys);
        const scale = valueScale(track.keys);
        for (let k = 0; k + 1 < keys.length; k++) {
          const a = keys[k]!.time, span = keys[k + 1]!.time - a, t = a + f * span, h = 1e-3 * span;
          // (f(t-2h) - 8 f(t-h) + 8 f(t+h) - f(t+2h)) / 12h: truncation h^4 f^(5) / 30
          const e = (x: number) => track.evaluate(x);
          const central = (e(t - 2 * h) - 8 * e(t - h) + 8 * e(t + h) - e(t + 2 * h)) / (12 * h);
          const d = track.derivative(t);
          expect(Math.abs(d - central), `segment ${k} at ${t}: ${d} vs ${central}`).toBeLessThanOrEqual(1e-6 * (scale / span + Math.abs(d)));
        }
      }), seeded());
    });

    it('is continuous (C1) at auto, auto-clamped and aligned keys: left and right limits agree (property)', () => {
      const keys = keyList({ minLength: 3, handleTypes: ['auto', 'auto-clamped', 'aligned'], interpolations: ['bezier'], handleDt: [0.05, 1.5], missingHandles: true });
      fc.assert(fc.property(keys, (ks) => {
        const track = createTrack(ks);
        expect(worstJoin(track, true)).toBeLessThan(1e-6);
        expect(worstJoin(track, false)).toBeLessThan(1e-6);
      }), seeded());
    });

    it('finds the corner at a vector key with the same check (the C1 test can fail)', () => {
      // (0,0), (1,3), (3,0), vector: slope 3 on the left of key 1, -1.5 on the right
      const track = createTrack([[0, 0], [1, 3], [3, 0]].map(([time, value]) => ({ time: time!, value: value!, handleType: 'vector' as const })));
      expect(worstJoin(track, true)).toBeGreaterThan(1);
      expect(worstJoin(track, false)).toBeGreaterThan(1);
    });
  });
});
