/**
 * Smoothing by convolution (the chapter's "Smoothing data" when the data is a function
 * y_i = f(x_i)): the data read as a step function, y_j on its cell [m_j, m_(j+1)) with
 *   m_j = (x_(j-1) + x_j) / 2,  m_0 = x_0 - (x_1 - x_0) / 2,  m_N = x_(N-1) + (x_(N-1) - x_(N-2)) / 2,
 * convolved with a kernel g, [f * g](t) = integral f(tau) g(t - tau) dtau. On a step function
 * the integral is a sum of the chapter's "area weights to step function values":
 *   y'_i = sum_j y_j A_j(x_i) / sum_j A_j(x_i),  A_j(x) = integral over cell j of g(x - tau) dtau
 *        = G(x - m_j) - G(x - m_(j+1)),  G an antiderivative of g,
 * so every weight is exact (closed form, no sampling); dividing by the sum keeps constant data
 * constant at the ends, where the kernel runs off the data. g lives on [-w, w]: box 1, tent
 * 1 - |s|/w, gaussian exp(-s^2 / (2 sigma^2)) with sigma = w/3, cut at 3 sigma.
 */
import { InvalidInputError } from '../errors';
import { requireFinite, type Vec3Like } from '../validate';
import { erf } from './erf';
import { checkedFlat, flatPoints, iterationsOf, toPoints } from './smoothing';

export type ConvolutionKernel = 'box' | 'tent' | 'gaussian';
export const CONVOLUTION_KERNELS: readonly ConvolutionKernel[] = ['box', 'tent', 'gaussian'];

export interface ConvolutionOptions {
  kernel: ConvolutionKernel;
  /** Half the kernel's support, in the units of xs (of arc length for a path): g is 0 outside [-width, width]. > 0. */
  width: number;
  /** Passes, each from the result of the one before (default 1; 0 returns a copy). */
  iterations?: number;
}

const SQRT_HALF_PI = 1.2533141373155003;

/**
 * G(s) = integral_0^s g, for s clamped into [-w, w] (g is 0 beyond): box s; tent s - s|s|/(2w);
 * gaussian sigma sqrt(pi/2) erf(s / (sigma sqrt 2)), sigma = w/3. The constant of integration
 * cancels in every difference A_j = G(x - m_j) - G(x - m_(j+1)).
 */
function antiderivative(kind: number, w: number, s: number): number {
  const c = s < -w ? -w : s > w ? w : s;
  if (kind === 0) return c;
  if (kind === 1) return c - (c * Math.abs(c)) / (2 * w);
  const sigma = w / 3;
  return sigma * SQRT_HALF_PI * erf(c / (sigma * Math.SQRT2));
}

function kernelIndex(kernel: ConvolutionKernel): number {
  const k = CONVOLUTION_KERNELS.indexOf(kernel);
  if (k < 0) throw new InvalidInputError('kernel', `must be one of ${CONVOLUTION_KERNELS.join(', ')}, got ${String(kernel)}`);
  return k;
}

function widthOf(width: number): number {
  requireFinite(width, 'width');
  if (!(width > 0)) throw new InvalidInputError('width', `must be > 0, got ${width}`, 'out-of-range', { min: 0, max: Infinity, value: width });
  return width;
}

function optionsOf(options: ConvolutionOptions): { kind: number; width: number; iterations: number } {
  if (!options || typeof options !== 'object') throw new InvalidInputError('kernel', 'options { kernel, width } are required');
  return { kind: kernelIndex(options.kernel), width: widthOf(options.width), iterations: iterationsOf(options) };
}

/**
 * The area weight of the cell [a, b] seen from x: integral_a^b g(x - tau) dtau for the kernel
 * `kernel` of half-width `width` (g(0) = 1), in closed form. The weights smoothConvolution
 * uses, before they are divided by their sum.
 */
export function areaWeight(kernel: ConvolutionKernel, width: number, x: number, a: number, b: number): number {
  const kind = kernelIndex(kernel), w = widthOf(width);
  requireFinite(x, 'x'); requireFinite(a, 'a'); requireFinite(b, 'b');
  return antiderivative(kind, w, x - a) - antiderivative(kind, w, x - b);
}

/** Cell boundary m_j of strictly increasing xs (N >= 2), 0 <= j <= N. */
function boundary(xs: ArrayLike<number>, n: number, j: number): number {
  if (j === 0) return xs[0]! - 0.5 * (xs[1]! - xs[0]!);
  if (j === n) return xs[n - 1]! + 0.5 * (xs[n - 1]! - xs[n - 2]!);
  return 0.5 * (xs[j - 1]! + xs[j]!);
}

/**
 * One pass over `stride` interleaved channels: out[stride i + c] = sum_j v[stride j + c] A_j(x_i) / sum_j A_j(x_i),
 * over the cells j that meet (x_i - w, x_i + w) (found by a pointer that only moves forward, as xs increase).
 */
