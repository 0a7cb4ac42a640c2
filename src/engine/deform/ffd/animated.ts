/**
 * Animated FFDs, both of the chapter's ways ("Animated FFDs"):
 *
 * 1. "the control points of an FFD can be animated ... explicitly using keyframe animation":
 *    createKeyedLattice gives some control points each a track of their place over time (a
 *    Vec3Track, anything with evaluate(time, out), or vec3 keys made into one), and setTime(t)
 *    writes every keyed point's place at t into the lattice's controlPoints (the others are
 *    left as they are); any FFD of that lattice (createFfd, a deformer, a hierarchy) then
 *    deforms the object as the lattice is at t.
 *
 * 2. "traversal of an object through the FFD space results in a continuous transformation
 *    of its shape": createLatticeTraversal moves the object's rest positions rigidly along a
 *    PathMotion through a fixed (deformed) lattice and deforms them where they are at each
 *    time. The placement keeps the object where it is at time 0: p(t) = p + P(t) - P(0); with
 *    a frame field of the same curve, it also turns with the path's frame,
 *    p(t) = P(t) + M(t) M(0)^T (p - P(0)), M the frame's columns T, N, B. Each time the
 *    points are where they have never been, so they are registered anew: a pass to place
 *    them, then one to register, weigh and contract (in blocks, as ffdDeformer does), no
 *    allocation.
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import { createVec3Track, type Vec3Key } from '../../keyframes/vec3Track';
import type { FrameField } from '../../orientation/frames';
import type { PathMotion } from '../../speed/pathMotion';
import { requireFinite } from '../../validate';
import { deformInto, prepareLattice, type PreparedLattice } from './ffd';
import { requireLattice, type Lattice } from './lattice';

/** Anything that gives a 3D value at a time: a Vec3Track, a wrapper of a PathMotion. */
export interface Vec3Source {
  evaluate(time: number, out: Float64Array): Float64Array;
}

/** One keyed control point: its index in the lattice and either a track or the keys to make one (createVec3Track). */
export type KeyedPoint = { point: number; track: Vec3Source } | { point: number; keys: ReadonlyArray<Vec3Key> };

export interface KeyedLattice {
  readonly points: Uint32Array;
  /** The earliest and latest key time over the tracks that have them (0 when none do). */
  readonly startTime: number;
  readonly endTime: number;
  /** Writes each keyed point's place at `time` into the lattice's controlPoints. */
  setTime(time: number): void;
}

/** Any lattice with control points, a cylindrical one too. */
interface HasControlPoints { readonly restPoints: Float64Array; readonly controlPoints: Float64Array }

/**
 * Keys some of `lattice`'s control points over time. Refused, the field named: a point index
 * that is not a control point or is keyed twice (`keyed[i].point`), an entry with neither a
 * track nor keys (`keyed[i]`), bad keys (createVec3Track's refusal under `keyed[i].`).
 */
export function createKeyedLattice(lattice: HasControlPoints, keyed: ReadonlyArray<KeyedPoint>): KeyedLattice {
  if (!lattice || !(lattice.controlPoints instanceof Float64Array)) throw new InvalidInputError('lattice', 'must be a lattice with controlPoints');
  if (!Array.isArray(keyed)) throw new InvalidInputError('keyed', 'must be an array of { point, track } or { point, keys }');
  const count = lattice.controlPoints.length / 3;
  const seen = new Set<number>();
  let start = Infinity, end = -Infinity;
  const sources: Vec3Source[] = keyed.map((entry, i) => {
    if (!entry || typeof entry !== 'object') throw new InvalidInputError(`keyed[${i}]`, 'must be { point, track } or { point, keys }');
    const { point } = entry;
    if (!Number.isInteger(point) || point < 0 || point >= count) {
      throw new InvalidInputError(`keyed[${i}].point`, `must be a control point index in [0, ${count - 1}], got ${String(point)}`,
        'out-of-range', { min: 0, max: count - 1, value: String(point) });
    }
    if (seen.has(point)) throw new InvalidInputError(`keyed[${i}].point`, `keys point ${point} a second time`);
    seen.add(point);
    if ('keys' in entry && entry.keys !== undefined) {
      try {
        const track = createVec3Track(entry.keys);
        start = Math.min(start, track.startTime); end = Math.max(end, track.endTime);
        return track;
      } catch (e) {
        if (e instanceof InvalidInputError) throw new InvalidInputError(`keyed[${i}].${e.field}`, e.message.slice(e.field.length + 2), e.code, e.details);
        throw e;
      }
    }
    const track = (entry as { track?: Vec3Source }).track;
    if (!track || typeof track.evaluate !== 'function') throw new InvalidInputError(`keyed[${i}]`, 'must have a track (with evaluate(time, out)) or keys');
    const span = track as Partial<{ startTime: number; endTime: number }>;
    if (typeof span.startTime === 'number' && typeof span.endTime === 'number') { start = Math.min(start, span.startTime); end = Math.max(end, span.endTime); }
    return track;
  });
  const points = Uint32Array.from(keyed.map((k) => k.point));
  const value = new Float64Array(3);
  return {
    points,
    startTime: Number.isFinite(start) ? start : 0,
    endTime: Number.isFinite(end) ? end : 0,
    setTime(time) {
      requireFinite(time, 'time');
      sources.forEach((source, i) => {
        source.evaluate(time, value);
        for (let d = 0; d < 3; d++) {
          if (!Number.isFinite(value[d]!)) throw new InvalidInputError(`keyed[${i}].track`, `gave ${value[d]} at time ${time}`, 'not-finite');
        }
        lattice.controlPoints.set(value, 3 * points[i]!);
      });
    },
  };
}

