import {
  fitPathKeys, InvalidInputError, PATH_FIT_KINDS, smoothAverageFlat, smoothCubicFlat, smoothPathByConvolutionFlat,
  type CurveKind, type PathFitKind, type PathKeyFit,
} from '../../engine/index';
import type { PathDoc, StrokeDoc } from '../schema/index';
import { memoize } from './memo';

/** A drawn stroke smoothed and fitted with keys, or why not. */
export interface EvaluatedStroke {
  readonly stroke: StrokeDoc;
  /** The points as drawn, 3 a point, with repeats (the pointer held still) left out. */
  readonly raw: Float64Array;
  /** Their times, one a point of raw. */
  readonly timesSec: Float64Array;
  /** raw after the stroke's smoothing (raw itself for 'none'), or null when it was refused. */
  readonly smoothed: Float64Array | null;
  /** The keys fitted to the smoothed points within the stroke's tolerance, or null. */
  readonly fit: PathKeyFit | null;
  /** The curve kind the keys are of: the path's, or Catmull-Rom where the path's kind cannot be fitted. */
  readonly kind: PathFitKind;
  /** Why smoothing or fitting was refused, in words; null when neither was. */
  readonly error: string | null;
  /** The plane it was drawn in: the Top view's (x, z) or the Front view's (x, y). */
  readonly plane: 'xz' | 'xy';
  /** How many times the drawing turns the other way, as drawn and as smoothed (the wiggles smoothing takes out). */
  readonly wiggles: { readonly raw: number; readonly smoothed: number | null };
}

/**
 * How many times a line in a plane (`a`, `b` its two coordinates) changes the way it turns:
 * the sign changes of the cross product of successive steps, turns under 2 degrees not
 * counted (a straight stretch does not turn either way).
 */
export function countWiggles(points: ArrayLike<number>, a: number, b: number): number {
  let count = 0, last = 0;
  const sinMin = Math.sin((2 * Math.PI) / 180);
  for (let i = 6; i < points.length; i += 3) {
    const ux = points[i - 3 + a]! - points[i - 6 + a]!, uy = points[i - 3 + b]! - points[i - 6 + b]!;
    const vx = points[i + a]! - points[i - 3 + a]!, vy = points[i + b]! - points[i - 3 + b]!;
    const cross = ux * vy - uy * vx, lengths = Math.hypot(ux, uy) * Math.hypot(vx, vy);
    if (!(lengths > 0) || Math.abs(cross) < sinMin * lengths) continue;
    const sign = Math.sign(cross);
    if (last !== 0 && sign !== last) count++;
    last = sign;
  }
  return count;
}

/** The curve kind a path's keys are fitted in: its own where the engine fits it, else Catmull-Rom (which passes through its keys too). */
export function fitKindOf(kind: CurveKind): PathFitKind {
  return (PATH_FIT_KINDS as readonly string[]).includes(kind) && kind !== 'bezier' ? (kind as PathFitKind) : 'catmull-rom';
}

/** The stroke's points without consecutive repeats (the smoothers read arc length, which a repeat leaves still). */
function distinct(stroke: StrokeDoc): { raw: Float64Array; timesSec: Float64Array } {
  const p = stroke.points, keep: number[] = [];
  for (let i = 0; i < p.length / 3; i++) {
    const last = keep[keep.length - 1];
    if (last !== undefined && p[3 * i] === p[3 * last] && p[3 * i + 1] === p[3 * last + 1] && p[3 * i + 2] === p[3 * last + 2]) continue;
    keep.push(i);
  }
  const raw = new Float64Array(3 * keep.length), timesSec = new Float64Array(keep.length);
  keep.forEach((i, q) => { raw.set(p.slice(3 * i, 3 * i + 3), 3 * q); timesSec[q] = stroke.timesSec[i]!; });
  return { raw, timesSec };
}

/** The smoothed points: the chapter's averaging, cubic estimate or convolution, `iterations` passes. */
function smooth(stroke: StrokeDoc, raw: Float64Array): Float64Array {
  const { method, kernel, width, iterations, ends } = stroke.smoothing;
  switch (method) {
    case 'none': return raw;
    case 'average': return smoothAverageFlat(raw, { iterations });
    case 'cubic': return smoothCubicFlat(raw, { iterations, ends });
    case 'convolution': return smoothPathByConvolutionFlat(raw, { kernel, width, iterations });
  }
}

const asPoints = (flat: Float64Array): Float64Array[] => Array.from({ length: flat.length / 3 }, (_, i) => flat.subarray(3 * i, 3 * i + 3));

/** Stroke `stroke` smoothed and fitted with keys of (or for) a path of `kind`; memoized on both. */
export const evaluateStroke = memoize((stroke: StrokeDoc, kind: CurveKind, parameterization: PathDoc['parameterization']): EvaluatedStroke => {
  const { raw, timesSec } = distinct(stroke);
  const fitKind = fitKindOf(kind);
  // drawn in the Top view, y stays where it started; in the Front view, z does
  let ySpread = 0;
  for (let i = 4; i < raw.length; i += 3) ySpread = Math.max(ySpread, Math.abs(raw[i]! - raw[1]!));
  const plane = ySpread === 0 ? 'xz' as const : 'xy' as const;
  const [a, b] = plane === 'xz' ? [0, 2] : [0, 1];
  const result = { stroke, raw, timesSec, kind: fitKind, plane };
  const wigglesOf = (smoothed: Float64Array | null) => ({ raw: countWiggles(raw, a, b), smoothed: smoothed ? countWiggles(smoothed, a, b) : null });
  let smoothed: Float64Array | null = null;
  try {
    smoothed = smooth(stroke, raw);
    const fit = fitPathKeys(asPoints(smoothed), {
      kind: fitKind, tolerance: stroke.tolerance, times: timesSec, parameterization,
    });
    return { ...result, smoothed, fit, error: null, wiggles: wigglesOf(smoothed) };
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
    const why = error.field === 'positions' || error.field === 'points'
      ? `the drawing has too few distinct points for ${stroke.smoothing.method === 'cubic' ? 'the cubic smoother (5 or more)' : 'this'} (${raw.length / 3})`
      : error.message;
    return { ...result, smoothed, fit: null, error: why, wiggles: wigglesOf(smoothed) };
  }
});
