import { parameterizeByArcLength } from '../arclength/parameterize';
import { createCatmullRom } from '../curves/catmullRom';
import { SegmentCursor } from './segmentCursor';
import { InvalidInputError } from '../errors';
import { requireInteger, type Vec3Like } from '../validate';

/** A key curve: a polyline of 2D ([x, y], z = 0) or 3D points at a time; closed joins the last point to the first. */
export interface ShapeKey {
  time: number;
  points: ReadonlyArray<Vec3Like>;
  closed?: boolean;
}

export type ShapeTemporal = 'linear' | 'catmull-rom';
/** What curve a key's points make: the polyline through them, or the centripetal Catmull-Rom (DESIGN.md's wording). */
export type ShapeKeyCurve = 'polyline' | 'centripetal';
/** How a closed key curve's start point and direction are chosen (see createShapeKeys). */
export type ShapeClosedStart = 'aligned' | 'first-point';

export interface ShapeKeysOptions {
  /** Points of every resampled curve; default the largest point count among the keys (at least 2, closed 3). */
  samples?: number;
  /** How each corresponding point runs through the key times; default 'linear'. */
  temporal?: ShapeTemporal;
  /** Closed curves only; default 'aligned'. */
  closedStart?: ShapeClosedStart;
  /** Default 'polyline'. */
  keyCurve?: ShapeKeyCurve;
}

export interface ShapeKeys {
  /** Points of every in-between curve (3 numbers a point). */
  readonly samples: number;
  readonly closed: boolean;
  readonly startTime: number;
  readonly endTime: number;
  /** The key times, in order. */
  readonly times: Float64Array;
  /**
   * The key curves as resampled and put in correspondence, key k's point j at
   * 3 (k samples + j) .. + 2 (the shape at keyframe k). Read-only by convention.
   */
  readonly keyCurves: Float64Array;
  /**
   * The in-between curve at `time` into out[0 .. 3 samples - 1] (point j at 3j): the first /
   * last key's curve before / after the keys. O(samples) with the segment found in O(1)
   * when times increase (playback), by bisection otherwise; no allocation when `out` is given.
   */
  at(time: number, out?: Float64Array): Float64Array;
}

/** Keeps a resampled curve (and its tangents) within reach of a browser tab: 3e6 points. */
const MAX_SAMPLES = 1_000_000;

/**
 * Curve-to-curve keys, the chapter's time-space patches ("Keyframing curves": interpolate
 * in one dimension spatially, along each key curve, and in the other temporally): each key
 * curve is the polyline through its points (closed: with the edge from the last point back
 * to the first), or with keyCurve 'centripetal' the centripetal Catmull-Rom through them
 * (createCatmullRom, measured by parameterizeByArcLength's adaptive Gauss, 1e-10 relative);
 * key curves may have any point counts. They are put in correspondence by
 * normalized arc length: point j of every key sits at s_j = j / (samples - 1) of its
 * curve's length from the first point (closed: j / samples from the start, so the start is
 * not repeated), linear along the edge it falls on. Each corresponding point then follows
 * its own curve through the key times:
 *
 * - 'linear' (default): on [t_k, t_k+1], (1 - u) P_k + u P_k+1, u = (t - t_k) / (t_k+1 - t_k).
 * - 'catmull-rom': the cubic Hermite through the keys with the Catmull-Rom tangent of
 *   non-uniform knots (the key times; Barry and Goldman's, as createCatmullRom's
 *   centripetal tangent in curves/catmullRom.ts), per second:
 *     m_k = (P_k - P_k-1)/dt0 - (P_k+1 - P_k-1)/(dt0 + dt1) + (P_k+1 - P_k)/dt1,
 *   dt0 = t_k - t_k-1, dt1 = t_k+1 - t_k (the slope at t_k of the parabola through the three
 *   keys). At the ends a phantom key reflected through the end key, P_-1 = 2 P_0 - P_1 at
 *   t_-1 = 2 t_0 - t_1, turns that into the end interval's chord. The curve passes through
 *   every key and is C1 in time; with two keys it is the linear one.
 *
 * Closed curves have no natural start. 'first-point' keeps each key's first point as the
 * start and its point order as the direction (the animator decides). 'aligned' (default)
 * keeps the first key as given and, key by key, starts each later key at whichever of its
 * `samples` resampled points, and runs it in whichever direction, minimises
 * sum_j |(Q_j - centroid Q) - (P_j - centroid P)|^2 against the previous key P (as
 * resampled and aligned): the outlines are matched as shapes, wherever they are, so an
 * outline drawn from another point or the other way round does not twist through the
 * in-betweens. The shift is in whole samples, so key k is still exactly its own curve
 * resampled at j / samples, from another start. Open curves keep their first point first.
 *
 * Refused, naming the field: fewer than 2 keys ('keys'); a time not finite or not later
 * than the one before ('keys[k].time'); fewer than 2 points (closed 3), a point not of 2 or
 * 3 finite numbers, a curve of length 0 ('keys[k].points'); open and closed keys mixed
 * ('keys[k].closed'); samples not a whole number in [2 (closed 3), 1e6]; an unknown
 * temporal or closedStart.
 */
