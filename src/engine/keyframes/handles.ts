import type { CheckedKeys, Handle } from './keys';

/**
 * Both handles of every key, 2 numbers ([dt, dv]) a key in each array: what the track's
 * `keys` report, before an overlong handle is scaled into its segment (bezierSegment.ts).
 */
export interface ResolvedHandles {
  readonly inHandle: Float64Array;
  readonly outHandle: Float64Array;
}

/**
 * Resolves every key's handles from its handle type (Blender's F-curve handles, as the
 * contract in DESIGN.md words them):
 *
 * - 'auto': both handles along m = (v_next - v_prev) / (t_next - t_prev), the chord of the
 *   neighbours (Catmull-Rom's slope on uneven times), each a third of its own neighbouring
 *   interval long in time; flat at the first and last key. Blender's HD_AUTO takes the
 *   mean of the two secants and 0.39 of the interval; the contract's choice puts every
 *   handle at a third, so an auto segment runs linearly in time (no time solve) and is a
 *   Hermite cubic with tangent m, which glTF's CUBICSPLINE holds exactly.
 * - 'auto-clamped': flat at a key not strictly between its neighbours' values (and at the
 *   ends); elsewhere auto, cut back so that neither handle's value passes its neighbour's
 *   key: |m| <= |v - v_prev| / dt_in and |m| <= |v_next - v| / dt_out. That is Blender's
 *   HD_AUTO_ANIM, which moves the violating handle onto the neighbour's value and turns the
 *   other onto its line: both keep one slope, so the curve stays C1, and each Bezier
 *   segment between two such keys has its four control values within [v_a, v_b], so by the
 *   convex hull it never overshoots a key. m lies between the two secants, so it can pass
 *   3 times at most one of them: only one side ever cuts (Blender aligns to the left one
 *   when both would, which here cannot happen).
 * - 'vector': each handle a third of the way to its neighbouring key (a segment between
 *   two vector keys is the straight line, at constant speed in time); at an end the
 *   missing handle mirrors the other (Blender's phantom neighbour 2 P - P_next).
 * - 'free': the handles given; 'aligned': the given out handle's direction wins and the in
 *   handle is turned onto its line, keeping its own length (Euclidean in (dt, dv), as in
 *   Blender's graph editor; with an out handle of length 0 there is no direction and the
 *   in handle stays). A free or aligned key missing a handle gets the auto-clamped one.
 *
 * Time never runs backwards at a key: a given in handle with dt > 0 or out handle with
 * dt < 0 is put at dt = 0, its dv kept (a vertical handle, as Blender clamps handle times
 * to their side of the key). At the first key the missing in interval is the out one
 * mirrored, at the last the other way round; a track of one key has handles of length 0.
 */
export function resolveHandles(keys: CheckedKeys): ResolvedHandles {
  const { times: t, values: v, handleType } = keys;
  const n = t.length;
  const inHandle = new Float64Array(2 * n), outHandle = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const hasPrev = i > 0, hasNext = i + 1 < n;
    const dtBefore = hasPrev ? (t[i]! - t[i - 1]!) / 3 : hasNext ? (t[i + 1]! - t[i]!) / 3 : 0;
    const dtAfter = hasNext ? (t[i + 1]! - t[i]!) / 3 : dtBefore;
    const type = handleType[i]!;
    if (type === 'vector') {
      const outDt = hasNext ? dtAfter : dtBefore, outDv = hasNext ? (v[i + 1]! - v[i]!) / 3 : hasPrev ? (v[i]! - v[i - 1]!) / 3 : 0;
      const inDt = hasPrev ? -dtBefore : -outDt, inDv = hasPrev ? (v[i - 1]! - v[i]!) / 3 : -outDv;
      set(inHandle, i, inDt, inDv);
      set(outHandle, i, outDt, outDv);
      continue;
    }
    const m = autoSlope(t, v, i, type !== 'auto');
    const given = type === 'free' || type === 'aligned';
    const inGiven = given ? keys.inHandle[i]! : null, outGiven = given ? keys.outHandle[i]! : null;
    let inDt = -dtBefore, inDv = -m * dtBefore, outDt = dtAfter, outDv = m * dtAfter;
    if (outGiven) [outDt, outDv] = [Math.max(0, outGiven[0]), outGiven[1]];
    if (inGiven) [inDt, inDv] = [inGiven[0] > 0 ? 0 : inGiven[0], inGiven[1]];
    if (type === 'aligned' && (inGiven || outGiven)) {
      const outLength = Math.hypot(outDt, outDv);
      if (outLength > 0) {
        // the unit direction first: |in| / |out| overflows for an out handle of subnormal length
        const inLength = Math.hypot(inDt, inDv);
        inDt = -(outDt / outLength) * inLength;
        inDv = -(outDv / outLength) * inLength;
      }
    }
    set(inHandle, i, inDt, inDv);
    set(outHandle, i, outDt, outDv);
  }
  return { inHandle, outHandle };
}

function set(handles: Float64Array, i: number, dt: number, dv: number): void {
  // + 0 turns -0 (a flat handle's -m dt with m = 0) into 0, so keys report plain zeros
  handles[2 * i] = dt + 0;
  handles[2 * i + 1] = dv + 0;
}

/**
 * The slope of key i's auto handles (see resolveHandles): 0 at the ends; the neighbours'
 * chord; when `clamped`, 0 at a key not strictly between its neighbours' values, and no
 * steeper than would carry a handle a third of an interval long past the neighbouring
 * value (3 times that side's secant).
 */
function autoSlope(t: Float64Array, v: Float64Array, i: number, clamped: boolean): number {
  if (i === 0 || i + 1 === t.length) return 0;
  const before = v[i]! - v[i - 1]!, after = v[i + 1]! - v[i]!;
  // signs compared, not multiplied: a product of two tiny differences can underflow to 0
  if (clamped && !((before > 0 && after > 0) || (before < 0 && after < 0))) return 0;
  const m = (v[i + 1]! - v[i - 1]!) / (t[i + 1]! - t[i - 1]!);
  if (!clamped) return m;
  const bound = Math.min(Math.abs(before) / ((t[i]! - t[i - 1]!) / 3), Math.abs(after) / ((t[i + 1]! - t[i]!) / 3));
  return Math.abs(m) > bound ? Math.sign(m) * bound : m;
}

/** Handle i of a resolved array, as the [dt, dv] pair the track's `keys` report. */
export function handleAt(handles: Float64Array, i: number): Handle {
  return [handles[2 * i]!, handles[2 * i + 1]!];
}
