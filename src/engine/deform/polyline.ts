/**
 * Polyline (skeleton) deformation, 2D (the chapter's "Polyline Deformation" and "2D
 * skeleton-based bending"). A polyline is drawn through the object; each vertex is bound to
 * the polyline once; the user moves the polyline's points; each vertex goes to the same
 * relative place on the moved polyline.
 *
 * Binding, as the chapter builds it: every segment has two boundary lines, the bisector of
 * the angle at each joint and the perpendicular at each end of the polyline. Through the
 * vertex a line is drawn parallel to the segment, between the segment's two boundary lines;
 * the vertex records the segment L, the line's (signed) distance d from the segment, and the
 * ratio r at which the vertex divides that line (the chapter's d2 / d1). Of the segments whose
 * boundary lines hold the vertex, the closest (smallest |d|) is taken.
 *
 * Re-placement, as the chapter says: "a line parallel to the newly positioned segment is
 * constructed d units away and the vertex's new position is the same fraction along this
 * line that it was in the original configuration" - the line again between the segment's
 * boundary lines, now those of the moved polyline. On a bisector the distances to both
 * segments are equal, and the moved bisector holds the one point d from both moved
 * segments, so a vertex moves continuously from one segment's region into the next.
 *
 * In a segment's own frame (start P, unit direction t, left normal n = (-t_y, t_x), length
 * len), the line d from the segment meets the start boundary line at s0 = d a and the end
 * boundary line at s1 = len + d c (s measured along t from P), where with the turn delta at a
 * joint (from the incoming to the outgoing direction, left positive):
 *   a = tan(delta_start / 2) = sin delta / (1 + cos delta),  c = -tan(delta_end / 2),
 * and a = 0 (c = 0) at the first (last) point, where the boundary line is the perpendicular.
 * Then r = (s - s0) / (s1 - s0) and the re-placed vertex is P' + d n' + (s0' + r (s1' - s0')) t'.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireOut } from '../mesh';

/** The chapter's L, d and r of every bound point, one entry a point. */
export interface PolylineBinding {
  /** L: segment L joins polyline points L and L + 1 (0-based). */
  readonly segment: Int32Array;
  /** d: signed distance from the segment's line, positive on the left of its direction. */
  readonly distance: Float64Array;
  /** r: 0 on the boundary line through point L, 1 on the one through point L + 1. */
  readonly ratio: Float64Array;
  /**
   * Segments of the polyline bound to (bindToPolyline sets it); where it is given,
   * deformByPolyline wants a polyline with as many. A binding made by hand to DESIGN.md's
   * three arrays may leave it out: then only its segment indices are checked.
   */
  readonly segmentCount?: number;
}

/** Numbers a segment in a frame: start x, y; unit direction x, y; length; a; c. */
const FRAME = 7;

/**
 * Turns closer than this to a full reversal (1 + cos delta below it, about 1.4e-6 rad from
 * pi) are refused: their bisector runs along the segments and the boundary lines are lost.
 */
const FOLD = 1e-12;

/**
 * Per-segment constants of a polyline (2 numbers a point): start, unit direction, length,
 * and the boundary-line slopes a and c. Refuses fewer than 2 points, coincident consecutive
 * points and segments folded back onto each other.
 */