export function createShapeKeys(keys: ReadonlyArray<ShapeKey>, options: ShapeKeysOptions = {}): ShapeKeys {
  if (!Array.isArray(keys)) throw new InvalidInputError('keys', `must be an array of shape keys, got ${String(keys)}`);
  if (keys.length < 2) {
    throw new InvalidInputError('keys', `needs at least 2 keys, got ${keys.length}`, 'too-few-points', { needed: 2, got: keys.length });
  }
  const temporal = options.temporal ?? 'linear';
  if (temporal !== 'linear' && temporal !== 'catmull-rom') {
    throw new InvalidInputError('temporal', `must be 'linear' or 'catmull-rom', got ${String(temporal)}`);
  }
  const closedStart = options.closedStart ?? 'aligned';
  if (closedStart !== 'aligned' && closedStart !== 'first-point') {
    throw new InvalidInputError('closedStart', `must be 'aligned' or 'first-point', got ${String(closedStart)}`);
  }
  const keyCurve = options.keyCurve ?? 'polyline';
  if (keyCurve !== 'polyline' && keyCurve !== 'centripetal') {
    throw new InvalidInputError('keyCurve', `must be 'polyline' or 'centripetal', got ${String(keyCurve)}`);
  }
  const n = keys.length;
  const times = new Float64Array(n);
  const curves: Float64Array[] = [];
  let closed = false, maxCount = 0;
  for (let k = 0; k < n; k++) {
    const key = keys[k] as ShapeKey | undefined;
    if (typeof key !== 'object' || key === null) throw new InvalidInputError(`keys[${k}]`, `must be a key { time, points }, got ${String(key)}`);
    const time = key.time;
    if (typeof time !== 'number' || !Number.isFinite(time)) {
      throw new InvalidInputError(`keys[${k}].time`, `must be a finite number, got ${String(time)}`, 'not-finite', { value: String(time) });
    }
    if (k > 0 && !(time - times[k - 1]! > 0)) {
      throw new InvalidInputError(`keys[${k}].time`, `must be later than the key before (${times[k - 1]}), got ${time}: keys are sorted by time, no two at one time`);
    }
    if (k > 0 && !Number.isFinite(1 / (time - times[k - 1]!))) {
      throw new InvalidInputError(`keys[${k}].time`, `is too close to the key before (${times[k - 1]}): keys must be at least 1e-308 apart`);
    }
    times[k] = time;
    const isClosed = key.closed ?? false;
    if (typeof isClosed !== 'boolean') throw new InvalidInputError(`keys[${k}].closed`, `must be true or false, got ${String(isClosed)}`);
    if (k === 0) closed = isClosed;
    else if (isClosed !== closed) {
      throw new InvalidInputError(`keys[${k}].closed`, `is ${isClosed} but keys[0].closed is ${closed}: open and closed key curves do not correspond`);
    }
    const flat = flattenCurve(key.points, closed ? 3 : 2, `keys[${k}].points`);
    curves.push(flat);
    maxCount = Math.max(maxCount, flat.length / 3);
  }
  const samples = options.samples === undefined ? maxCount : requireInteger(options.samples, closed ? 3 : 2, MAX_SAMPLES, 'samples');
  const stride = 3 * samples;
  const keyCurves = new Float64Array(n * stride);
  for (let k = 0; k < n; k++) {
    const target = keyCurves.subarray(k * stride, (k + 1) * stride);
    if (!resampleByArcLength(target, curves[k]!, closed, samples)) {
      throw new InvalidInputError(`keys[${k}].points`, 'make a curve of length 0 (or one whose length overflows a double)', 'zero-length');
    }
    if (keyCurve === 'centripetal') resampleCentripetal(target, curves[k]!, closed, samples, `keys[${k}].points`);
    if (closed && closedStart === 'aligned' && k > 0) alignClosed(target, keyCurves.subarray((k - 1) * stride, k * stride), samples);
  }
  const tangents = temporal === 'catmull-rom' ? catmullRomTangents(keyCurves, times, stride) : null;
  return new TimeSpacePatch(samples, closed, times, keyCurves, tangents);
}

