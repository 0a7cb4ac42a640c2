/**
 * How a MonotoneCubic picks the slope at an interior key. 'harmonic' (the default): the
 * weighted harmonic mean of the two secants (Fritsch & Butland 1984, as MATLAB's pchip).
 * 'parabolic': the slope of the parabola through the key and its two neighbours, limited
 * to 3 times the smaller secant (Hyman 1983, "Accurate monotonicity preserving cubic
 * interpolation"): exact on quadratic data and off by O(h^2) on smooth data, where the
 * harmonic mean also falls below the true slope by about (secant difference)^2 / (4 mean),
 * a fixed fraction where the slope is small. Both are zero where the data turns or holds.
 */
export type InteriorSlopes = 'harmonic' | 'parabolic';

/** Options of a MonotoneCubic: the end slopes to use instead of the three-point formula, and the interior slope rule. */
export interface MonotoneCubicOptions {
  /** dy/dx at xs[0]; the three-point formula when left out. */
  readonly start?: number;
  /** dy/dx at the last x; the three-point formula when left out. */
  readonly end?: number;
  /** The interior slope rule; 'harmonic' when left out. */
  readonly interior?: InteriorSlopes;
}

/**
 * A shape-preserving piecewise cubic Hermite interpolant (Fritsch & Carlson 1980, with
 * the slopes of Fritsch & Butland 1984 as in MATLAB's pchip): interior slopes are, by
 * default, the weighted harmonic mean of the neighbouring secants, zero where the data turns, and the
 * end slopes come from the one-sided three-point formula, limited to keep the shape.
 * Between two keys the cubic never leaves the range of its end values, so increasing
 * data gives an increasing curve and non-negative data a non-negative one. C1.
 *
 * `options.start` / `options.end` may set the slope at the first / last key instead of the
 * three-point formula (a clamped end, as an ease's known end speed). A slope the first or
 * last piece cannot hold and stay monotone is limited as the three-point one is: to zero
 * where it has the wrong sign or the piece is flat, and to 3 times the piece's secant at
 * most (Fritsch & Carlson 1980, section 4: with both slopes of a piece between 0 and 3 times
 * its secant the cubic is monotone; the interior slopes of either rule never exceed 3 times
 * either secant). `options.interior` picks the interior slope rule (InteriorSlopes).
 * Callers check that the numbers are finite; this class only keeps the shape.
 */
export class MonotoneCubic {
  private readonly slopes: Float64Array;
  private readonly areas: Float64Array;
  private last = 0;

  constructor(private readonly xs: Float64Array, private readonly ys: Float64Array, options?: MonotoneCubicOptions) {
    this.slopes = pchipSlopes(xs, ys, options?.interior ?? 'harmonic');
    const n = xs.length;
    if (options?.start !== undefined) this.slopes[0] = limitEndSlope(options.start, (ys[1]! - ys[0]!) / (xs[1]! - xs[0]!));
    if (options?.end !== undefined) this.slopes[n - 1] = limitEndSlope(options.end, (ys[n - 1]! - ys[n - 2]!) / (xs[n - 1]! - xs[n - 2]!));
    this.areas = new Float64Array(xs.length);
    for (let k = 0; k + 1 < xs.length; k++) this.areas[k + 1] = this.areas[k]! + this.integralInInterval(k, 1);
  }

  /**
   * The Hermite cubic written as y_k plus its rise, y_k + (y_k+1 - y_k) t^2 (3 - 2t) +
   * h (d_k t (1-t)^2 - d_k+1 t^2 (1-t)), and kept inside [y_k, y_k+1]: exact arithmetic
   * never leaves that range (the slopes are limited so that each piece is monotone), and
   * rounding must not either, or a hold would wobble by an ulp and a curve that should never
   * go back would, at the keys and on flat stretches.
   */
  value(x: number): number {
    const k = this.interval(x);
    const h = this.xs[k + 1]! - this.xs[k]!;
    const t = (x - this.xs[k]!) / h;
    const y0 = this.ys[k]!, y1 = this.ys[k + 1]!;
    const u = 1 - t;
    const y = y0 + (y1 - y0) * t * t * (3 - 2 * t) + h * (this.slopes[k]! * t * u * u - this.slopes[k + 1]! * t * t * u);
    return Math.min(Math.max(y, Math.min(y0, y1)), Math.max(y0, y1));
  }

