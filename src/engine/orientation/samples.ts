import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireInteger } from '../validate';

/** The most frames one call computes (3 arrays of 3 doubles each: 72 MB at this count). */
export const MAX_FRAME_COUNT = 1_000_000;

/**
 * Below this ratio of speed to the curve's largest sampled speed, the curve counts as
 * standing still: dP/du is then mostly rounding and gives no direction.
 */
const STATIONARY = 1e-10;
/** Curvature times the path's length below this counts as straight (Frenet's N undefined). */
const STRAIGHT_KAPPA_L = 1e-9;
/** ... as does P'' within this angle (radians) of P': only rounding makes it turn. */
const STRAIGHT_SINE = 1e-9;

/** What every frame method needs of the curve at u_i = i / count, i = 0 .. count. */
export interface PathSamples {
  readonly count: number;
  /** P(u_i), 3 per sample. */
  readonly points: Float64Array;
  /** T = P'/|P'|, 3 per sample. */
  readonly tangents: Float64Array;
  /** The curvature vector dT/ds = (P'' - (P''.T) T) / |P'|^2 (length kappa, towards the centre of the turn). */
  readonly curvatures: Float64Array;
  /** 1 where the curvature vanishes (straight span, inflection, standing still): Frenet's N is undefined there. */
  readonly straight: Uint8Array;
  /** Distance from u = 0 along the chords between samples (count + 1). */
  readonly distances: Float64Array;
  /** distances[count]: the length of the sampled path (2-point Gauss on each step). */
  readonly length: number;
  /** The largest |P'| over the samples: the scale "standing still" is measured against. */
  readonly maxSpeed: number;
}

/** Throws unless `curve` has the Curve interface's point, derivative and secondDerivative. */
export function requireCurve(curve: Curve, field = 'curve'): Curve {
  const c = curve as Partial<Curve> | null | undefined;
  if (!c || typeof c.point !== 'function' || typeof c.derivative !== 'function' || typeof c.secondDerivative !== 'function') {
    throw new InvalidInputError(field, 'must be a Curve (from createCurve): point, derivative and secondDerivative are needed');
  }
  return curve;
}

const p = new Float64Array(3), d = new Float64Array(3), dd = new Float64Array(3), q = new Float64Array(3);

/**
 * Unit tangent and curvature vector from P' = d and P'' = dd, written at offset o. Returns
 * 1 when the curvature counts as zero (the curvature vector is then written as 0), else 0.
 * `length` is the size straightness is measured against. `tangent` may be the array `d` is in.
 */
export function tangentAndCurvature(
  tangent: Float64Array, curvature: Float64Array, o: number,
  d: ArrayLike<number>, od: number, dd: ArrayLike<number>, odd: number, speed: number, length: number,
): number {
  const tx = d[od]! / speed, ty = d[od + 1]! / speed, tz = d[od + 2]! / speed;
  const ax = dd[odd]!, ay = dd[odd + 1]!, az = dd[odd + 2]!;
  tangent[o] = tx; tangent[o + 1] = ty; tangent[o + 2] = tz;
  const along = ax * tx + ay * ty + az * tz;
  const px = ax - along * tx, py = ay - along * ty, pz = az - along * tz;
  const perpendicular = Math.hypot(px, py, pz);
  const speed2 = speed * speed;
  const kappa = perpendicular / speed2;
  const total = Math.hypot(ax, ay, az);
  if (!(perpendicular > STRAIGHT_SINE * total) || !(kappa * length > STRAIGHT_KAPPA_L)) {
    curvature[o] = 0; curvature[o + 1] = 0; curvature[o + 2] = 0;
    return 1;
  }
  curvature[o] = px / speed2; curvature[o + 1] = py / speed2; curvature[o + 2] = pz / speed2;
  return 0;
}

/**
 * Where the curve stands still (P' ~ 0) the tangent is the limit of P'/|P'|: near a
 * stationary point P' ~ (u - u0) P'', so it is +P''/|P''| just after and -P''/|P''| just
 * before. This picks the side the path is heading into (the one before, at u = 1). Returns
 * false when P'' is zero too.
 */
export function stationaryTangent(tangent: Float64Array, o: number, dd: ArrayLike<number>, odd: number, u: number): boolean {
  const ax = dd[odd]!, ay = dd[odd + 1]!, az = dd[odd + 2]!;
  const n = Math.hypot(ax, ay, az);
  if (!(n > 0)) return false;
  const sign = u >= 1 ? -1 : 1;
  tangent[o] = (sign * ax) / n; tangent[o + 1] = (sign * ay) / n; tangent[o + 2] = (sign * az) / n;
  return true;
}

