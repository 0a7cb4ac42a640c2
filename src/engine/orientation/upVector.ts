import { InvalidInputError } from '../errors';
import type { Vec3Like } from '../validate';
import { carryNormal, firstSampleOffUp, normalFromUp, PARALLEL_SINE, spreadClosingTwist, upSine } from './rotationMinimizing';
import type { PathSamples } from './samples';

/** The y axis: "head up" in the chapter, and three.js's default camera up. */
export const DEFAULT_UP: readonly [number, number, number] = [0, 1, 0];

/** Copies `up` (3 finite numbers, not all zero) into `out` at unit length; `field` names it in errors. */
export function requireUp(up: Vec3Like | undefined, out: Float64Array, field = 'up'): Float64Array {
  const v = up ?? DEFAULT_UP;
  if (!v || typeof v !== 'object' || v.length !== 3) throw new InvalidInputError(field, 'must be a vector of 3 numbers [x, y, z]');
  for (let k = 0; k < 3; k++) {
    if (typeof v[k] !== 'number' || !Number.isFinite(v[k])) {
      throw new InvalidInputError(field, `coordinate ${'xyz'[k]} must be a finite number, got ${String(v[k])}`);
    }
  }
  const n = Math.hypot(v[0]!, v[1]!, v[2]!);
  if (!(n > 0) || !Number.isFinite(n)) throw new InvalidInputError(field, 'must not be the zero vector: it gives the direction of up');
  out[0] = v[0]! / n; out[1] = v[1]! / n; out[2] = v[2]! / n;
  return out;
}

function refuseAlongPath(): never {
  throw new InvalidInputError('up', 'is parallel to the path at every sample (a straight path along up): the roll about it is undefined; give an up vector that is not along the path');
}

/**
 * World-up normals, the chapter's "head up": N = the part of `up` (unit) perpendicular to
 * T, so the camera's up stays in the vertical plane through its view direction. Where T
 * is parallel to up (within PARALLEL_SINE) that part vanishes; the choice made there is to
 * keep the previous frame's normal, carried to the new tangent by one rotation-minimizing
 * step, and samples before the first usable one are carried back from it. Refuses an `up`
 * along the whole path. Note the normal turns fast near such points: world up is the wrong
 * mode for a path that climbs straight up.
 */
export function worldUpNormals(s: PathSamples, normals: Float64Array, up: ArrayLike<number>): void {
  const start = firstSampleOffUp(s, up);
  if (start < 0) refuseAlongPath();
  normalFromUp(s, normals, start, up);
  for (let i = start + 1; i <= s.count; i++) {
    if (upSine(s, i, up) > PARALLEL_SINE) normalFromUp(s, normals, i, up);
    else carryNormal(s, normals, i - 1, i);
  }
  for (let i = start - 1; i >= 0; i--) carryNormal(s, normals, i + 1, i);
}

/**
 * One step of the chapter's incremental update from sample `from` to `to`: with w the
 * new view direction (T) and v_old the previous up (N), u = w x v_old and v = u x w, the
 * new up. (u is the frame's binormal B = T x N.) It is v_old with its part along w taken
 * out, the projection method; where w has turned onto v_old (u ~ 0) it falls back to a
 * rotation-minimizing step.
 */
function incrementalStep(s: PathSamples, normals: Float64Array, from: number, to: number): void {
  const t = s.tangents, w = 3 * to, o = 3 * from;
  const wx = t[w]!, wy = t[w + 1]!, wz = t[w + 2]!;
  const vx = normals[o]!, vy = normals[o + 1]!, vz = normals[o + 2]!;
  const ux = wy * vz - wz * vy, uy = wz * vx - wx * vz, uz = wx * vy - wy * vx;
  const un = Math.hypot(ux, uy, uz);
  if (!(un > PARALLEL_SINE)) {
    carryNormal(s, normals, from, to);
    return;
  }
  // v = u x w with u unit and perpendicular to the unit w: already unit
  const x = (uy * wz - uz * wy) / un, y = (uz * wx - ux * wz) / un, z = (ux * wy - uy * wx) / un;
  const n = Math.hypot(x, y, z);
  normals[w] = x / n; normals[w + 1] = y / n; normals[w + 2] = z / n;
}

/**
 * Incremental up-vector normals (the chapter's "if an initial up vector is provided you can
 * adjust the local coordinate system with every change of position"): starting from `up`
 * (unit) made perpendicular to T at the first sample where it is not along T, each next
 * normal is u = w x v_old, v = u x w (incrementalStep), which keeps the previous up and
 * never flips. Samples before the start are updated backwards from it. It is the
 * projection method, a first-order approximation of rotation-minimizing frames. Refuses
 * an `up` along the whole path. With `closed`, the leftover twist is spread along the path.
 */
export function incrementalUpNormals(s: PathSamples, normals: Float64Array, up: ArrayLike<number>, closed: boolean): void {
  const start = firstSampleOffUp(s, up);
  if (start < 0) refuseAlongPath();
  normalFromUp(s, normals, start, up);
  for (let i = start + 1; i <= s.count; i++) incrementalStep(s, normals, i - 1, i);
  for (let i = start - 1; i >= 0; i--) incrementalStep(s, normals, i + 1, i);
  if (closed) spreadClosingTwist(s, normals);
}