  /** The derivative of `value`; it has the sign of the piece's rise (each piece is monotone). */
  slope(x: number): number {
    const k = this.interval(x);
    const h = this.xs[k + 1]! - this.xs[k]!;
    const t = (x - this.xs[k]!) / h;
    const rise = this.ys[k + 1]! - this.ys[k]!;
    const d = (6 * t * (1 - t) * rise) / h + (1 - t) * (1 - 3 * t) * this.slopes[k]! + t * (3 * t - 2) * this.slopes[k + 1]!;
    return rise > 0 ? Math.max(0, d) : rise < 0 ? Math.min(0, d) : d;
  }

  /** The integral of the interpolant from xs[0] to x, exact (a quartic per interval). */
  integral(x: number): number {
    const k = this.interval(x);
    return this.areas[k]! + this.integralInInterval(k, (x - this.xs[k]!) / (this.xs[k + 1]! - this.xs[k]!));
  }

  get totalIntegral(): number {
    return this.areas[this.xs.length - 1]!;
  }

  /** integral over [x_k, x_k + t h] of the Hermite basis: x^4/2 - x^3 + x, x^4/4 - 2x^3/3 + x^2/2, ... */
  private integralInInterval(k: number, t: number): number {
    const h = this.xs[k + 1]! - this.xs[k]!;
    const t2 = t * t, t3 = t2 * t, t4 = t3 * t;
    return h * ((t4 / 2 - t3 + t) * this.ys[k]! + (t4 / 4 - (2 * t3) / 3 + t2 / 2) * h * this.slopes[k]!
      + (-t4 / 2 + t3) * this.ys[k + 1]! + (t4 / 4 - t3 / 3) * h * this.slopes[k + 1]!);
  }

  private interval(x: number): number {
    const xs = this.xs;
    const last = xs.length - 2;
    let k = this.last;
    if (xs[k]! <= x && x <= xs[k + 1]!) return k;
    let lo = 0, hi = last;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (xs[mid]! <= x) lo = mid;
      else hi = mid - 1;
    }
    return (this.last = lo);
  }
}

function pchipSlopes(xs: Float64Array, ys: Float64Array, interior: InteriorSlopes): Float64Array {
  const n = xs.length;
  const d = new Float64Array(n);
  const h = (k: number) => xs[k + 1]! - xs[k]!;
  const secant = (k: number) => (ys[k + 1]! - ys[k]!) / h(k);
  if (n === 2) {
    d[0] = d[1] = secant(0);
    return d;
  }
  for (let k = 1; k < n - 1; k++) d[k] = interiorSlope(interior, h(k - 1), h(k), secant(k - 1), secant(k));
  d[0] = endSlope(h(0), h(1), secant(0), secant(1));
  d[n - 1] = endSlope(h(n - 2), h(n - 3), secant(n - 2), secant(n - 3));
  return d;
}

/**
 * The slope at a key between a piece of width h0 and secant a and one of width h1 and
 * secant b, by `rule` (InteriorSlopes); zero where the secants differ in sign or one is 0.
 * Harmonic: (w1 + w2) / (w1 / a + w2 / b), w1 = 2 h1 + h0, w2 = h1 + 2 h0 (Fritsch & Butland
 * 1984), which is below 3 min(a, b) since (w1 + w2) / w1 <= 3. Parabolic: (h1 a + h0 b) /
 * (h0 + h1), the derivative at the key of the parabola through the three points, cut to
 * 3 min(|a|, |b|) with the sign of the secants (Hyman 1983).
 */
export function interiorSlope(rule: InteriorSlopes, h0: number, h1: number, a: number, b: number): number {
  if (!(a * b > 0)) return 0;
  if (rule === 'harmonic') {
    const w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    return (w1 + w2) / (w1 / a + w2 / b);
  }
  const parabolic = (h1 * a + h0 * b) / (h0 + h1);
  const bound = 3 * Math.min(Math.abs(a), Math.abs(b));
  return Math.abs(parabolic) > bound ? Math.sign(a) * bound : parabolic;
}

function endSlope(h0: number, h1: number, s0: number, s1: number): number {
  const slope = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
  if (Math.sign(slope) !== Math.sign(s0)) return 0;
  if (Math.sign(s0) !== Math.sign(s1) && Math.abs(slope) > Math.abs(3 * s0)) return 3 * s0;
  return slope;
}

/**
 * A requested end slope kept inside Fritsch & Carlson's box for its piece: the sign of the
 * secant (zero on a flat piece) and at most 3 times the secant in size.
 */
export function limitEndSlope(slope: number, secant: number): number {
  if (!(slope * secant > 0)) return 0;
  return Math.abs(slope) > Math.abs(3 * secant) ? 3 * secant : slope;
}
