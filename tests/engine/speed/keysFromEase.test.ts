import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  distanceKeysFromEase, distanceTimeCurve, easeConstantAcceleration, easeCubic, easeLinear, easeSine, easeSinePiecewise,
  speedCurve, type SpeedCurve,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';

/** Dense check times: 20000 steps, 10 times finer than the search's samples. */
const DENSE = 20000;

interface Motion {
  /** max v over the dense times, of the ease */
  peak: number;
  /** (max v of the curve - max v of the ease) / max v of the ease */
  peakError: number;
  /** max |v - v_ease| / peak */
  velocityError: number;
  /** times where s went back or v < 0 */
  backwards: number;
}

function compare(ease: SpeedCurve, curve: SpeedCurve): Motion {
  let peak = 0, curvePeak = 0, worst = 0, backwards = 0, previous = 0;
  for (let i = 0; i <= DENSE; i++) {
    const t = i / DENSE;
    const v = ease.velocity(t), w = curve.velocity(t), s = curve(t);
    peak = Math.max(peak, v);
    curvePeak = Math.max(curvePeak, w);
    worst = Math.max(worst, Math.abs(w - v));
    if (s < previous || !(w >= 0)) backwards++;
    previous = s;
  }
  return { peak, peakError: (curvePeak - peak) / peak, velocityError: worst / peak, backwards };
}

/** One-sided d2s/dt2: the curve's speed is a quadratic on each piece, so a 1e-7 difference is exact to ~1e-6. */
function acceleration(f: (t: number) => number, t: number, side: 1 | -1): number {
  return (side * (f(t + side * 1e-7) - f(t))) / 1e-7;
}

/**
 * The corner metric: at each interior key, the jump in acceleration d2s/dt2 beyond the
 * ease's own jump there (the ease may have corners of its own), times w, the shorter of
 * the two key intervals, over 16 peak speeds. That is how far the corner stands out of the
 * best single smooth curve across the key: a corner (jump / 2) |x| on [-w, w] is
 * (jump / 2) w / 8 from its best quadratic (the best quadratic to |x| on [-1, 1] is
 * x^2 + 1/8, off by 1/8), here as a fraction of the speed plot's height (the peak speed).
 * Under 0.01 it is under a pixel on the editor's 80 px speed plot.
 */
function cornerHeight(ease: SpeedCurve, curve: SpeedCurve, times: readonly number[], peak: number): number {
  let worst = 0;
  for (let k = 1; k < times.length - 1; k++) {
    const t = times[k]!;
    const jump = acceleration(curve.velocity, t, 1) - acceleration(curve.velocity, t, -1);
    const own = acceleration(ease.velocity, t, 1) - acceleration(ease.velocity, t, -1);
    const w = Math.min(t - times[k - 1]!, times[k + 1]! - t);
    worst = Math.max(worst, (Math.abs(jump - own) * w) / (16 * peak));
  }
  return worst;
}

/** The editor's presets, with how many keys each may take (the animator edits them by hand). */
const PRESETS: readonly { name: string; ease: SpeedCurve; keys: number }[] = [
  { name: 'easeLinear()', ease: easeLinear(), keys: 2 },
  { name: 'easeSine()', ease: easeSine(), keys: 8 },
  { name: 'easeSinePiecewise(0.2, 0.8)', ease: easeSinePiecewise(0.2, 0.8), keys: 12 },
  { name: 'easeSinePiecewise(0.3, 0.6)', ease: easeSinePiecewise(0.3, 0.6), keys: 12 },
  { name: 'easeSinePiecewise(0.5, 0.5)', ease: easeSinePiecewise(0.5, 0.5), keys: 8 },
  { name: 'easeSinePiecewise(0, 0.6)', ease: easeSinePiecewise(0, 0.6), keys: 8 },
  { name: 'easeSinePiecewise(0.3, 1)', ease: easeSinePiecewise(0.3, 1), keys: 8 },
  { name: 'easeSinePiecewise(0.15, 0.85)', ease: easeSinePiecewise(0.15, 0.85), keys: 12 },
  { name: 'easeSinePiecewise(0.1, 0.9)', ease: easeSinePiecewise(0.1, 0.9), keys: 14 },
  { name: 'easeSinePiecewise(0, 1)', ease: easeSinePiecewise(0, 1), keys: 2 },
  { name: 'easeCubic()', ease: easeCubic(), keys: 2 },
  { name: 'easeConstantAcceleration(0.3, 0.6)', ease: easeConstantAcceleration(0.3, 0.6), keys: 8 },
  { name: 'easeConstantAcceleration(0.5, 0.5)', ease: easeConstantAcceleration(0.5, 0.5), keys: 8 },
  { name: 'easeConstantAcceleration(0.2, 0.8)', ease: easeConstantAcceleration(0.2, 0.8), keys: 10 },
  { name: 'easeConstantAcceleration(0.15, 0.85)', ease: easeConstantAcceleration(0.15, 0.85), keys: 10 },
  { name: 'easeConstantAcceleration(0, 0.4)', ease: easeConstantAcceleration(0, 0.4), keys: 6 },
  { name: 'easeConstantAcceleration(0.3, 1)', ease: easeConstantAcceleration(0.3, 1), keys: 6 },
  { name: 'easeConstantAcceleration(0, 1)', ease: easeConstantAcceleration(0, 1), keys: 2 },
];