export interface LatticeTraversalOptions {
  /** Turn the object with the path's frame (a frame field of the motion's own curve). */
  frames?: FrameField;
}

export interface LatticeTraversal {
  readonly durationSec: number;
  /** The object placed at `timeSec` (not deformed): p + P(t) - P(0), or with frames P(t) + M(t) M(0)^T (p - P(0)). */
  place(timeSec: number, out: Float64Array): Float64Array;
  /** The object placed at `timeSec` and deformed by the lattice as it is now. */
  at(timeSec: number, out: Float64Array): Float64Array;
}

/**
 * An object (`positions`, copied) travelling along `motion` through `lattice`, deforming as
 * it goes (see the file's comment). Times are the motion's, 0 to durationSec.
 */
export function createLatticeTraversal(lattice: Lattice, positions: Float64Array, motion: PathMotion, options: LatticeTraversalOptions = {}): LatticeTraversal {
  requireLattice(lattice, 'lattice', false);
  requireFlatPoints(positions, 3, 'positions');
  if (!motion || typeof motion.positionAt !== 'function' || typeof motion.parameterAt !== 'function') {
    throw new InvalidInputError('motion', 'must be a PathMotion (createPathMotion)');
  }
  const frames = options.frames;
  if (frames !== undefined && (!frames || typeof frames.frameAt !== 'function')) throw new InvalidInputError('frames', 'must be a FrameField (createFrameField)');
  const rest = positions.slice();
  const P0 = motion.positionAt(0, new Float64Array(3));
  const M0 = frames ? frames.frameAt(motion.parameterAt(0), new Float64Array(9)) : null;
  const Pt = new Float64Array(3), Mt = new Float64Array(9), R = new Float64Array(9);
  let prepared: PreparedLattice | undefined;

  /** R = M(t) M(0)^T (column-major), the turn since time 0; the identity without frames. */
  const turn = (timeSec: number): void => {
    motion.positionAt(timeSec, Pt);
    R.set([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    if (!frames || !M0) return;
    frames.frameAt(motion.parameterAt(timeSec), Mt);
    // (M M0^T)_rc = sum_k M_rk M0_ck, M_rk = M[3k + r]
    for (let c = 0; c < 3; c++) {
      for (let r = 0; r < 3; r++) R[3 * c + r] = Mt[r]! * M0[c]! + Mt[3 + r]! * M0[3 + c]! + Mt[6 + r]! * M0[6 + c]!;
    }
  };
  const placeInto = (timeSec: number, out: Float64Array, deform: boolean): Float64Array => {
    requireOut(out, rest.length);
    turn(timeSec);
    if (deform) {
      requireLattice(lattice);
      prepared = prepareLattice(lattice, prepared);
    }
    const r0 = R[0]!, r1 = R[1]!, r2 = R[2]!, r3 = R[3]!, r4 = R[4]!, r5 = R[5]!, r6 = R[6]!, r7 = R[7]!, r8 = R[8]!;
    const ox = P0[0]!, oy = P0[1]!, oz = P0[2]!, tx = Pt[0]!, ty = Pt[1]!, tz = Pt[2]!;
    for (let o = 0; o < rest.length; o += 3) {
      const dx = rest[o]! - ox, dy = rest[o + 1]! - oy, dz = rest[o + 2]! - oz;
      out[o] = tx + r0 * dx + r3 * dy + r6 * dz; out[o + 1] = ty + r1 * dx + r4 * dy + r7 * dz; out[o + 2] = tz + r2 * dx + r5 * dy + r8 * dz;
    }
    // then registered, weighed and deformed where they are, in place
    return deform && prepared ? deformInto(prepared, out, out) : out;
  };
  return {
    durationSec: motion.durationSec,
    place: (timeSec, out) => placeInto(timeSec, out, false),
    at: (timeSec, out) => placeInto(timeSec, out, true),
  };
}
