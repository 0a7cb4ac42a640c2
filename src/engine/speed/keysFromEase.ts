import { InvalidInputError } from '../errors';
import { requireFinite, requireInteger } from '../validate';
import type { SpeedCurve } from './ease';
import { interiorSlope, limitEndSlope, MonotoneCubic, type InteriorSlopes } from './monotoneCubic';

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

/** Time steps the ease is sampled at (t = j / GRID); keys sit on these samples. */
const GRID = 2048;
/**
 * Samples between the times the key search first chooses from: the largest of 8, 16, 32
 * (1/256 .. 1/64 of the duration) that is at most the least gap between keys.
 */
function latticeFor(gap: number): number {
  return gap >= 32 ? 32 : gap >= 16 ? 16 : 8;
}
/** Samples per interval at which the search checks the speed between keys. */
const INTERVAL_CHECKS = 16;
/** Rounding allowed in an ease's ends and in its steps back in distance or below zero speed. */
const ROUNDING = 1e-12;
/** Keys, cheapest first, that prune tries to drop in each round. */
const PRUNE_TRIES = 3;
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

/**
 * The key search on the sampled ease. Keys are sample indices (0 and GRID at the ends);
 * `errors[k]` is max |v - v_ease| over the samples of interval k (its keys included) for
 * the curve distanceTimeCurve builds through the keys with the ease's end slopes.
 */
class KeyFit {
  private errors: number[] = [];

  constructor(
    private readonly s: Float64Array,
    private readonly v: Float64Array,
    private readonly rule: InteriorSlopes,
    private readonly gap: number,
    private readonly lattice = latticeFor(gap),
  ) {}

  /**
   * The lattice search, loosening its tolerance until some path fits in `maxKeys` and
   * tightening it (the search checks only INTERVAL_CHECKS points an interval) until the
   * polished keys are within `target` on every sample; then prune.
   */
  place(target: number, maxKeys: number): number[] {
    let best: number[] | null = null, bestError = Infinity;
    for (let tolerance = target, attempt = 0; attempt < 60; attempt++) {
      const found = this.fewestKeys(tolerance);
      if (!found || found.length > maxKeys) {
        if (best) break; // tightened too far: keep the last keys that fitted
        tolerance *= 1.25;
        continue;
      }
      this.evaluateAll(found);
      this.polish(found, 1, found.length - 2);
      const error = this.max();
      if (error < bestError) {
        best = found;
        bestError = error;
      }
      if (error <= target || tolerance > target || attempt >= 8) break;
      tolerance *= Math.max(0.5, (0.95 * target) / error);
    }
    // no lattice path at all (a minGap too large for maxKeys): spread the keys evenly
    const count = Math.min(maxKeys, Math.floor(GRID / this.gap) + 1);
    const keys = best ?? Array.from({ length: count }, (_, i) => Math.floor((i * GRID) / (count - 1)));
    this.evaluateAll(keys);
    if (!best) this.polish(keys, 1, keys.length - 2);
    return this.prune(keys, Math.max(target, this.max()));
  }

  /** The largest error of the curve through `keys`, over every sample. */
  maxError(keys: readonly number[]): number {
    this.evaluateAll(keys);
    return this.max();
  }

