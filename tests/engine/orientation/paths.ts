/**
 * The paths the orientation tests fly: analytic curves with closed-form frames (a helix, a
 * circle), the demo set of the camera-path issue (a helix, a planar S-curve with an
 * inflection, a road with a straight and a loop), and the checks every frame must pass.
 */
import { expect } from 'vitest';
import { createCurve, type Curve, type Frames } from '../../../src/engine/index';
import type { Point3 } from '../../helpers/seeded';

/** A Curve from closed-form P, P', P'' (all of the interface the orientation code reads). */
function analytic(
  point: (u: number, o: Float64Array) => void, first: (u: number, o: Float64Array) => void, second: (u: number, o: Float64Array) => void,
): Curve {
  const at = (f: (u: number, o: Float64Array) => void) => (u: number, out = new Float64Array(3)) => { f(u, out); return out; };
  return {
    kind: 'hermite',
    segmentCount: 1,
    interpolating: true,
    point: at(point),
    derivative: at(first),
    secondDerivative: at(second),
    pointsInto: (us, out) => {
      const p = new Float64Array(3);
      for (let i = 0; i < us.length; i++) { point(us[i]!, p); out.set(p, 3 * i); }
      return out;
    },
  };
}

/**
 * The helix P(theta) = (r cos theta, r sin theta, c theta), theta = 2 pi turns u, about z.
 * With a = sqrt(r^2 + c^2): kappa = r / a^2, tau = c / a^2, ds/dtheta = a, and the Frenet frame
 *   T = (-r sin, r cos, c) / a,  N = (-cos, -sin, 0),  B = T x N = (c sin, -c cos, r) / a.
 */
export interface Helix {
  readonly curve: Curve;
  readonly r: number;
  readonly c: number;
  readonly turns: number;
  readonly a: number;
  theta(u: number): number;
  tangent(theta: number): number[];
  normal(theta: number): number[];
  binormal(theta: number): number[];
}

export function helix(r: number, c: number, turns: number): Helix {
  const w = 2 * Math.PI * turns, a = Math.hypot(r, c);
  const curve = analytic(
    (u, o) => { const t = w * u; o[0] = r * Math.cos(t); o[1] = r * Math.sin(t); o[2] = c * t; },
    (u, o) => { const t = w * u; o[0] = -r * w * Math.sin(t); o[1] = r * w * Math.cos(t); o[2] = c * w; },
    (u, o) => { const t = w * u; o[0] = -r * w * w * Math.cos(t); o[1] = -r * w * w * Math.sin(t); o[2] = 0; },
  );
  return {
    curve, r, c, turns, a,
    theta: (u) => w * u,
    tangent: (t) => [(-r * Math.sin(t)) / a, (r * Math.cos(t)) / a, c / a],
    normal: (t) => [-Math.cos(t), -Math.sin(t), 0],
    binormal: (t) => [(c * Math.sin(t)) / a, (-c * Math.cos(t)) / a, r / a],
  };
}

/**
 * A circle of radius R in the ground plane (y = 0), starting at the origin heading +x.
 * sign +1 turns left (towards -z: with up +y the right is T x N = x x y = +z), -1 right:
 *   P(theta) = (R sin theta, 0, sign R (cos theta - 1)), theta = 2 pi u.
 */
export function groundCircle(R: number, sign: 1 | -1): Curve {
  const w = 2 * Math.PI;
  return analytic(
    (u, o) => { const t = w * u; o[0] = R * Math.sin(t); o[1] = 0; o[2] = sign * R * (Math.cos(t) - 1); },
    (u, o) => { const t = w * u; o[0] = R * w * Math.cos(t); o[1] = 0; o[2] = -sign * R * w * Math.sin(t); },
    (u, o) => { const t = w * u; o[0] = -R * w * w * Math.sin(t); o[1] = 0; o[2] = -sign * R * w * w * Math.cos(t); },
  );
}

// the demo set of the camera-path issue, as Catmull-Rom splines an animator would key

/** A helix about the y axis, radius 3, rising 0.4 per radian, three turns, 8 keys per turn. */
export const DEMO_HELIX: Point3[] = Array.from({ length: 25 }, (_, k) => {
  const t = (k * Math.PI) / 4;
  return [3 * Math.cos(t), 0.4 * t, 3 * Math.sin(t)];
});
/**
 * One cubic Bezier in the ground plane whose control points zigzag across the chord: an S,
 * point-symmetric about its middle, so the inflection is at u = 1/2 exactly:
 * P''(1/2) = 3 (P3 - P2 - P1 + P0) = 3 ((20, 0, 0) - (14, 0, -6) - (6, 0, 6)) = 0.
 */
