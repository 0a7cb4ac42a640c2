/**
 * Fitting keys to a digitized (smoothed) path, so the animator edits a few keys, not 800
 * samples: the fewest keys the search finds of one of the engine's curve kinds whose curve
 * stays within a tolerance of every sample. Interpolating kinds (polyline, Catmull-Rom,
 * Kochanek-Bartels) put their keys on samples: starting from the two end samples, every
 * stretch between keys that is off by more than the tolerance somewhere gets a key at its
 * middle sample, until none is off; then each key is dropped again where the curve without it
 * still holds every sample within the tolerance. (Splitting at the middle rather than at the
 * worst sample, as Ramer-Douglas-Peucker does for chords, keeps neighbouring stretches of
 * like length, which the cubics' tangents from their neighbours need: on a sine of 200
 * samples at 1e-3 it takes 72 Catmull-Rom keys where the worst sample takes 86, and it does
 * not chase the drawing's noise.) Bezier: Schneider's fit (schneider.ts), keys at the ends of
 * its cubics and handles from least squares.
 *
 * The error is measured honestly: the distance from each sample to the curve segment between
 * the keys around it (not to the whole curve, so a path that crosses itself cannot hide an
 * error), found by sampling the segment at 33 parameters and refining the nearest by golden
 * section, and also at the sample's own parameter (for Bezier, Schneider's u_i): the least of
 * these is at least the true distance, so the reported error can only overstate it.
 */
import { InvalidInputError } from '../errors';
import type { CatmullRomParameterization } from '../curves/catmullRom';
import type { Curve } from '../curves/curve';
import { createCurve, type CurveSpec } from '../curves/index';
import { flattenPoints, requireFinite, type Vec3Like } from '../validate';
import { fitBezierRuns } from './schneider';

export type PathFitKind = 'polyline' | 'catmull-rom' | 'kochanek-bartels' | 'bezier';
export const PATH_FIT_KINDS: readonly PathFitKind[] = ['polyline', 'catmull-rom', 'kochanek-bartels', 'bezier'];

export interface FitPathKeysOptions {
  /** The curve kind of the keys. */
  kind: PathFitKind;
  /** The largest distance allowed from any sample to the fitted curve, in the samples' units; > 0. */
  tolerance: number;
  /** catmull-rom: the knot spacing (default 'centripetal', as createCurve). */
  parameterization?: CatmullRomParameterization;
  /** kochanek-bartels: one tension, continuity and bias for every key (default 0). */
  tension?: number;
  continuity?: number;
  bias?: number;
  /** One time a sample (the drawing's timing), so that each key's time can be returned. */
  times?: ArrayLike<number>;
}

export interface PathKeyFit {
  /** createCurve(spec) is the fitted curve. */
  readonly spec: CurveSpec;
  readonly curve: Curve;
  /** The curve's keys: the points it passes through, one a key. */
  readonly keys: Float64Array[];
  /** The spec's points: the keys, or for Bezier the 3n + 1 control points (key j is point 3j). */
  readonly points: Float64Array[];
  /** The sample each key came from (increasing; the first is 0, the last the last sample). */
  readonly sampleIndices: Int32Array;
  /** times[sampleIndices[j]] when `times` were given, else null. */
  readonly keyTimes: Float64Array | null;
  /** The largest distance from a sample to its segment of the curve (see the file's comment); <= tolerance. */
  readonly maxError: number;
}

/**
 * Reduces samples (at least 2, field 'points') to a few keys of `kind` whose curve is
 * within `tolerance` of every sample (see the file's comment for how, and how the distance
 * is measured). Kinds other than polyline, catmull-rom, kochanek-bartels and bezier are
 * refused (field 'kind'): Lagrange and blended parabolas are not local, the B-spline and
 * four-point forms do not pass through keys on the samples, Hermite needs its own tangents.
 */