  /**
   * The fewest lattice keys from 0 to GRID with every key's slope, the end slopes and the
   * checked speeds between keys within `tolerance` of the ease's, or null. A key's slope
   * depends on its neighbours, so the search runs breadth-first over pairs (previous key,
   * key), each carrying the previous key's slope from the first path that reached it (a
   * later path with a different slope there is not followed: the search is a heuristic
   * over the slopes, exact over the lattice).
   */
  private fewestKeys(tolerance: number): number[] | null {
    const s = this.s, v = this.v;
    const n = GRID / this.lattice + 1;
    const at = (i: number) => i * this.lattice;
    const secant = (i: number, k: number) => (s[at(k)]! - s[at(i)]!) / ((at(k) - at(i)) / GRID);
    const farEnough = (i: number, k: number) => at(k) - at(i) >= this.gap;
    const state = (previous: number, key: number) => previous * n + key;
    const parent = new Int32Array(n * n).fill(-1);
    const slopeOfPrevious = new Float64Array(n * n);
    const seen = new Uint8Array(n * n);
    const last = n - 1;
    let layer: number[] = [];
    for (let k = 1; k < n; k++) {
      if (!farEnough(0, k)) continue;
      // the curve must keep the ease's start speed exactly, not a limited one
      const d0 = v[0]!;
      if (limitEndSlope(d0, secant(0, k)) !== d0) continue;
      if (k === last) {
        const d1 = v[GRID]!;
        if (limitEndSlope(d1, secant(0, k)) === d1 && this.intervalError(0, GRID, d0, d1, INTERVAL_CHECKS) <= tolerance) return [0, GRID];
        continue;
      }
      seen[state(0, k)] = 1;
      slopeOfPrevious[state(0, k)] = d0;
      layer.push(state(0, k));
    }
    while (layer.length > 0) {
      const next: number[] = [];
      for (const here of layer) {
        const previous = Math.floor(here / n), key = here % n;
        const dPrevious = slopeOfPrevious[here]!;
        for (let after = key + 1; after < n; after++) {
          if (!farEnough(key, after)) continue;
          const h0 = (at(key) - at(previous)) / GRID, h1 = (at(after) - at(key)) / GRID;
          const d = interiorSlope(this.rule, h0, h1, secant(previous, key), secant(key, after));
          if (Math.abs(d - v[at(key)]!) > tolerance) continue;
          if (this.intervalError(at(previous), at(key), dPrevious, d, INTERVAL_CHECKS) > tolerance) continue;
          if (after === last) {
            const dEnd = v[GRID]!;
            if (limitEndSlope(dEnd, secant(key, after)) !== dEnd || this.intervalError(at(key), GRID, d, dEnd, INTERVAL_CHECKS) > tolerance) continue;
            const keys = [GRID, at(key)];
            for (let back = here; ;) {
              const p = Math.floor(back / n);
              keys.push(at(p));
              if (p === 0) break;
              back = parent[back]!;
            }
            return keys.reverse();
          }
          const to = state(key, after);
          if (seen[to]) continue;
          seen[to] = 1;
          parent[to] = here;
          slopeOfPrevious[to] = d;
          next.push(to);
        }
      }
      layer = next;
    }
    return null;
  }

  /**
   * max |v_hermite - v_ease| at about `checks` samples strictly inside [j0, j1], for the
   * Hermite piece with slopes d0, d1 (the derivative MonotoneCubic.slope takes, with its
   * clamp at zero speed).
   */
  private intervalError(j0: number, j1: number, d0: number, d1: number, checks: number): number {
    const h = (j1 - j0) / GRID, rise = this.s[j1]! - this.s[j0]!;
    const step = Math.max(1, Math.floor((j1 - j0) / checks));
    let worst = 0;
    for (let j = j0 + step; j < j1; j += step) {
      const x = (j - j0) / (j1 - j0);
      const speed = (6 * x * (1 - x) * rise) / h + (1 - x) * (1 - 3 * x) * d0 + x * (3 * x - 2) * d1;
      worst = Math.max(worst, Math.abs((rise > 0 ? Math.max(0, speed) : speed) - this.v[j]!));
    }
    return worst;
  }

  /**
   * Moves interior keys first..last along the ease, in steps from a quarter of the room
   * each has down to one sample, wherever that lowers the largest error on the intervals
   * the move changes (a key's slope reaches its neighbours' pieces, so four intervals),
   * keeping keys `gap` apart. The largest error overall never rises.
   */
  private polish(keys: number[], first: number, last: number): void {
    for (let sweep = 0, moved = true; moved && sweep < 40; sweep++) {
      moved = false;
      for (let i = first; i <= last; i++) {
        const lo = Math.max(0, i - 2), hi = Math.min(keys.length - 2, i + 1);
        let here = this.localMax(lo, hi);
        for (let step = Math.max(1, (keys[i + 1]! - keys[i - 1]!) >> 2); step >= 1; step >>= 1) {
          for (const direction of [-1, 1]) {
            for (;;) {
              const from = keys[i]!, to = from + direction * step;
              if (to - keys[i - 1]! < this.gap || keys[i + 1]! - to < this.gap) break;
              const saved = this.errors.slice(lo, hi + 1);
              keys[i] = to;
              if (!this.endsHeld(keys)) {
                keys[i] = from;
                break;
              }
              this.evaluateRange(keys, lo, hi);
              const there = this.localMax(lo, hi);
              if (there < here) {
                here = there;
                moved = true;
              } else {
                keys[i] = from;
                this.errors.splice(lo, saved.length, ...saved);
                break;
              }
            }
          }
        }
      }
    }
  }