/** A key's points, 3 numbers each (2D points get z = 0), refusing fewer than `minCount` and non-finite coordinates. */
function flattenCurve(points: ReadonlyArray<Vec3Like> | undefined, minCount: number, field: string): Float64Array {
  if (!Array.isArray(points)) throw new InvalidInputError(field, 'must be an array of [x, y] or [x, y, z] points');
  if (points.length < minCount) {
    throw new InvalidInputError(field, `needs at least ${minCount} points, got ${points.length}`, 'too-few-points', { needed: minCount, got: points.length });
  }
  const flat = new Float64Array(3 * points.length);
  for (let i = 0; i < points.length; i++) {
    const p = points[i];
    if (!p || (p.length !== 2 && p.length !== 3)) throw new InvalidInputError(`${field}[${i}]`, 'must have 2 or 3 coordinates');
    for (let d = 0; d < p.length; d++) {
      const x = p[d];
      if (typeof x !== 'number' || !Number.isFinite(x)) {
        throw new InvalidInputError(`${field}[${i}]`, `coordinate ${'xyz'[d]} must be a finite number, got ${String(x)}`, 'not-finite', { index: i, value: String(x) });
      }
      flat[3 * i + d] = x;
    }
  }
  return flat;
}

/**
 * Writes `samples` points of the polyline `p` (closed: with the closing edge) at arc length
 * s_j L, s_j = j / (samples - 1) (closed: j / samples), each linear along the edge it
 * falls on; the first point is p_0 and (open) the last p_n-1 exactly. Returns false for a
 * curve of length 0 or an infinite length.
 */
export function resampleByArcLength(out: Float64Array, p: Float64Array, closed: boolean, samples: number): boolean {
  const count = p.length / 3, edges = closed ? count : count - 1;
  let length = 0;
  for (let e = 0; e < edges; e++) length += edgeLength(p, e, (e + 1) % count);
  if (!(length > 0 && length < Infinity)) return false;
  const divisions = closed ? samples : samples - 1;
  // walk the edges once: edge e spans [before, before + its length] of arc length
  let e = 0, before = 0, here = edgeLength(p, 0, 1 % count);
  for (let j = 0; j < samples; j++) {
    const s = (j / divisions) * length;
    while (e + 1 < edges && s > before + here) {
      before += here;
      e++;
      here = edgeLength(p, e, (e + 1) % count);
    }
    const a = 3 * e, b = 3 * ((e + 1) % count);
    const w = here > 0 ? Math.min(1, Math.max(0, (s - before) / here)) : 0;
    for (let d = 0; d < 3; d++) out[3 * j + d] = p[a + d]! + w * (p[b + d]! - p[a + d]!);
  }
  if (!closed) for (let d = 0; d < 3; d++) out[3 * (samples - 1) + d] = p[3 * (count - 1) + d]!;
  return true;
}