function convolvePass(xs: ArrayLike<number>, values: Float64Array, stride: number, kind: number, w: number, out: Float64Array): void {
  const n = xs.length;
  let lo = 0;
  for (let i = 0; i < n; i++) {
    const x = xs[i]!;
    while (lo < n - 1 && boundary(xs, n, lo + 1) <= x - w) lo++;
    let total = 0, s0 = 0, s1 = 0, s2 = 0;
    let g0 = antiderivative(kind, w, x - boundary(xs, n, lo));
    for (let j = lo; j < n; j++) {
      const m = boundary(xs, n, j);
      if (m >= x + w) break;
      const g1 = antiderivative(kind, w, x - boundary(xs, n, j + 1));
      const a = g0 - g1;
      g0 = g1;
      total += a;
      const o = stride * j;
      s0 += a * values[o]!;
      if (stride === 3) { s1 += a * values[o + 1]!; s2 += a * values[o + 2]!; }
    }
    const o = stride * i;
    out[o] = s0 / total;
    if (stride === 3) { out[o + 1] = s1 / total; out[o + 2] = s2 / total; }
  }
}

function convolve(xs: ArrayLike<number>, values: Float64Array, stride: number, kind: number, w: number, iterations: number): Float64Array {
  let from = values.slice();
  if (iterations === 0) return from;
  let to = new Float64Array(values.length);
  for (let k = 0; k < iterations; k++) {
    convolvePass(xs, from, stride, kind, w, to);
    const t = from; from = to; to = t;
  }
  return from;
}

/**
 * The chapter's convolution of y_i = f(x_i), read as a step function, with a box, tent or
 * Gaussian kernel of half-width `width`, by exact area weights (see the file's comment).
 * xs strictly increasing (field 'xs'), ys as many (field 'ys'), at least 2 of each; width > 0.
 * Returns the smoothed ys; never changes its input.
 */
export function smoothConvolution(xs: ArrayLike<number>, ys: ArrayLike<number>, options: ConvolutionOptions): Float64Array {
  const { kind, width, iterations } = optionsOf(options);
  if (!xs || typeof xs.length !== 'number') throw new InvalidInputError('xs', 'must be an array of numbers');
  if (!ys || typeof ys.length !== 'number') throw new InvalidInputError('ys', 'must be an array of numbers');
  const n = xs.length;
  if (n < 2) throw new InvalidInputError('xs', `needs at least 2 values, got ${n}`, 'too-few-points', { needed: 2, got: n });
  if (ys.length !== n) throw new InvalidInputError('ys', `needs one value a value of xs (${n}), got ${ys.length}`);
  const x = new Float64Array(n), y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    x[i] = requireFinite(xs[i]!, `xs[${i}]`);
    y[i] = requireFinite(ys[i]!, `ys[${i}]`);
    if (i > 0 && !(x[i]! > x[i - 1]!)) {
      throw new InvalidInputError(`xs[${i}]`, `must be greater than xs[${i - 1}] (xs strictly increasing), got ${x[i]} after ${x[i - 1]}`);
    }
  }
  return convolve(x, y, 1, kind, width, iterations);
}

/**
 * Cumulative chord length of flat positions: xs[0] = 0, xs[i] = xs[i-1] + |P_i - P_(i-1)|;
 * refused (field `${field}[i]`, 'coincident-points') where a point repeats the one before.
 */
function chordLengths(p: Float64Array, field: string): Float64Array {
  const n = p.length / 3, xs = new Float64Array(n);
  for (let i = 1; i < n; i++) {
    const o = 3 * i;
    const step = Math.hypot(p[o]! - p[o - 3]!, p[o + 1]! - p[o - 2]!, p[o + 2]! - p[o - 1]!);
    xs[i] = xs[i - 1]! + step;
    if (!(xs[i]! > xs[i - 1]!)) {
      throw new InvalidInputError(`${field}[${i}]`, `repeats ${field}[${i - 1}]: the chord length between them is 0`, 'coincident-points', { index: i, previous: i - 1 });
    }
  }
  return xs;
}

/**
 * A path smoothed by convolution: each coordinate smoothed by smoothConvolution against
 * xs = the cumulative chord length (so `width` is a distance along the path). At least 2
 * points (field 'points'), no point repeating the one before. Returns new points.
 */
export function smoothPathByConvolution(points: ReadonlyArray<Vec3Like>, options: ConvolutionOptions): Float64Array[] {
  const { kind, width, iterations } = optionsOf(options);
  const flat = flatPoints(points, 2);
  return toPoints(convolve(chordLengths(flat, 'points'), flat, 3, kind, width, iterations));
}

/** smoothPathByConvolution on flat positions (3 numbers a point, field 'positions'); returns new positions. */
export function smoothPathByConvolutionFlat(positions: Float64Array, options: ConvolutionOptions): Float64Array {
  const { kind, width, iterations } = optionsOf(options);
  checkedFlat(positions, 2);
  return convolve(chordLengths(positions, 'positions'), positions, 3, kind, width, iterations);
}
