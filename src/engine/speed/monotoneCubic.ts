/**
 * A shape-preserving piecewise cubic Hermite interpolant (Fritsch & Carlson 1980, with
 * the slopes of Fritsch & Butland 1984 as in MATLAB's pchip): interior slopes are the
 * weighted harmonic mean of the neighbouring secants, zero where the data turns, and the
 * end slopes come from the one-sided three-point formula, limited to keep the shape.
 * Between two keys the cubic never leaves the range of its end values, so increasing
 * data gives an increasing curve and non-negative data a non-negative one. C1.
 */
export class MonotoneCubic {
  private readonly slopes: Float64Array;
  private readonly areas: Float64Array;
  private last = 0;

  constructor(private readonly xs: Float64Array, private readonly ys: Float64Array) {
    this.slopes = pchipSlopes(xs, ys);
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

function pchipSlopes(xs: Float64Array, ys: Float64Array): Float64Array {
  const n = xs.length;
  const d = new Float64Array(n);
  const h = (k: number) => xs[k + 1]! - xs[k]!;
  const secant = (k: number) => (ys[k + 1]! - ys[k]!) / h(k);
  if (n === 2) {
    d[0] = d[1] = secant(0);
    return d;
  }
  for (let k = 1; k < n - 1; k++) {
    const a = secant(k - 1), b = secant(k);
    if (a * b <= 0) {
      d[k] = 0;
    } else {
      const w1 = 2 * h(k) + h(k - 1), w2 = h(k) + 2 * h(k - 1);
      d[k] = (w1 + w2) / (w1 / a + w2 / b);
    }
  }
  d[0] = endSlope(h(0), h(1), secant(0), secant(1));
  d[n - 1] = endSlope(h(n - 2), h(n - 3), secant(n - 2), secant(n - 3));
  return d;
}

function endSlope(h0: number, h1: number, s0: number, s1: number): number {
  const slope = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
  if (Math.sign(slope) !== Math.sign(s0)) return 0;
  if (Math.sign(s0) !== Math.sign(s1) && Math.abs(slope) > Math.abs(3 * s0)) return 3 * s0;
  return slope;
}