const GAUSS_2 = 0.5 / Math.sqrt(3);

/**
 * Arc length from u0 to u1 by the 2-point Gauss-Legendre rule on |P'|: error O(h^5) a
 * step, so distances (and what is shared out by distance: the closing twist, the Frenet
 * remedy's turn) stay fourth-order accurate like the frames, where chords are second order.
 */
function stepLength(curve: Curve, u0: number, u1: number): number {
  const mid = (u0 + u1) / 2, half = (u1 - u0) * GAUSS_2;
  let sum = 0;
  for (const u of [mid - half, mid + half]) {
    curve.derivative(u, q);
    sum += Math.sqrt(q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]!);
  }
  return (sum * (u1 - u0)) / 2;
}

/** The sample parameter u_i = i / count, exactly 1 at the end. */
export function sampleParameter(i: number, count: number): number {
  return i === count ? 1 : i / count;
}

/**
 * Samples `curve` at u_i = i / count for the frame methods. Refuses a curve that gives
 * non-finite values or never moves. Where the curve stands still at a sample, the tangent
 * comes from P'' (see stationaryTangent), or, where P'' vanishes too, from the nearest
 * sample that moves (ahead first): a stop on a path keeps the direction of travel.
 */
export function samplePath(curve: Curve, count: number): PathSamples {
  requireCurve(curve);
  requireInteger(count, 1, MAX_FRAME_COUNT, 'count');
  const n = count + 1;
  const points = new Float64Array(3 * n), tangents = new Float64Array(3 * n), curvatures = new Float64Array(3 * n);
  const second = new Float64Array(3 * n), speeds = new Float64Array(n);
  const straight = new Uint8Array(n), distances = new Float64Array(n);
  let maxSpeed = 0;
  for (let i = 0; i < n; i++) {
    const u = sampleParameter(i, count);
    curve.point(u, p);
    curve.derivative(u, d);
    curve.secondDerivative(u, dd);
    for (let k = 0; k < 3; k++) {
      if (!Number.isFinite(p[k]!) || !Number.isFinite(d[k]!) || !Number.isFinite(dd[k]!)) {
        throw new InvalidInputError('curve', `gives a value that is not a finite number at u = ${u}`);
      }
      points[3 * i + k] = p[k]!;
      tangents[3 * i + k] = d[k]!;
      second[3 * i + k] = dd[k]!;
    }
    speeds[i] = Math.sqrt(d[0]! * d[0]! + d[1]! * d[1]! + d[2]! * d[2]!);
    if (speeds[i]! > maxSpeed) maxSpeed = speeds[i]!;
    if (i > 0) distances[i] = distances[i - 1]! + stepLength(curve, sampleParameter(i - 1, count), u);
  }
  const length = distances[count]!;
  if (!(maxSpeed > 0) || !(length > 0) || !Number.isFinite(length)) {
    throw new InvalidInputError('curve', 'never moves: every sample is at the same point, so it has no direction to orient along');
  }
  const still = STATIONARY * maxSpeed;
  let undetermined = 0;
  for (let i = 0; i < n; i++) {
    const o = 3 * i;
    const speed = speeds[i]!;
    if (speed > still) {
      straight[i] = tangentAndCurvature(tangents, curvatures, o, tangents, o, second, o, speed, length);
    } else {
      straight[i] = 1;
      curvatures[o] = 0; curvatures[o + 1] = 0; curvatures[o + 2] = 0;
      if (!stationaryTangent(tangents, o, second, o, sampleParameter(i, count))) {
        speeds[i] = -1; // direction still to find
        undetermined++;
      }
    }
  }
  if (undetermined > 0) inheritTangents(tangents, speeds, n);
  return { count, points, tangents, curvatures, straight, distances, length, maxSpeed };
}

/** Gives each sample marked -1 in `speeds` the tangent of the nearest determined sample, ahead first. */
function inheritTangents(tangents: Float64Array, speeds: Float64Array, n: number): void {
  for (let i = 0; i < n; i++) {
    if (speeds[i] !== -1) continue;
    let from = -1;
    for (let step = 1; step < n && from < 0; step++) {
      if (i + step < n && speeds[i + step] !== -1) from = i + step;
      else if (i - step >= 0 && speeds[i - step] !== -1) from = i - step;
    }
    tangents.copyWithin(3 * i, 3 * from, 3 * from + 3);
  }
}