/**
 * resampleByArcLength on the centripetal Catmull-Rom through the points of `p` (the
 * polyline's length already checked > 0, so the curve's is too): point j at
 * u(s_j L), u(s) by parameterizeByArcLength; open, the end points are the first and last
 * points exactly.
 */
function resampleCentripetal(out: Float64Array, p: Float64Array, closed: boolean, samples: number, field: string): void {
  const points = Array.from({ length: p.length / 3 }, (_, i) => p.subarray(3 * i, 3 * i + 3));
  let curve, byLength;
  try {
    curve = createCatmullRom({ kind: 'catmull-rom', points, parameterization: 'centripetal', closed });
    byLength = parameterizeByArcLength(curve);
  } catch (e) {
    if (e instanceof InvalidInputError) throw new InvalidInputError(field, `make no measurable centripetal curve (${e.message})`, e.code, e.details);
    throw e;
  }
  const divisions = closed ? samples : samples - 1, point = new Float64Array(3);
  for (let j = 0; j < samples; j++) out.set(curve.point(byLength.parameterAt((j / divisions) * byLength.length), point), 3 * j);
  if (!closed) out.set(p.subarray(p.length - 3), 3 * (samples - 1));
  out.set(p.subarray(0, 3), 0);
}

function edgeLength(p: Float64Array, a: number, b: number): number {
  return Math.hypot(p[3 * b]! - p[3 * a]!, p[3 * b + 1]! - p[3 * a + 1]!, p[3 * b + 2]! - p[3 * a + 2]!);
}

/** Samples up to which alignClosed tries every start against every point; beyond, every stride-th. */
const ALIGN_EXACT = 2048;

/**
 * Rotates (and reverses if that fits better) the closed resampled curve q in place so that
 * it best matches `previous`, centroids removed (createShapeKeys, 'aligned'), once per key
 * at construction: every start against every point up to 2048 samples (O(samples^2));
 * beyond, with stride = ceil(samples / 2048), the starts and points at multiples of the
 * stride, then every start within a stride of the best, still on those points (about
 * 12 million terms at most). Reversed, sample j is q[(shift - j) mod samples], still at
 * arc length j / samples from the start, the other way round. Ties keep the smaller shift,
 * forward first, so curves already matched stay as given.
 */
function alignClosed(q: Float64Array, previous: Float64Array, samples: number): void {
  const cq = centroid(q, samples), cp = centroid(previous, samples);
  const stride = Math.ceil(samples / ALIGN_EXACT);
  let best = Infinity, bestShift = 0, bestReversed = false;
  const cost = (shift: number, reversed: boolean): number => {
    let sum = 0;
    for (let j = 0; j < samples && sum < best; j += stride) {
      const i = 3 * (reversed ? (shift - j + samples) % samples : (shift + j) % samples);
      for (let d = 0; d < 3; d++) {
        const r = q[i + d]! - cq[d]! - (previous[3 * j + d]! - cp[d]!);
        sum += r * r;
      }
    }
    return sum;
  };
  const consider = (shift: number, reversed: boolean): void => {
    const c = cost(shift, reversed);
    if (c < best) [best, bestShift, bestReversed] = [c, shift, reversed];
  };
  for (const reversed of [false, true]) for (let shift = 0; shift < samples; shift += stride) consider(shift, reversed);
  if (stride > 1) {
    const around = bestShift, reversed = bestReversed;
    for (let r = -stride + 1; r < stride; r++) if (r !== 0) consider((around + r + samples) % samples, reversed);
  }
  if (bestShift === 0 && !bestReversed) return;
  const copy = q.slice();
  for (let j = 0; j < samples; j++) {
    const i = 3 * (bestReversed ? (bestShift - j + samples) % samples : (bestShift + j) % samples);
    for (let d = 0; d < 3; d++) q[3 * j + d] = copy[i + d]!;
  }
}

