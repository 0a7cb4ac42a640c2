import { interiorSlope, limitEndSlope, MonotoneCubic, type InteriorSlopes } from './monotoneCubic';

// the search behind distanceKeysFromEase (keysFromEase.ts): keys on a lattice of the sampled
// ease, placed, nudged and pruned until the curve through them gives the ease's speed back

/** Time steps the ease is sampled at (t = j / GRID); keys sit on these samples. */
export const GRID = 2048;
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
export const ROUNDING = 1e-12;
/** Keys, cheapest first, that prune tries to drop in each round. */
const PRUNE_TRIES = 3;

/**
 * The key search on the sampled ease. Keys are sample indices (0 and GRID at the ends);
 * `errors[k]` is max |v - v_ease| over the samples of interval k (its keys included) for
 * the curve distanceTimeCurve builds through the keys with the ease's end slopes.
 */
export class KeyFit {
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
