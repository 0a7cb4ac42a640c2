import { InvalidInputError } from '../errors';
import { requireFinite, type Vec3Like } from '../validate';
import { eulerFromQuat, quatFromEuler, type EulerOrder } from './conversions';
import type { OrientationCurve } from './orientationCurve';
import type { QuatLike } from './quaternion';

/** Orientation from Euler angles, each channel a curve of its own through the keys' angles. */
export interface EulerSpline extends OrientationCurve {
  readonly order: EulerOrder;
  /** The keys' angles as used, radians, 3 a key. */
  readonly angles: Float64Array;
  /** The three angles (radians) at u, before they are turned into a rotation. */
  anglesAt(u: number, out?: Float64Array): Float64Array;
}

const scratch = new Float64Array(3);

/**
 * Orientation keys as three angle channels, each interpolated on its own (Blender's default
 * for rotation, and the chapter's fixed-angle representation): a key's angles are whatever
 * was typed, so 0 to 2 pi on one channel spins a full turn, which no interpolation between
 * orientations can (a quaternion path takes the shorter way, under half a turn). Each channel
 * is a cubic Hermite curve with Catmull-Rom slopes, (a_{i+1} - a_{i-1}) / (t_{i+1} - t_{i-1}),
 * one-sided at the ends, in key time when `keyTimesSec` is given (so the turning is smooth in
 * time with uneven keys) and in key index otherwise; then R = the axis rotations in `order`.
 * Like any Euler scheme it is not rotation-invariant: the same orientations in another
 * order turn along another path, and near gimbal lock the channels swing.
 */
export function createEulerSpline(anglesRad: ReadonlyArray<Vec3Like>, options: { order?: EulerOrder; keyTimesSec?: ReadonlyArray<number> } = {}): EulerSpline {
  const order = options.order ?? 'YXZ';
  if (!Array.isArray(anglesRad) || anglesRad.length < 2) {
    throw new InvalidInputError('angles', `needs at least 2 keys, got ${Array.isArray(anglesRad) ? anglesRad.length : String(anglesRad)}`, 'too-few-points', { needed: 2, got: Array.isArray(anglesRad) ? anglesRad.length : 0 });
  }
  const count = anglesRad.length;
  const angles = new Float64Array(count * 3);
  anglesRad.forEach((a, i) => {
    for (let d = 0; d < 3; d++) angles[i * 3 + d] = requireFinite(a?.[d] as number, `angles[${i}][${d}]`);
  });
  const times = new Float64Array(count);
  if (options.keyTimesSec) {
    if (options.keyTimesSec.length !== count) throw new InvalidInputError('keyTimesSec', `needs one time per key (${count}), got ${options.keyTimesSec.length}`);
    options.keyTimesSec.forEach((t, i) => {
      times[i] = requireFinite(t, `keyTimesSec[${i}]`);
      if (i > 0 && !(times[i]! > times[i - 1]!)) throw new InvalidInputError(`keyTimesSec[${i}]`, `must be later than the key before (${times[i - 1]}), got ${t}`);
    });
  } else {
    for (let i = 0; i < count; i++) times[i] = i;
  }
  // the slope of each channel at each key, d angle / d time
  const slopes = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    const a = Math.max(0, i - 1), b = Math.min(count - 1, i + 1);
    for (let d = 0; d < 3; d++) slopes[i * 3 + d] = (angles[b * 3 + d]! - angles[a * 3 + d]!) / (times[b]! - times[a]!);
  }
  const segmentCount = count - 1;
  const anglesAt = (u: number, out = new Float64Array(3)): Float64Array => {
    if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
    const scaled = u * segmentCount;
    const i = Math.min(segmentCount - 1, Math.floor(scaled));
    const v = scaled - i;
    const h = times[i + 1]! - times[i]!;
    // the cubic Hermite basis, slopes scaled from time to the segment's own [0, 1]
    const v2 = v * v, v3 = v2 * v;
    const h00 = 2 * v3 - 3 * v2 + 1, h10 = v3 - 2 * v2 + v, h01 = -2 * v3 + 3 * v2, h11 = v3 - v2;
    for (let d = 0; d < 3; d++) {
      out[d] = h00 * angles[i * 3 + d]! + h10 * h * slopes[i * 3 + d]! + h01 * angles[(i + 1) * 3 + d]! + h11 * h * slopes[(i + 1) * 3 + d]!;
    }
    return out;
  };
  return {
    order, angles, segmentCount, anglesAt,
    at: (u, out = new Float64Array(4)) => quatFromEuler(out, anglesAt(u, scratch), order),
  };
}

/**
 * The Euler angles of `q` in `order` nearest `near` (radians), channel by channel: each
 * angle moved by whole turns to lie within half a turn of `near`'s, and of the two triples
 * that give every rotation (a, b, c) and (a + pi, pi - b, c + pi) the one closer to `near`.
 * A key set from an orientation (a gizmo, "key at playhead") then continues the channels
 * of the key before instead of jumping back by 360 degrees.
 */
export function eulerNear(out: Float64Array, q: QuatLike, order: EulerOrder, near: Vec3Like): Float64Array {
  eulerFromQuat(out, q, order);
  const first = order[0]!, second = order[1]!, third = order[2]!;
  const axis = (letter: string) => 'XYZ'.indexOf(letter);
  const a = axis(first), b = axis(second), c = axis(third);
  const wrap = (x: number, toward: number) => x + 2 * Math.PI * Math.round((toward - x) / (2 * Math.PI));
  const candidate = (flip: boolean): [number, number, number] => {
    const t: [number, number, number] = [0, 0, 0];
    t[a] = wrap(out[a]! + (flip ? Math.PI : 0), near[a]!);
    t[b] = wrap(flip ? Math.PI - out[b]! : out[b]!, near[b]!);
    t[c] = wrap(out[c]! + (flip ? Math.PI : 0), near[c]!);
    return t;
  };
  const distance = (t: number[]) => Math.abs(t[0]! - near[0]!) + Math.abs(t[1]! - near[1]!) + Math.abs(t[2]! - near[2]!);
  const plain = candidate(false), flipped = candidate(true);
  out.set(distance(flipped) < distance(plain) ? flipped : plain);
  return out;
}
