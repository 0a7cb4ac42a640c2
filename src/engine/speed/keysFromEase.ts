import { InvalidInputError } from '../errors';
import { requireFinite, requireInteger } from '../validate';
import type { SpeedCurve } from './ease';
import { GRID, KeyFit, ROUNDING } from './keyFit';
import type { InteriorSlopes } from './monotoneCubic';

/** Options for distanceKeysFromEase. */
export interface KeysFromEaseOptions {
  /**
   * The largest |v - v_ease| allowed anywhere, as a fraction of the ease's peak speed.
   * Default 0.01: under one pixel on the editor's 80 px speed plot, so the two speed
   * curves draw as one line and a corner of the keys' curve cannot stand out of it.
   */
  readonly tolerance?: number;
  /** The most keys to place, the two ends included (default 16, at least 2). */
  readonly maxKeys?: number;
  /**
   * The least time between two keys, normalized (default 1/64), so each key can be
   * grabbed and moved by hand; the editor may pass one frame over the duration.
   */
  readonly minGap?: number;
  /**
   * The slope rule the keys are placed for (see InteriorSlopes). Default 'parabolic',
   * which follows an ease with few keys; 'harmonic' (pchip's, distanceTimeCurve's default)
   * needs many more and cannot follow a start from rest closely with keys minGap apart.
   */
  readonly interiorSlopes?: InteriorSlopes;
}

/**
 * Distance-time keys that give back an ease. The object is also the options to build the
 * curve with: `distanceTimeCurve(keys.pairs, keys)`.
 */
export interface EaseDistanceKeys {
  /** (t, s) keys in normalized time and distance, from exactly (0, 0) to (1, 1), each on the ease. */
  readonly pairs: [t: number, s: number][];
  /** The ease's own speed at t = 0 (ds/dt, normalized): the curve's start slope. */
  readonly startSlope: number;
  /** The ease's own speed at t = 1: the curve's end slope. */
  readonly endSlope: number;
  /** The interior slope rule the keys were placed for: the curve must be built with it. */
  readonly interiorSlopes: InteriorSlopes;
  /**
   * max |v - v_ease| of that curve over the ease's samples, as a fraction of the ease's
   * peak speed: at most `tolerance`, unless `maxKeys` or `minGap` did not allow it.
   */
  readonly velocityError: number;
}

const DEFAULT_TOLERANCE = 0.01;
const DEFAULT_MAX_KEYS = 16;
const DEFAULT_MIN_GAP = 1 / 64;

/**
 * Distance-time keys (t, ease(t)) that make `distanceTimeCurve(pairs, keys)` give back the
 * ease's motion: the ease's own speed at both ends (passed as end slopes) and a speed
 * within `tolerance` of the ease's everywhere, with the fewest keys the search finds, at
 * least `minGap` apart, for an animator to edit.
 *
 * Equal-time samples with pchip's slopes do not do this: an interior key's slope is the
 * harmonic mean of its two secants (Fritsch & Butland 1984), which is below the true speed
 * by about (secant difference)^2 / (4 mean) — from rest, s = c t^2, the first key gets 3/4
 * of its speed whatever the spacing — so the speed is scalloped and cornered at every key.
 * The parabolic rule (Hyman 1983) is exact on quadratics, so on s = c t^2, and its slopes
 * are off by O(h^2) on a smooth ease, not by a fixed fraction.
 *
 * The search: keys on a lattice of 1/64 of the duration (finer when `minGap` is smaller),
 * the fewest (breadth-first over pairs of consecutive keys) such that each key's slope and
 * the speed at INTERVAL_CHECKS points of each interval are within a search tolerance of the
 * ease's; then each key moves along the ease, one sample at a time at finest, wherever that
 * lowers the largest error of the intervals it changes, with the error now measured on
 * every sample (so the errors even out, as in a best approximation); the search tolerance
 * is tightened and the search run again while the polished keys miss `tolerance`, and
 * loosened while no path has at most `maxKeys` keys; last, keys the tolerance can spare are
 * dropped.
 *
 * The ease must be normalized (s(0) = 0, s(1) = 1), never go back, and have a velocity
 * that is its derivative; otherwise it is refused (field `ease`).
 */