describe('speed/keysFromEase', () => {
  describe('distanceKeysFromEase', () => {
    for (const { name, ease, keys: most } of PRESETS) {
      it(`gives back ${name}: ends at its speeds, peak within 1 %, speed within 1 %, no visible corner, monotone, <= ${most} keys`, () => {
        const keys = distanceKeysFromEase(ease);
        const curve = distanceTimeCurve(keys.pairs, keys);
        const times = keys.pairs.map(([t]) => t);
        expect(keys.pairs[0]).toEqual([0, 0]);
        expect(keys.pairs[keys.pairs.length - 1]).toEqual([1, 1]);
        expect(keys.pairs.length).toBeLessThanOrEqual(most);
        for (let i = 1; i < keys.pairs.length; i++) {
          const [t, s] = keys.pairs[i]!;
          expect(t - times[i - 1]!).toBeGreaterThanOrEqual(1 / 64); // the default minGap
          expect(s).toBeGreaterThanOrEqual(keys.pairs[i - 1]![1]);
          if (i < keys.pairs.length - 1) expect(Math.abs(s - ease(t))).toBeLessThan(1e-12); // keys on the ease
        }
        expect(keys.startSlope).toBe(Math.max(0, ease.velocity(0)));
        expect(keys.endSlope).toBe(Math.max(0, ease.velocity(1)));
        expect(Math.abs(curve.velocity(0) - ease.velocity(0))).toBeLessThan(1e-9);
        expect(Math.abs(curve.velocity(1) - ease.velocity(1))).toBeLessThan(1e-9);
        const motion = compare(ease, curve);
        expect(Math.abs(motion.peakError)).toBeLessThan(0.01);
        // the search samples every 1/2048; between samples the error may grow by a hair
        expect(motion.velocityError).toBeLessThan(0.0101);
        expect(Math.abs(motion.velocityError - keys.velocityError)).toBeLessThan(1e-4);
        expect(cornerHeight(ease, curve, times, motion.peak)).toBeLessThan(0.01);
        expect(motion.backwards).toBe(0);
      });
    }

    it('reproduces the linear and cubic eases exactly with their two end keys and end slopes', () => {
      // cubic: the Hermite cubic from (0, 0) to (1, 1) with slopes 0 and 0 is 3t^2 - 2t^3 itself
      for (const ease of [easeLinear(), easeCubic()]) {
        const keys = distanceKeysFromEase(ease);
        expect(keys.pairs).toEqual([[0, 0], [1, 1]]);
        const curve = distanceTimeCurve(keys.pairs, keys);
        for (const t of [0.1, 0.25, 0.5, 0.8]) {
          expect(Math.abs(curve(t) - ease(t))).toBeLessThan(1e-15);
          expect(Math.abs(curve.velocity(t) - ease.velocity(t))).toBeLessThan(1e-14);
        }
      }
    });

    it('mends issue 16: 9 equal-time samples of easeSinePiecewise(0.2, 0.8) through pchip fail every check, its keys pass', () => {
      const ease = easeSinePiecewise(0.2, 0.8);
      const times = Array.from({ length: 9 }, (_, i) => i / 8);
      const before = distanceTimeCurve(times.map((t) => [t, ease(t)]));
      const motion = compare(ease, before);
      expect(before.velocity(0)).toBeGreaterThan(0.2); // no start from rest
      expect(motion.peakError).toBeGreaterThan(0.08); // peak speed 8 % too high
      expect(motion.velocityError).toBeGreaterThan(0.2);
      expect(cornerHeight(ease, before, times, motion.peak)).toBeGreaterThan(0.05); // a corner at the keys
      const keys = distanceKeysFromEase(ease);
      const after = compare(ease, distanceTimeCurve(keys.pairs, keys));
      expect(Math.abs(after.peakError)).toBeLessThan(0.01);
      expect(after.velocityError).toBeLessThan(0.0101);
    });

    it('returns its own options for distanceTimeCurve: the same curve as passing the three fields', () => {
      const keys = distanceKeysFromEase(easeSine());
      const a = distanceTimeCurve(keys.pairs, keys);
      const b = distanceTimeCurve(keys.pairs, { startSlope: keys.startSlope, endSlope: keys.endSlope, interiorSlopes: keys.interiorSlopes });
      expect(keys.interiorSlopes).toBe('parabolic');
      for (let i = 0; i <= 100; i++) expect(a.velocity(i / 100)).toBe(b.velocity(i / 100));
    });

    it('is deterministic', () => {
      expect(distanceKeysFromEase(easeSinePiecewise(0.2, 0.8))).toEqual(distanceKeysFromEase(easeSinePiecewise(0.2, 0.8)));
    });

    it('follows a tighter tolerance with more keys', () => {
      const loose = distanceKeysFromEase(easeSine());
      const tight = distanceKeysFromEase(easeSine(), { tolerance: 0.004 });
      expect(tight.pairs.length).toBeGreaterThan(loose.pairs.length);
      expect(compare(easeSine(), distanceTimeCurve(tight.pairs, tight)).velocityError).toBeLessThan(0.00405);
    });

    it('keeps to maxKeys and says how far off that leaves it', () => {
      const keys = distanceKeysFromEase(easeSinePiecewise(0.2, 0.8), { maxKeys: 4 });
      expect(keys.pairs.length).toBeLessThanOrEqual(4);
      const motion = compare(easeSinePiecewise(0.2, 0.8), distanceTimeCurve(keys.pairs, keys));
      expect(keys.velocityError).toBeGreaterThan(0.01);
      expect(Math.abs(motion.velocityError - keys.velocityError)).toBeLessThan(1e-4);
      expect(motion.backwards).toBe(0);
    });

    it('keeps keys minGap apart', () => {
      const keys = distanceKeysFromEase(easeSinePiecewise(0.2, 0.8), { minGap: 1 / 32 });
      for (let i = 1; i < keys.pairs.length; i++) expect(keys.pairs[i]![0] - keys.pairs[i - 1]![0]).toBeGreaterThanOrEqual(1 / 32);
      expect(keys.velocityError).toBeLessThan(0.01);
    });

    it("places keys for pchip's harmonic slopes when asked; they need more keys and miss where the ease starts from rest", () => {
      // the harmonic mean of the secants either side of the first key after a start from
      // rest, s = c t^2, is 3/4 of the speed there whatever the spacing: with keys 1/64
      // apart that is 1/4 c / 64 below, 3.7 % of the peak for easeSinePiecewise(0.2, 0.8)
      const ease = easeSinePiecewise(0.2, 0.8);
      const harmonic = distanceKeysFromEase(ease, { interiorSlopes: 'harmonic' });
      const parabolic = distanceKeysFromEase(ease);
      expect(harmonic.interiorSlopes).toBe('harmonic');
      const curve = distanceTimeCurve(harmonic.pairs, { startSlope: harmonic.startSlope, endSlope: harmonic.endSlope });
      const motion = compare(ease, curve);
      expect(Math.abs(motion.velocityError - harmonic.velocityError)).toBeLessThan(1e-4);
      expect(harmonic.velocityError).toBeGreaterThan(parabolic.velocityError);
      expect(curve.velocity(0)).toBe(0);
      expect(motion.backwards).toBe(0);
    });

    it('keeps the ends, the order and the minGap, and reports its error, for random presets (property)', () => {
      // each search takes some 10-100 ms, hence 40 runs
      const ramp = fc.double({ min: 0, max: 0.5, noNaN: true });
      const preset = fc.oneof(
        fc.tuple(ramp, ramp).map(([a, b]) => ({ ease: easeSinePiecewise(a, 1 - b), a, b })),
        fc.tuple(ramp, ramp).map(([a, b]) => ({ ease: easeConstantAcceleration(a, 1 - b), a, b })),
      );
      fc.assert(fc.property(preset, ({ ease, a, b }) => {
        const keys = distanceKeysFromEase(ease);
        const curve = distanceTimeCurve(keys.pairs, keys);
        expect(keys.pairs[0]).toEqual([0, 0]);
        expect(keys.pairs[keys.pairs.length - 1]).toEqual([1, 1]);
        expect(keys.pairs.length).toBeLessThanOrEqual(16);
        for (let i = 1; i < keys.pairs.length; i++) expect(keys.pairs[i]![0] - keys.pairs[i - 1]![0]).toBeGreaterThanOrEqual(1 / 64);
        expect(Math.abs(curve.velocity(0) - ease.velocity(0))).toBeLessThan(1e-9);
        expect(Math.abs(curve.velocity(1) - ease.velocity(1))).toBeLessThan(1e-9);
        const motion = compare(ease, curve);
        expect(motion.backwards).toBe(0);
        // ramps of 0.15 and more (or none) are followed within the tolerance; shorter ones are
        // faster than keys 1/64 apart can follow, and the error says so (measured on the
        // search's samples: a ramp shorter than one, 1/2048, is not seen whole)
        if ((a === 0 || a >= 0.15) && (b === 0 || b >= 0.15)) {
          expect(Math.abs(motion.velocityError - keys.velocityError)).toBeLessThan(1e-4);
          expect(keys.velocityError).toBeLessThanOrEqual(0.01);
          expect(Math.abs(motion.peakError)).toBeLessThan(0.01);
        } else if (Math.min(a || 1, b || 1) >= 1 / 256) {
          expect(Math.abs(motion.velocityError - keys.velocityError)).toBeLessThan(2e-3);
        }
      }), seeded(40));
    });

    it("refuses what is not an ease, naming 'ease'", () => {
      expectInvalidInput(() => distanceKeysFromEase(((t: number) => t) as unknown as SpeedCurve), 'ease');
      expectInvalidInput(() => distanceKeysFromEase(null as unknown as SpeedCurve), 'ease');
      // not normalized: s(1) = 2
      expectInvalidInput(() => distanceKeysFromEase(speedCurve((t) => 2 * t, () => 2)), 'ease');
      // goes back: s = t + 0.2 sin(2 pi t) has speed 1 + 0.4 pi cos(2 pi t) < 0 around t = 1/2
      expectInvalidInput(() => distanceKeysFromEase(speedCurve((t) => t + 0.2 * Math.sin(2 * Math.PI * t), (t) => 1 + 0.4 * Math.PI * Math.cos(2 * Math.PI * t))), 'ease');
      expectInvalidInput(() => distanceKeysFromEase(speedCurve((t) => t, () => Number.NaN)), 'ease');
      expectInvalidInput(() => distanceKeysFromEase(speedCurve((t) => t, () => 0)), 'ease');
    });

    it('refuses bad options, naming the option', () => {
      const ease = easeSine();
      for (const tolerance of [0, -0.1, 1.5, Number.NaN]) expectInvalidInput(() => distanceKeysFromEase(ease, { tolerance }), 'tolerance');
      for (const maxKeys of [1, 2.5, Number.NaN]) expectInvalidInput(() => distanceKeysFromEase(ease, { maxKeys }), 'maxKeys');
      for (const minGap of [0, 0.6, Number.POSITIVE_INFINITY]) expectInvalidInput(() => distanceKeysFromEase(ease, { minGap }), 'minGap');
      expectInvalidInput(() => distanceKeysFromEase(ease, { interiorSlopes: 'cubic' as 'harmonic' }), 'interiorSlopes');
    });
  });
});