export const DEMO_S_CURVE: Point3[] = [[0, 0, 0], [6, 0, 6], [14, 0, -6], [20, 0, 0]];
/** 20 straight along +x, a left loop of radius 5 that climbs 2 to pass over itself, then straight on. */
export const DEMO_ROAD: Point3[] = [
  [-20, 0, 0], [-15, 0, 0], [-10, 0, 0], [-5, 0, 0],
  ...Array.from({ length: 9 }, (_, k): Point3 => {
    const t = (k * Math.PI) / 4;
    return [5 * Math.sin(t), (2 * k) / 8, -5 + 5 * Math.cos(t)];
  }),
  [5, 2, 0], [10, 2, 0], [15, 2, 0],
];

export const DEMO_CURVES: ReadonlyArray<{ name: string; curve: Curve }> = [
  { name: 'helix', curve: createCurve({ kind: 'catmull-rom', points: DEMO_HELIX, parameterization: 'centripetal' }) },
  { name: 'S-curve', curve: createCurve({ kind: 'bezier', points: DEMO_S_CURVE }) },
  { name: 'road', curve: createCurve({ kind: 'catmull-rom', points: DEMO_ROAD, parameterization: 'centripetal' }) },
];

export const vec = (a: ArrayLike<number>, i: number): number[] => [a[3 * i]!, a[3 * i + 1]!, a[3 * i + 2]!];
export const dot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;

/** The angle between two vectors, accurate near 0 and pi: atan2(|a x b|, a . b). */
export function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const cx = a[1]! * b[2]! - a[2]! * b[1]!, cy = a[2]! * b[0]! - a[0]! * b[2]!, cz = a[0]! * b[1]! - a[1]! * b[0]!;
  return Math.atan2(Math.hypot(cx, cy, cz), dot(a, b));
}

/** The largest angle between successive vectors of a flat list. */
export function largestStep(list: Float64Array): number {
  let worst = 0;
  for (let i = 0; i + 1 < list.length / 3; i++) worst = Math.max(worst, angleBetween(vec(list, i), vec(list, i + 1)));
  return worst;
}

/**
 * The largest departure from an orthonormal right-handed frame over all samples:
 * | |T|-1 |, | |N|-1 |, | |B|-1 |, |T.N|, |T.B|, |N.B| and |B - T x N| (each coordinate).
 */
export function orthonormalityError(f: Frames): number {
  let worst = 0;
  for (let i = 0; i < f.tangents.length / 3; i++) {
    const t = vec(f.tangents, i), n = vec(f.normals, i), b = vec(f.binormals, i);
    const txn = [t[1]! * n[2]! - t[2]! * n[1]!, t[2]! * n[0]! - t[0]! * n[2]!, t[0]! * n[1]! - t[1]! * n[0]!];
    worst = Math.max(worst,
      Math.abs(Math.hypot(...t) - 1), Math.abs(Math.hypot(...n) - 1), Math.abs(Math.hypot(...b) - 1),
      Math.abs(dot(t, n)), Math.abs(dot(t, b)), Math.abs(dot(n, b)),
      ...b.map((x, k) => Math.abs(x - txn[k]!)));
  }
  return worst;
}

/** Asserts the frames have count + 1 samples of 3 numbers each. */
export function expectFrameCount(f: Frames, count: number): void {
  expect(f.tangents).toBeInstanceOf(Float64Array);
  expect(f.normals).toBeInstanceOf(Float64Array);
  expect(f.binormals).toBeInstanceOf(Float64Array);
  expect(f.tangents.length).toBe(3 * (count + 1));
  expect(f.normals.length).toBe(3 * (count + 1));
  expect(f.binormals.length).toBe(3 * (count + 1));
}

/** The unit tangent of `curve` at u, straight from its derivative. */
export function unitTangent(curve: Curve, u: number): number[] {
  const d = curve.derivative(u);
  const n = Math.hypot(d[0]!, d[1]!, d[2]!);
  return [d[0]! / n, d[1]! / n, d[2]! / n];
}