export function distanceKeysFromEase(ease: SpeedCurve, options?: KeysFromEaseOptions): EaseDistanceKeys {
  if (typeof ease !== 'function' || typeof (ease as { velocity?: unknown }).velocity !== 'function') {
    throw new InvalidInputError('ease', 'must be a speed curve: a function of t with a velocity(t)');
  }
  const tolerance = requireFinite(options?.tolerance ?? DEFAULT_TOLERANCE, 'tolerance');
  if (!(tolerance > 0 && tolerance <= 1)) {
    throw new InvalidInputError('tolerance', `must be a fraction of the peak speed in (0, 1], got ${tolerance}`, 'out-of-range', { min: 0, max: 1, value: tolerance });
  }
  const maxKeys = requireInteger(options?.maxKeys ?? DEFAULT_MAX_KEYS, 2, GRID + 1, 'maxKeys');
  const minGap = requireFinite(options?.minGap ?? DEFAULT_MIN_GAP, 'minGap');
  if (!(minGap > 0 && minGap <= 0.5)) {
    throw new InvalidInputError('minGap', `must be a normalized time in (0, 0.5], got ${minGap}`, 'out-of-range', { min: 0, max: 0.5, value: minGap });
  }
  const rule = options?.interiorSlopes ?? 'parabolic';
  if (rule !== 'harmonic' && rule !== 'parabolic') {
    throw new InvalidInputError('interiorSlopes', `must be 'harmonic' or 'parabolic', got ${String(rule)}`);
  }

  const { s, v, peak } = sampleEase(ease);
  const fit = new KeyFit(s, v, rule, Math.max(1, Math.ceil(minGap * GRID - 1e-9)));
  const keys = fit.place(tolerance * peak, maxKeys);
  return {
    pairs: keys.map((j) => [j / GRID, s[j]!] as [number, number]),
    startSlope: v[0]!,
    endSlope: v[GRID]!,
    interiorSlopes: rule,
    velocityError: fit.maxError(keys) / peak,
  };
}

/** The ease's distance and velocity at t = j / GRID, checked; its ends set exactly to 0 and 1. */
function sampleEase(ease: SpeedCurve): { s: Float64Array; v: Float64Array; peak: number } {
  const s = new Float64Array(GRID + 1), v = new Float64Array(GRID + 1);
  let peak = 0;
  for (let j = 0; j <= GRID; j++) {
    const t = j / GRID;
    const sj = ease(t), vj = ease.velocity(t);
    if (!Number.isFinite(sj) || !Number.isFinite(vj)) {
      throw new InvalidInputError('ease', `gives ${Number.isFinite(sj) ? `velocity ${vj}` : `distance ${sj}`} at t = ${t}: not a finite number`);
    }
    s[j] = sj;
    v[j] = vj;
    peak = Math.max(peak, vj);
  }
  if (Math.abs(s[0]!) > ROUNDING || Math.abs(s[GRID]! - 1) > ROUNDING) {
    throw new InvalidInputError('ease', `must run from s = 0 at t = 0 to s = 1 at t = 1, got ${s[0]} and ${s[GRID]}`);
  }
  if (!(peak > 0)) throw new InvalidInputError('ease', 'has zero speed everywhere, yet it must cover distance 1');
  s[0] = 0;
  s[GRID] = 1;
  for (let j = 0; j <= GRID; j++) {
    if (v[j]! < -ROUNDING * peak) {
      throw new InvalidInputError('ease', `has negative speed ${v[j]} at t = ${j / GRID}: distance keys cannot run backwards`);
    }
    v[j] = Math.max(0, v[j]!);
    if (j > 0 && j < GRID) {
      if (s[j]! < s[j - 1]! - ROUNDING) {
        throw new InvalidInputError('ease', `goes back in distance at t = ${j / GRID} (${s[j]} after ${s[j - 1]})`);
      }
      // a step back or past 1 by rounding only would get the keys refused: hold instead
      s[j] = Math.min(1, Math.max(s[j - 1]!, s[j]!));
    }
  }
  return { s, v, peak };
}