export function fitPathKeys(points: ReadonlyArray<Vec3Like>, options: FitPathKeysOptions): PathKeyFit {
  if (!options || typeof options !== 'object') throw new InvalidInputError('kind', 'options { kind, tolerance } are required');
  const kind = options.kind;
  if (!PATH_FIT_KINDS.includes(kind)) {
    throw new InvalidInputError('kind', `fitting makes keys of ${PATH_FIT_KINDS.join(', ')}, got ${String(kind)}`);
  }
  const tolerance = requireFinite(options.tolerance, 'tolerance');
  if (!(tolerance > 0)) throw new InvalidInputError('tolerance', `must be > 0, got ${tolerance}`, 'out-of-range', { min: 0, max: Infinity, value: tolerance });
  const p = flattenPoints(points, 2, 'points');
  const n = p.length / 3;
  const times = timesOf(options.times, n);
  const make = specMaker(options);
  let keys: number[], spec: CurveSpec, hints: Float64Array | null = null;
  if (kind === 'bezier') {
    const control: number[] = [];
    keys = [];
    hints = new Float64Array(n).fill(NaN);
    fitBezierRuns(p, tolerance, control, keys, hints);
    spec = { kind: 'bezier', points: chunk(control) };
  } else {
    keys = greedyKeys(p, tolerance, make);
    spec = make(p, keys);
  }
  const curve = createCurve(spec);
  const errors = sampleErrors(curve, p, keys, hints);
  let maxError = 0;
  for (let i = 0; i < n; i++) maxError = Math.max(maxError, errors[i]!);
  const sampleIndices = Int32Array.from(keys);
  const keyPoints = keys.map((i) => p.slice(3 * i, 3 * i + 3));
  return {
    spec, curve, keys: keyPoints, points: spec.points.map((q) => Float64Array.from(q)), sampleIndices,
    keyTimes: times ? Float64Array.from(keys, (i) => times[i]!) : null, maxError,
  };
}

type SpecMaker = (p: Float64Array, keys: readonly number[]) => CurveSpec;

function specMaker(options: FitPathKeysOptions): SpecMaker {
  const at = (p: Float64Array, keys: readonly number[]) => keys.map((i) => p.subarray(3 * i, 3 * i + 3));
  switch (options.kind) {
    case 'polyline': return (p, keys) => ({ kind: 'polyline', points: at(p, keys) });
    case 'catmull-rom': {
      const parameterization = options.parameterization ?? 'centripetal';
      return (p, keys) => ({ kind: 'catmull-rom', points: at(p, keys), parameterization });
    }
    default: {
      const tension = requireFinite(options.tension ?? 0, 'tension');
      const continuity = requireFinite(options.continuity ?? 0, 'continuity');
      const bias = requireFinite(options.bias ?? 0, 'bias');
      return (p, keys) => ({ kind: 'kochanek-bartels', points: at(p, keys), tension, continuity, bias });
    }
  }
}

function timesOf(times: ArrayLike<number> | undefined, n: number): ArrayLike<number> | null {
  if (times === undefined) return null;
  if (!times || times.length !== n) throw new InvalidInputError('times', `needs one time a sample (${n}), got ${times?.length}`);
  for (let i = 0; i < n; i++) requireFinite(times[i]!, `times[${i}]`);
  return times;
}

function chunk(flat: number[]): Float64Array[] {
  const out: Float64Array[] = [];
  for (let o = 0; o < flat.length; o += 3) out.push(Float64Array.of(flat[o]!, flat[o + 1]!, flat[o + 2]!));
  return out;
}

/** Splitting until every stretch is within tolerance, then the pruning pass (see the file's comment). */
function greedyKeys(p: Float64Array, tolerance: number, make: SpecMaker): number[] {
  const n = p.length / 3;
  let keys = [0, n - 1];
  for (let round = 0; round < n; round++) {
    const errors = sampleErrors(createCurve(make(p, keys)), p, keys, null);
    const added: number[] = [];
    for (let j = 0; j + 1 < keys.length; j++) {
      let off = false;
      for (let i = keys[j]! + 1; i < keys[j + 1]! && !off; i++) off = errors[i]! > tolerance;
      if (off) added.push((keys[j]! + keys[j + 1]!) >> 1);
    }
    if (added.length === 0) break;
    keys = mergeSorted(keys, added);
  }
  // pruning: a key goes where the curve without it still holds the samples from two keys
  // before to two keys after (as far as a local kind's change reaches) within the tolerance
  for (let j = 1; j + 1 < keys.length;) {
    const trial = keys.slice(0, j).concat(keys.slice(j + 1));
    const lo = keys[Math.max(0, j - 2)]!, hi = keys[Math.min(keys.length - 1, j + 2)]!;
    const errors = sampleErrors(createCurve(make(p, trial)), p, trial, null, lo, hi);
    let ok = true;
    for (let i = lo; i <= hi && ok; i++) ok = errors[i]! <= tolerance;
    if (ok) keys = trial; else j++;
  }
  return keys;
}