function centroid(q: Float64Array, samples: number): Float64Array {
  const c = new Float64Array(3);
  for (let j = 0; j < samples; j++) for (let d = 0; d < 3; d++) c[d] += q[3 * j + d]! / samples;
  return c;
}

/** The Catmull-Rom tangents in time (per second) of every corresponding coordinate (createShapeKeys). */
export function catmullRomTangents(p: Float64Array, t: Float64Array, stride: number): Float64Array {
  const n = t.length, m = new Float64Array(p.length);
  for (let k = 0; k < n; k++) {
    const o = k * stride;
    if (k === 0 || k === n - 1) {
      // the reflected phantom key makes dt0 = dt1 = h and the tangent the end interval's chord
      const a = k === 0 ? 0 : o - stride, b = k === 0 ? stride : o, h = k === 0 ? t[1]! - t[0]! : t[k]! - t[k - 1]!;
      for (let i = 0; i < stride; i++) m[o + i] = (p[b + i]! - p[a + i]!) / h;
      continue;
    }
    const dt0 = t[k]! - t[k - 1]!, dt1 = t[k + 1]! - t[k]!, both = dt0 + dt1;
    for (let i = 0; i < stride; i++) {
      const before = p[o - stride + i]!, here = p[o + i]!, after = p[o + stride + i]!;
      m[o + i] = (here - before) / dt0 - (after - before) / both + (after - here) / dt1;
    }
  }
  return m;
}

export class TimeSpacePatch implements ShapeKeys {
  readonly startTime: number;
  readonly endTime: number;
  private readonly stride: number;
  private readonly lastSegment: number;
  /** Playback asks in order: the next time is in the segment found last or the one after. */
  private readonly cursor: SegmentCursor;

  constructor(
    readonly samples: number,
    readonly closed: boolean,
    readonly times: Float64Array,
    readonly keyCurves: Float64Array,
    private readonly tangents: Float64Array | null,
  ) {
    this.stride = 3 * samples;
    this.startTime = times[0]!;
    this.endTime = times[times.length - 1]!;
    this.lastSegment = times.length - 2;
    this.cursor = new SegmentCursor(times);
  }

  at(time: number, out: Float64Array = new Float64Array(this.stride)): Float64Array {
    if (typeof time !== 'number' || Number.isNaN(time)) throw new InvalidInputError('time', `must be a number, got ${String(time)}`);
    const stride = this.stride;
    if (!(out instanceof Float64Array) || out.length < stride) {
      throw new InvalidInputError('out', `must be a Float64Array of at least ${stride} numbers (3 a point)`);
    }
    const p = this.keyCurves;
    if (!(time > this.startTime)) return copyInto(out, p, 0, stride);
    if (!(time < this.endTime)) return copyInto(out, p, this.lastSegment + 1, stride);
    const k = this.cursor.locate(time);
    const t0 = this.times[k]!, h = this.times[k + 1]! - t0;
    const u = (time - t0) / h;
    const a = k * stride, b = a + stride;
    const m = this.tangents;
    if (m === null) {
      for (let i = 0; i < stride; i++) out[i] = p[a + i]! + u * (p[b + i]! - p[a + i]!);
      return out;
    }
    // cubic Hermite basis on [0, 1], tangents scaled by the interval h (per second -> per unit u)
    const u2 = u * u, u3 = u2 * u;
    const h01 = 3 * u2 - 2 * u3, h00 = 1 - h01, h10 = (u3 - 2 * u2 + u) * h, h11 = (u3 - u2) * h;
    for (let i = 0; i < stride; i++) out[i] = h00 * p[a + i]! + h01 * p[b + i]! + h10 * m[a + i]! + h11 * m[b + i]!;
    return out;
  }

}

function copyInto(out: Float64Array, p: Float64Array, key: number, stride: number): Float64Array {
  out.set(p.subarray(key * stride, (key + 1) * stride));
  return out;
}