  /**
   * Drops interior keys while the largest error, after the keys around the gap are
   * polished again, stays within `target`; the key whose loss costs least goes first.
   */
  private prune(keys: number[], target: number): number[] {
    this.evaluateAll(keys);
    for (let dropped = true; dropped && keys.length > 2;) {
      dropped = false;
      const errors = this.errors.slice();
      const costs: [cost: number, index: number][] = [];
      for (let i = 1; i < keys.length - 1; i++) {
        // dropping key i merges intervals i - 1 and i; the new slopes reach intervals i - 2 .. i
        const trial = keys.slice(0, i).concat(keys.slice(i + 1));
        if (!this.endsHeld(trial)) continue;
        this.errors = errors.slice(0, i).concat(errors.slice(i + 1));
        this.evaluateRange(trial, Math.max(0, i - 2), Math.min(trial.length - 2, i));
        costs.push([this.max(), i]);
      }
      costs.sort((a, b) => a[0] - b[0]);
      for (const [, i] of costs.slice(0, PRUNE_TRIES)) {
        const trial = keys.slice(0, i).concat(keys.slice(i + 1));
        this.evaluateAll(trial);
        this.polish(trial, Math.max(1, i - 3), Math.min(trial.length - 2, i + 2));
        if (this.max() <= target) {
          keys = trial;
          dropped = true;
          break;
        }
      }
      if (!dropped) this.errors = errors;
    }
    this.evaluateAll(keys);
    return keys;
  }

  /**
   * Whether the end pieces can take the ease's end speeds as they are: at most 3 times
   * their secants (MonotoneCubic limits a larger one), so the curve starts and ends at the
   * ease's speed exactly.
   */
  private endsHeld(keys: readonly number[]): boolean {
    const n = keys.length;
    const first = (this.s[keys[1]!]! - this.s[0]!) / (keys[1]! / GRID);
    const last = (this.s[GRID]! - this.s[keys[n - 2]!]!) / ((GRID - keys[n - 2]!) / GRID);
    return limitEndSlope(this.v[0]!, first) === this.v[0]! && limitEndSlope(this.v[GRID]!, last) === this.v[GRID]!;
  }

  private max(): number {
    let m = 0;
    for (const e of this.errors) m = Math.max(m, e);
    return m;
  }

  private localMax(lo: number, hi: number): number {
    let m = 0;
    for (let k = lo; k <= hi; k++) m = Math.max(m, this.errors[k]!);
    return m;
  }

  private curve(keys: readonly number[]): MonotoneCubic {
    const t = new Float64Array(keys.length), s = new Float64Array(keys.length);
    for (let i = 0; i < keys.length; i++) {
      t[i] = keys[i]! / GRID;
      s[i] = this.s[keys[i]!]!;
    }
    return new MonotoneCubic(t, s, { start: this.v[0]!, end: this.v[GRID]!, interior: this.rule });
  }

  private evaluateAll(keys: readonly number[]): void {
    this.errors = new Array<number>(keys.length - 1).fill(0);
    this.evaluateRange(keys, 0, keys.length - 2);
  }

  /** errors[k] for intervals lo..hi, on every sample. */
  private evaluateRange(keys: readonly number[], lo: number, hi: number): void {
    const c = this.curve(keys);
    for (let k = lo; k <= hi; k++) {
      let worst = 0;
      for (let j = keys[k]!; j <= keys[k + 1]!; j++) worst = Math.max(worst, Math.abs(c.slope(j / GRID) - this.v[j]!));
      this.errors[k] = worst;
    }
  }
}