function mergeSorted(a: readonly number[], b: readonly number[]): number[] {
  const out: number[] = [];
  let i = 0, j = 0;
  while (i < a.length || j < b.length) out.push(j >= b.length || (i < a.length && a[i]! < b[j]!) ? a[i++]! : b[j++]!);
  return out;
}

/**
 * errors[i] = the distance from sample i to segment j of `curve`, the segment between the
 * keys around it (0 at a key), for samples lo..hi (default all). `hints[i]`, when a number,
 * is a parameter of the segment to try as well (Schneider's u_i).
 */
function sampleErrors(curve: Curve, p: Float64Array, keys: readonly number[], hints: Float64Array | null,
  lo = 0, hi = p.length / 3 - 1): Float64Array {
  const errors = new Float64Array(p.length / 3);
  const c = (curve as unknown as { coefficients: Float64Array }).coefficients;
  for (let j = 0; j + 1 < keys.length; j++) {
    const a = keys[j]!, b = keys[j + 1]!;
    if (b < lo || a > hi) continue;
    for (let i = Math.max(a + 1, lo); i < b && i <= hi; i++) {
      const hint = hints && !Number.isNaN(hints[i]!) ? hints[i]! : (i - a) / (b - a);
      errors[i] = segmentDistance(c, j, p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!, hint);
    }
  }
  return errors;
}

const SAMPLES = 32;
const GOLDEN = 0.3819660112501051;

function squaredAt(c: Float64Array, o: number, v: number, x: number, y: number, z: number): number {
  const dx = c[o]! + v * (c[o + 3]! + v * (c[o + 6]! + v * c[o + 9]!)) - x;
  const dy = c[o + 1]! + v * (c[o + 4]! + v * (c[o + 7]! + v * c[o + 10]!)) - y;
  const dz = c[o + 2]! + v * (c[o + 5]! + v * (c[o + 8]! + v * c[o + 11]!)) - z;
  return dx * dx + dy * dy + dz * dz;
}

/** The distance from (x, y, z) to cubic segment j (monomial coefficients, 12 a segment), as the file's comment says. */
export function segmentDistance(c: Float64Array, j: number, x: number, y: number, z: number, hint: number): number {
  const o = 12 * j;
  let best = squaredAt(c, o, Math.min(1, Math.max(0, hint)), x, y, z), bestV = -1;
  for (let k = 0; k <= SAMPLES; k++) {
    const d = squaredAt(c, o, k / SAMPLES, x, y, z);
    if (d < best) { best = d; bestV = k / SAMPLES; }
  }
  if (bestV >= 0) {
    // golden section on the bracket around the best sample
    let a = Math.max(0, bestV - 1 / SAMPLES), b = Math.min(1, bestV + 1 / SAMPLES);
    let v1 = a + GOLDEN * (b - a), v2 = b - GOLDEN * (b - a);
    let f1 = squaredAt(c, o, v1, x, y, z), f2 = squaredAt(c, o, v2, x, y, z);
    for (let k = 0; k < 40; k++) {
      if (f1 < f2) { b = v2; v2 = v1; f2 = f1; v1 = a + GOLDEN * (b - a); f1 = squaredAt(c, o, v1, x, y, z); }
      else { a = v1; v1 = v2; f1 = f2; v2 = b - GOLDEN * (b - a); f2 = squaredAt(c, o, v2, x, y, z); }
    }
    best = Math.min(best, f1, f2);
  }
  return Math.sqrt(best);
}
