import type { PathSamples } from './samples';
import { doubleReflect, orthonormalizeAgainst, rotateAbout, rotateMinimally, signedAngle } from './vectors';

/**
 * `up` counts as parallel to the tangent when the sine of the angle between them is below
 * this (about 0.2 arc seconds): the part of up perpendicular to T is then mostly rounding.
 */
export const PARALLEL_SINE = 1e-6;

/** Chords shorter than this fraction of the path join coincident samples (see doubleReflect). */
const TINY_CHORD = 1e-14;

const carried = new Float64Array(3);

/** The sine of the angle between the unit vector `up` and the tangent at sample i. */
export function upSine(s: PathSamples, i: number, up: ArrayLike<number>): number {
  const t = s.tangents, o = 3 * i;
  const x = up[1]! * t[o + 2]! - up[2]! * t[o + 1]!;
  const y = up[2]! * t[o]! - up[0]! * t[o + 2]!;
  const z = up[0]! * t[o + 1]! - up[1]! * t[o]!;
  return Math.hypot(x, y, z);
}

/** The first sample whose tangent is not parallel to the unit vector `up`, or -1. */
export function firstSampleOffUp(s: PathSamples, up: ArrayLike<number>): number {
  for (let i = 0; i <= s.count; i++) if (upSine(s, i, up) > PARALLEL_SINE) return i;
  return -1;
}

/** Sets the normal at sample i to the part of `up` perpendicular to the tangent there, unit ("head up"). */
export function normalFromUp(s: PathSamples, normals: Float64Array, i: number, up: ArrayLike<number>): void {
  const o = 3 * i;
  normals[o] = up[0]!; normals[o + 1] = up[1]!; normals[o + 2] = up[2]!;
  orthonormalizeAgainst(normals, o, s.tangents, o);
}

/**
 * Carries the normal at sample `from` to the neighbouring sample `to`, keeping it as
 * unturned as possible: one double reflection step, or, across the seam of a closed path
 * (samples count and 0 share a point), the smallest rotation between the two tangents.
 */
export function carryNormal(s: PathSamples, normals: Float64Array, from: number, to: number, out: Float64Array = normals, io = 3 * to): void {
  const n = s.count;
  if ((from === n && to === 0) || (from === 0 && to === n)) {
    rotateMinimally(out, io, normals, 3 * from, s.tangents, 3 * from, s.tangents, 3 * to);
    return;
  }
  const tiny = TINY_CHORD * s.length;
  doubleReflect(out, io, normals, 3 * from, s.points, s.tangents, 3 * from, s.points, s.tangents, 3 * to, tiny * tiny);
}

/** Carries the normal at sample `start` to every other sample, forwards and backwards. */
export function carryFrom(s: PathSamples, normals: Float64Array, start: number): void {
  for (let i = start + 1; i <= s.count; i++) carryNormal(s, normals, i - 1, i);
  for (let i = start - 1; i >= 0; i--) carryNormal(s, normals, i + 1, i);
}

/**
 * Spreads the leftover twist of a closed path evenly along it. Frames carried once round a
 * closed path come back turned about the tangent by some angle phi (the holonomy; for a
 * rotation-minimizing frame, the total torsion plus the area the tangent sweeps on the
 * sphere). Turning the frame at distance s by -phi s / L (L the path's length) makes the
 * last frame agree with the first and adds the same small twist rate everywhere, as Wang et
 * al. (2008, section 6) suggest. phi is taken in (-pi, pi]: the smallest correction.
 */
export function spreadClosingTwist(s: PathSamples, normals: Float64Array): void {
  const n = s.count, end = 3 * n;
  // where the first frame's normal would be at the last sample's tangent
  rotateMinimally(carried, 0, normals, 0, s.tangents, 0, s.tangents, end);
  const phi = signedAngle(carried, 0, normals, end, s.tangents, end);
  if (phi === 0) return;
  for (let i = 1; i <= n; i++) rotateAbout(normals, 3 * i, s.tangents, 3 * i, (-phi * s.distances[i]!) / s.length);
}

/**
 * Rotation-minimizing normals by double reflection (Wang, Juttler, Zheng and Liu 2008): the
 * frame turns about the tangent as little as the path allows, so it never flips and never
 * spins on its own. It starts "head up": at the first sample whose tangent is not along
 * `up` (unit), the normal is the part of `up` perpendicular to T; samples before it are
 * carried back from there. If `up` is along the whole path (a straight path along up), it
 * starts from the world axis least aligned with the path. With `closed`, the leftover twist
 * is spread along the path (spreadClosingTwist).
 */
export function rotationMinimizingNormals(s: PathSamples, normals: Float64Array, up: ArrayLike<number>, closed: boolean): void {
  const start = firstSampleOffUp(s, up);
  if (start < 0) {
    // up is along the path everywhere: orthonormalizing T against itself picks the least aligned axis
    normals.set(s.tangents.subarray(0, 3), 0);
    orthonormalizeAgainst(normals, 0, s.tangents, 0);
    carryFrom(s, normals, 0);
  } else {
    normalFromUp(s, normals, start, up);
    carryFrom(s, normals, start);
  }
  if (closed) spreadClosingTwist(s, normals);
}
