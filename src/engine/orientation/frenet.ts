import { carryNormal, rotationMinimizingNormals } from './rotationMinimizing';
import type { PathSamples } from './samples';
import { orthonormalizeAgainst, rotateAbout, signedAngle } from './vectors';

const carried = new Float64Array(3);

/**
 * The sample at step k of a run that starts at sample a and goes forwards; on a closed
 * path it wraps from sample count to sample 0 (the same point) and on.
 */
function along(a: number, k: number, count: number): number {
  return a + k <= count ? a + k : a + k - count - 1;
}

function chord(s: PathSamples, i: number, j: number): number {
  const p = s.points, a = 3 * i, b = 3 * j;
  return Math.hypot(p[b]! - p[a]!, p[b + 1]! - p[a + 1]!, p[b + 2]! - p[a + 2]!);
}

/**
 * Fills the run of straight samples strictly between the good samples a and b = along(a, m):
 * the chapter's remedy. The last good frame is carried through (rotation-minimizing, so it
 * does not turn on its own), and the difference theta between it and the good frame at b,
 * an angle about the tangent, is shared out in proportion to the distance covered: the
 * frame at distance d into a run of length D is turned by theta d / D. That interpolates
 * between the known frames on either side and meets both.
 */
function fillRun(s: PathSamples, normals: Float64Array, a: number, m: number): void {
  const n = s.count;
  let total = 0;
  for (let k = 1; k < m; k++) {
    const from = along(a, k - 1, n), to = along(a, k, n);
    carryNormal(s, normals, from, to);
    total += chord(s, from, to);
  }
  const last = along(a, m - 1, n), b = along(a, m, n);
  carryNormal(s, normals, last, b, carried, 0);
  total += chord(s, last, b);
  const theta = signedAngle(carried, 0, normals, 3 * b, s.tangents, 3 * b);
  let covered = 0;
  for (let k = 1; k < m; k++) {
    const i = along(a, k, n);
    covered += chord(s, along(a, k - 1, n), i);
    const share = total > 0 ? covered / total : k / m;
    rotateAbout(normals, 3 * i, s.tangents, 3 * i, theta * share);
  }
}

/**
 * Frenet normals: N = the curvature vector's direction, the part of P'' perpendicular to
 * T, pointing into the turn. Where the curvature vanishes (straight spans, inflection
 * points, stops) N is undefined, and the chapter's remedy applies: carry the last good
 * frame through and interpolate between the known frames on either side (fillRun). Before
 * the first and after the last good sample the nearest good frame is carried out to the
 * ends; on a closed path the run across the seam is filled like any other. With no good
 * sample at all (a straight line) the frames are the rotation-minimizing ones from `up`.
 * Frenet frames flip where the curve's bending changes side (an inflection): that is the
 * method, and why rotation-minimizing frames are the default.
 */
export function frenetNormals(s: PathSamples, normals: Float64Array, up: ArrayLike<number>, closed: boolean): void {
  const n = s.count;
  let first = -1, last = -1;
  for (let i = 0; i <= n; i++) {
    if (s.straight[i]) continue;
    const o = 3 * i;
    normals[o] = s.curvatures[o]!; normals[o + 1] = s.curvatures[o + 1]!; normals[o + 2] = s.curvatures[o + 2]!;
    orthonormalizeAgainst(normals, o, s.tangents, o);
    if (first < 0) first = i;
    last = i;
  }
  if (first < 0) {
    rotationMinimizingNormals(s, normals, up, closed);
    return;
  }
  for (let a = first, i = first + 1; i <= last; i++) {
    if (s.straight[i]) continue;
    if (i > a + 1) fillRun(s, normals, a, i - a);
    a = i;
  }
  if (closed && (first > 0 || last < n)) {
    // from the last good sample over the seam (count, then 0) to the first
    fillRun(s, normals, last, n + 1 - last + first);
  } else {
    for (let i = first - 1; i >= 0; i--) carryNormal(s, normals, i + 1, i);
    for (let i = last + 1; i <= n; i++) carryNormal(s, normals, i - 1, i);
  }
}