export function polylineFrame(polyline: Float64Array, field = 'polyline'): Float64Array {
  const count = requireFlatPoints(polyline, 2, field);
  if (count < 2) {
    throw new InvalidInputError(field, `needs at least 2 points, got ${count}`, 'too-few-points', { needed: 2, got: count });
  }
  const m = count - 1;
  const frame = new Float64Array(m * FRAME);
  for (let L = 0; L < m; L++) {
    const px = polyline[2 * L]!, py = polyline[2 * L + 1]!;
    const ex = polyline[2 * L + 2]! - px, ey = polyline[2 * L + 3]! - py;
    const len = Math.hypot(ex, ey);
    if (!(len > 0)) {
      throw new InvalidInputError(field, `points ${L} and ${L + 1} coincide: a segment needs a length`, 'coincident-points',
        { index: L + 1, previous: L });
    }
    const o = L * FRAME;
    frame[o] = px; frame[o + 1] = py; frame[o + 2] = ex / len; frame[o + 3] = ey / len; frame[o + 4] = len;
  }
  for (let j = 1; j < m; j++) {
    // the turn at point j from segment j-1 to segment j: sin delta = t_(j-1) x t_j, and
    // 1 + cos delta = |t_(j-1) + t_j|^2 / 2 (no cancellation near a fold)
    const i = (j - 1) * FRAME, k = j * FRAME;
    const ax = frame[i + 2]!, ay = frame[i + 3]!, bx = frame[k + 2]!, by = frame[k + 3]!;
    const sine = ax * by - ay * bx;
    const sx = ax + bx, sy = ay + by;
    const onePlusCos = (sx * sx + sy * sy) / 2;
    if (!(onePlusCos > FOLD)) {
      throw new InvalidInputError(field, `segments ${j - 1} and ${j} fold back onto each other at point ${j}: no bisector between them`,
        'invalid', { index: j });
    }
    const half = sine / onePlusCos;   // tan(delta / 2)
    frame[k + 5] = half;              // a of segment j: its start line leans forwards on the left of a left turn
    frame[i + 6] = -half;             // c of segment j-1: its end line comes back on the left of a left turn
  }
  return frame;
}

/** Distance from (x, y) to segment L of the frame itself (its end points included). */
function distanceToSegment(frame: Float64Array, L: number, x: number, y: number): number {
  const o = L * FRAME;
  const qx = x - frame[o]!, qy = y - frame[o + 1]!;
  const along = Math.min(frame[o + 4]!, Math.max(0, qx * frame[o + 2]! + qy * frame[o + 3]!));
  return Math.hypot(qx - along * frame[o + 2]!, qy - along * frame[o + 3]!);
}

/**
 * Binds the points of `src` (x, y at every `stride` numbers) to the polyline of `frame`:
 * segment, distance and ratio per point. A point no segment's boundary lines hold (beyond
 * an end of the polyline, or deep on the inside of a bend, past where two boundary lines
 * cross) takes the segment nearest to it, with r outside [0, 1]: that segment's parallel line
 * carried on past its boundary line. Refused (field `field`) only for a point exactly where
 * that line has no length.
 */
export function bindInto(frame: Float64Array, src: Float64Array, stride: number, segment: Int32Array,
  distance: Float64Array, ratio: Float64Array, field = 'points'): void {
  const m = frame.length / FRAME;
  for (let p = 0, o = 0; o < src.length; p++, o += stride) {
    const x = src[o]!, y = src[o + 1]!;
    let best = -1, bestD = 0, bestR = 0, bestAbs = Infinity;
    for (let L = 0; L < m; L++) {
      const f = L * FRAME;
      const qx = x - frame[f]!, qy = y - frame[f + 1]!, tx = frame[f + 2]!, ty = frame[f + 3]!;
      const d = qx * -ty + qy * tx;   // q . n, n = (-t_y, t_x)
      const abs = Math.abs(d);
      if (abs >= bestAbs) continue;
      const s = qx * tx + qy * ty;
      const s0 = d * frame[f + 5]!, s1 = frame[f + 4]! + d * frame[f + 6]!;
      if (s1 > s0 && s >= s0 && s <= s1) {
        best = L; bestD = d; bestAbs = abs; bestR = (s - s0) / (s1 - s0);
      }
    }
    if (best < 0) {
      let nearest = Infinity;
      for (let L = 0; L < m; L++) {
        const e = distanceToSegment(frame, L, x, y);
        if (e < nearest) { nearest = e; best = L; }
      }
      const f = best * FRAME;
      const qx = x - frame[f]!, qy = y - frame[f + 1]!, tx = frame[f + 2]!, ty = frame[f + 3]!;
      bestD = qx * -ty + qy * tx;
      const s0 = bestD * frame[f + 5]!, width = frame[f + 4]! + bestD * frame[f + 6]! - s0;
      if (!(Math.abs(width) > 1e-12 * frame[f + 4]!)) {
        throw new InvalidInputError(field, `point ${p} lies where the boundary lines of segment ${best} cross: it has no ratio there`,
          'invalid', { index: p });
      }
      bestR = (qx * tx + qy * ty - s0) / width;
    }
    segment[p] = best;
    distance[p] = bestD;
    ratio[p] = bestR;
  }
}

