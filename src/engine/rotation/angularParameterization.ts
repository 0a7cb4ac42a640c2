import { refineAdaptively } from '../arclength/adaptiveRefinement';
import type { LengthTable } from '../arclength/lengthTable';
import { InvalidInputError } from '../errors';
import { requireFinite } from '../validate';
import { rotationAngle } from './quaternion';
import type { OrientationCurve } from './orientationCurve';

/** The map between a rotation curve's parameter u and the angle turned since its start. */
export interface AngleParameterization {
  /** Total rotation angle along the curve, in radians. */
  readonly totalAngle: number;
  angleAt(u: number): number;
  /** The u at which the curve has turned through `angle` radians. */
  parameterAt(angle: number): number;
}

const MIN_LEVEL = 2;
const MAX_LEVEL = 30;
/** Regula falsi steps inside a leaf; the Illinois variant converges superlinearly, so this is a guard, not a budget. */
const MAX_ROOT_STEPS = 60;
const a = new Float64Array(4), m = new Float64Array(4), b = new Float64Array(4);

/**
 * Reparameterization by angle turned, the rotation analogue of arc length. The angle of an
 * interval is the geodesic between its ends and its midpoint, Richardson-extrapolated,
 * (4 (angle(a, m) + angle(m, b)) - angle(a, b)) / 3, whose error falls as h^5 where a
 * single chord's falls as h^3; intervals are refined adaptively (as for arc length) to the
 * tolerance, relative to the total. Inside a leaf, u(angle) starts from linear
 * interpolation and is refined by the Illinois variant of regula falsi on the same
 * measure, bracketed by the leaf's ends, until it meets the tolerance (a fixed three
 * steps at the leaf's mean slope stopped up to 1e-8 short where the pace varies across a
 * wide leaf, as lerp's does along one great arc). Stepping equal angles then
 * turns at constant speed, whatever the curve's own pace (lerp turns fastest mid-arc).
 */
export function parameterizeByAngle(spline: OrientationCurve, options: { tolerance?: number } = {}): AngleParameterization {
  const tolerance = requireFinite(options.tolerance ?? 1e-10, 'tolerance');
  if (!(tolerance > 0 && tolerance < 1)) throw new InvalidInputError('tolerance', `must lie in (0, 1), got ${tolerance}`);
  const n = spline.segmentCount;
  const at = (segment: number, v: number, out: Float64Array) => spline.at(Math.min(1, (segment + v) / n), out);
  const measure = (segment: number, va: number, vb: number): number => {
    at(segment, va, a);
    at(segment, (va + vb) / 2, m);
    at(segment, vb, b);
    return (4 * (rotationAngle(a, m) + rotationAngle(m, b)) - rotationAngle(a, b)) / 3;
  };
  const table = refineAdaptively(n, 0, 1, measure, { tolerance, minLevel: MIN_LEVEL, maxLevel: MAX_LEVEL, leavesPerSegment: 2_000 }).build('adaptive', n, 'linear');
  const totalAngle = table.s[table.leafCount]!;
  if (!(totalAngle > 0)) {
    throw new InvalidInputError('keys', 'do not turn: every key is the same orientation, so angle cannot pick one');
  }
  return new AngleTable(table, measure, tolerance * totalAngle);
}

class AngleTable implements AngleParameterization {
  readonly totalAngle: number;
  private last = 0;

  constructor(
    private readonly leaves: LengthTable,
    private readonly measure: (segment: number, va: number, vb: number) => number,
    private readonly absoluteTolerance: number,
  ) {
    this.totalAngle = leaves.s[leaves.leafCount]!;
  }

  angleAt(u: number): number {
    if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
    const t = this.leaves, n = t.segmentCount;
    const k = this.find((i) => (t.segment[i]! + t.v1[i]!) / n >= u);
    const v = Math.min(t.v1[k]!, Math.max(t.v0[k]!, u * n - t.segment[k]!));
    return t.s[k]! + (v > t.v0[k]! ? this.measure(t.segment[k]!, t.v0[k]!, v) : 0);
  }

  parameterAt(angle: number): number {
    const total = this.totalAngle;
    if (!(angle >= -1e-12 * total && angle <= total * (1 + 1e-12))) {
      throw new InvalidInputError('angle', `must lie in [0, ${total}] (the total turn), got ${String(angle)}`);
    }
    const t = this.leaves;
    const target = Math.min(total, Math.max(0, angle));
    const k = this.find((i) => t.s[i + 1]! >= target);
    const segment = t.segment[k]!, v0 = t.v0[k]!, v1 = t.v1[k]!;
    const s0 = t.s[k]!, s1 = t.s[k + 1]!;
    if (!(s1 > s0)) return (segment + v0) / t.segmentCount;
    // f(v) = s0 + angle(v0, v) - target on [v0, v1], where f(v0) <= 0 <= f(v1) (the leaf's
    // own measure is s1 - s0): the Illinois method from the linear guess
    let a = v0, fa = s0 - target, b = v1, fb = s1 - target;
    let v = Math.min(v1, Math.max(v0, v0 + ((target - s0) / (s1 - s0)) * (v1 - v0)));
    let kept = 0;
    for (let step = 0; step < MAX_ROOT_STEPS; step++) {
      const f = s0 + (v > v0 ? this.measure(segment, v0, v) : 0) - target;
      if (Math.abs(f) <= this.absoluteTolerance) break;
      if (f < 0) {
        a = v; fa = f;
        if (kept === -1) fb /= 2; // b kept twice: halve its weight (Illinois)
        kept = -1;
      } else {
        b = v; fb = f;
        if (kept === 1) fa /= 2;
        kept = 1;
      }
      const next = (a * fb - b * fa) / (fb - fa);
      v = next > a && next < b ? next : (a + b) / 2;
      if (!(b - a > 1e-16 * Math.max(1, Math.abs(b)))) break;
    }
    return Math.min(1, (segment + v) / t.segmentCount);
  }

  /** The first leaf i (from the last one found, or by binary search) where `reached(i)` holds. */
  private find(reached: (i: number) => boolean): number {
    const count = this.leaves.leafCount;
    const hint = this.last;
    if (reached(hint) && (hint === 0 || !reached(hint - 1))) return hint;
    if (hint + 1 < count && reached(hint + 1) && !reached(hint)) return (this.last = hint + 1);
    let lo = 0, hi = count - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (reached(mid)) hi = mid;
      else lo = mid + 1;
    }
    return (this.last = lo);
  }
}