/**
 * Re-places bound points on the polyline of `frame`: point p at P'_L + d n'_L +
 * (s0' + r (s1' - s0')) t'_L, written to out at every `stride` numbers; with stride 3, z is
 * copied from `src` (which may be out).
 */
export function placeInto(frame: Float64Array, segment: Int32Array, distance: Float64Array, ratio: Float64Array,
  stride: number, src: Float64Array | null, out: Float64Array): void {
  for (let p = 0, o = 0; p < segment.length; p++, o += stride) {
    const f = segment[p]! * FRAME, d = distance[p]!;
    const tx = frame[f + 2]!, ty = frame[f + 3]!;
    const s0 = d * frame[f + 5]!, s1 = frame[f + 4]! + d * frame[f + 6]!;
    const s = s0 + ratio[p]! * (s1 - s0);
    out[o] = frame[f]! + s * tx - d * ty;
    out[o + 1] = frame[f + 1]! + s * ty + d * tx;
    if (src && stride === 3) out[o + 2] = src[o + 2]!;
  }
}

/**
 * Binds 2D points (2 numbers each) to a 2D polyline (2 numbers a point, at least 2 points,
 * no two consecutive ones equal): the chapter's segment L, signed distance d (left of the
 * segment's direction positive) and ratio r, one of each a point. See the file's comment
 * for the construction and for points no segment's boundary lines hold.
 */
export function bindToPolyline(polyline: Float64Array, points: Float64Array): PolylineBinding {
  const frame = polylineFrame(polyline);
  const count = requireFlatPoints(points, 2, 'points');
  const segment = new Int32Array(count), distance = new Float64Array(count), ratio = new Float64Array(count);
  bindInto(frame, points, 2, segment, distance, ratio);
  return { segment, distance, ratio, segmentCount: frame.length / FRAME };
}

/** Checks a binding against a polyline of `segments` segments: equal lengths, segments in range, finite d and r. */
export function requireBinding(binding: PolylineBinding, segments: number): number {
  if (!binding || !(binding.segment instanceof Int32Array) || !(binding.distance instanceof Float64Array)
    || !(binding.ratio instanceof Float64Array)) {
    throw new InvalidInputError('binding', 'must be a binding made by bindToPolyline');
  }
  const count = binding.segment.length;
  if (binding.distance.length !== count || binding.ratio.length !== count) {
    throw new InvalidInputError('binding', 'must have one segment, distance and ratio a point');
  }
  if (binding.segmentCount !== undefined && binding.segmentCount !== segments) {
    throw new InvalidInputError('polyline', `must have as many points as the polyline bound to (${binding.segmentCount + 1}), got ${segments + 1}`);
  }
  for (let p = 0; p < count; p++) {
    const L = binding.segment[p]!, d = binding.distance[p]!, r = binding.ratio[p]!;
    if (!(L >= 0 && L < segments) || d - d !== 0 || r - r !== 0) {
      throw new InvalidInputError('binding', `entry ${p} is not a binding to this polyline (segment ${L}, d ${d}, r ${r})`, 'invalid', { index: p });
    }
  }
  return count;
}

/**
 * The bound points re-placed relative to `polyline` (the moved polyline, as many points as
 * the one bound to), 2 numbers a point into out: the chapter's re-placement, the line d from
 * the moved segment between its moved boundary lines, the point the same fraction r along.
 */
export function deformByPolyline(binding: PolylineBinding, polyline: Float64Array, out: Float64Array): Float64Array {
  const frame = polylineFrame(polyline);
  const count = requireBinding(binding, frame.length / FRAME);
  requireOut(out, count * 2);
  placeInto(frame, binding.segment, binding.distance, binding.ratio, 2, null, out);
  return out;
}
