/**
 * The test curves every arc-length test measures, each with its length from the
 * independent reference in tests/reference (or a closed form).
 */
import { expect } from 'vitest';
import { createCurve, type Curve } from '../../../src/engine/index';
import {
  arcLengthReference, bezierSpeed, segmentJoins, type Point3, type Speed,
} from '../../reference/arcLengthReference';

export interface Shape {
  readonly name: string;
  readonly curve: Curve;
  /** |dP/du| as the reference integrates it. */
  readonly speed: Speed;
  /** The reference length over [from, to] (default 0 and 1). */
  readonly reference: (from?: number, to?: number) => number;
  /** The length over [0, 1]: closed form where one exists, else the reference. */
  readonly length: number;
  /** Built from straight segments only (what 'analytic' accepts). */
  readonly polyline: boolean;
  /** Has polynomial segments (what 'forward-differencing' accepts). */
  readonly polynomial: boolean;
  /** The speed is smooth and far from zero: where plain Gauss converges fast. */
  readonly smooth: boolean;
  /** The control points, for the Bezier and polyline shapes (to move them rigidly). */
  readonly points?: readonly Point3[];
}

/** Reference length of a shape over [from, to]. */
export function referenceLength(shape: Shape, from = 0, to = 1): number {
  return shape.reference(from, to);
}

/** Few panels between the reference's (graded) breakpoints keep it fast. */
const REFERENCE_OPTIONS = { initialPanels: 1 };

function bezierShape(name: string, points: Point3[], extra: Partial<Shape> = {}): Shape {
  const curve = createCurve({ kind: 'bezier', points });
  const speed = bezierSpeed(points);
  const reference = arcLengthReference(speed, segmentJoins(curve.segmentCount), REFERENCE_OPTIONS);
  return {
    name, curve, speed, reference, length: reference(), polyline: false, polynomial: true, smooth: true, points, ...extra,
  };
}

function speedOf(curve: Curve): Speed {
  const d = new Float64Array(3);
  return (u) => {
    curve.derivative(u, d);
    return Math.hypot(d[0]!, d[1]!, d[2]!);
  };
}

/** Three straight pieces of lengths 5, 12 and 7 (3-4-5, 0-0-12, 2-3-6 triangles): 24 in all. */
export const POLYLINE_POINTS: Point3[] = [[0, 0, 0], [3, 4, 0], [3, 4, 12], [5, 7, 18]];
export const straightPolyline: Shape = {
  name: 'straight polyline',
  curve: createCurve({ kind: 'polyline', points: POLYLINE_POINTS }),
  speed: (u) => (u < 1 / 3 ? 15 : u < 2 / 3 ? 36 : 21), // |segment| * 3 segments
  reference: arcLengthReference((u) => (u < 1 / 3 ? 15 : u < 2 / 3 ? 36 : 21), [1 / 3, 2 / 3], { initialPanels: 1 }),
  length: 24, // 5 + 12 + 7
  polyline: true, polynomial: true, smooth: true, points: POLYLINE_POINTS,
};

/**
 * A straight cubic Bezier with evenly spaced control points: P(u) = (1,1,1) + u (3,6,6),
 * so c2 = c3 = 0 and the length is |(3,6,6)| = 9.
 */
export const straightCubic: Shape = {
  ...bezierShape('straight cubic', [[1, 1, 1], [2, 3, 3], [3, 5, 5], [4, 7, 7]]),
  length: 9, // sqrt(9 + 36 + 36)
  polyline: true,
};

/**
 * The parabola y = x^2, x in [0, 1], as a degree-elevated quadratic Bezier (Q0 = (0,0),
 * Q1 = (1/2, 0), Q2 = (1, 1) -> B = Q0, Q0/3 + 2Q1/3, 2Q1/3 + Q2/3, Q2). x(u) = u, so the
 * speed is sqrt(1 + 4u^2) and L = sqrt(5)/2 + asinh(2)/4 = 1.4789428575445974.
 */
export const gentleParabola: Shape = {
  ...bezierShape('gentle parabola', [[0, 0, 0], [1 / 3, 0, 0], [2 / 3, 1 / 3, 0], [1, 1, 0]]),
  length: Math.sqrt(5) / 2 + Math.asinh(2) / 4,
};

/** A cubic that swings out and back across its own start: a tight, non-planar loop. */
export const tightLoop: Shape = bezierShape('tight loop', [[0, 0, 0], [5, 4, 1], [-5, 4, -1], [0.2, 0, 0]]);

/**
 * B = (0,0,0), (1,1,0), (0,1,eps), (1,0,0): with eps = 0 this is an exact cusp at u = 1/2
 * (x' = 3(1-2u)^2, y' = 3(1-2u)); the z offset leaves a speed of only 3 eps / 4 = 7.5e-4
 * there, against about 3 at the ends.
 */
export const NEAR_CUSP_EPS = 1e-3;
export const nearCusp: Shape = bezierShape('near-cusp', [[0, 0, 0], [1, 1, 0], [0, 1, NEAR_CUSP_EPS], [1, 0, 0]], { smooth: false });

/**
 * A Pythagorean-hodograph cubic: P'(u) = (a^2 - b^2, 2ab, 0) with a = 1 + u, b = u, so
 * |P'| = a^2 + b^2 = 1 + 2u + 2u^2, a polynomial, and L = 1 + 1 + 2/3 = 8/3 exactly.
 * P(u) = (u + u^2, u^2 + 2u^3/3, 0); Bezier points from the monomials c1 = (1, 0),
 * c2 = (1, 1), c3 = (0, 2/3): B1 = c1/3, B2 = c2/3 + 2 B1, B3 = P(1).
 */
export const phCubic: Shape = {
  ...bezierShape('PH cubic', [[0, 0, 0], [1 / 3, 0, 0], [1, 1 / 3, 0], [2, 5 / 3, 0]]),
  length: 8 / 3,
};

/** Catmull-Rom through five points: four C1 segments. */
export const catmullRom: Shape = (() => {
  const curve = createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, -1, 0], [6, 0, 2]] });
  const speed = speedOf(curve);
  const reference = arcLengthReference(speed, segmentJoins(curve.segmentCount), REFERENCE_OPTIONS);
  return {
    name: 'catmull-rom, 4 segments', curve, speed, reference, length: reference(), polyline: false, polynomial: true, smooth: true,
  };
})();

/** The one quartic through five points (Lagrange): a polynomial of degree 4, not 3. */
export const lagrangeQuartic: Shape = (() => {
  const curve = createCurve({ kind: 'lagrange', points: [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0], [4, 0, 2]] });
  const speed = speedOf(curve);
  const reference = arcLengthReference(speed, [], REFERENCE_OPTIONS);
  // smooth, but its speed swings from 51 to 4.3 over one polynomial: plain Gauss is slow here
  return { name: 'lagrange quartic', curve, speed, reference, length: reference(), polyline: false, polynomial: true, smooth: false };
})();

/**
 * A helix written by hand against the Curve interface (no polynomial segments):
 * P(u) = (cos 4 pi u, sin 4 pi u, 3u), two turns of radius 1 rising 3, constant speed
 * sqrt(16 pi^2 + 9), so L = sqrt(16 pi^2 + 9) exactly.
 */
export function helixCurve(): Curve {
  const w = 4 * Math.PI;
  const curve: Curve = {
    kind: 'lagrange', // only a label here: what matters is that it has no polynomial segments
    segmentCount: 1,
    interpolating: false,
    point: (u, out = new Float64Array(3)) => {
      out[0] = Math.cos(w * u); out[1] = Math.sin(w * u); out[2] = 3 * u;
      return out;
    },
    derivative: (u, out = new Float64Array(3)) => {
      out[0] = -w * Math.sin(w * u); out[1] = w * Math.cos(w * u); out[2] = 3;
      return out;
    },
    secondDerivative: (u, out = new Float64Array(3)) => {
      out[0] = -w * w * Math.cos(w * u); out[1] = -w * w * Math.sin(w * u); out[2] = 0;
      return out;
    },
    pointsInto: (us, out) => {
      for (let k = 0; k < us.length; k++) curve.point(us[k]!, out.subarray(3 * k, 3 * k + 3));
      return out;
    },
  };
  return curve;
}
export const HELIX_SPEED = Math.sqrt(16 * Math.PI ** 2 + 9);
export const helix: Shape = {
  name: 'helix (custom Curve)', curve: helixCurve(), speed: () => HELIX_SPEED,
  reference: (from = 0, to = 1) => (to - from) * HELIX_SPEED,
  length: HELIX_SPEED, polyline: false, polynomial: false, smooth: true,
};

/** The four shapes the issue names, then the others. */
export const CORE_SHAPES: readonly Shape[] = [straightPolyline, gentleParabola, tightLoop, nearCusp];
export const ALL_SHAPES: readonly Shape[] = [...CORE_SHAPES, straightCubic, phCubic, catmullRom, lagrangeQuartic, helix];

/** Relative difference. */
export function relativeError(value: number, exact: number): number {
  return Math.abs(value - exact) / Math.abs(exact);
}

/**
 * Asserts second-order convergence: for each shape and each n, error(n) / error(2n) lies in
 * (3.9, 4.1), the 4 of an h^2 leading term. `error` is the signed relative error at n samples.
 */
export function expectSecondOrder(
  error: (shape: Shape, samples: number) => number, shapes: readonly Shape[], sampleCounts: readonly number[],
): void {
  for (const shape of shapes) {
    for (const n of sampleCounts) {
      const ratio = error(shape, n) / error(shape, 2 * n);
      expect(ratio, `${shape.name}, ${n} -> ${2 * n}`).toBeGreaterThan(3.9);
      expect(ratio, `${shape.name}, ${n} -> ${2 * n}`).toBeLessThan(4.1);
    }
  }
}

/** Bezier control points moved by a rotation about (1, 2, 2)/3 by 0.7 rad, scaled by `scale`, then shifted. */
export function rigidlyMoved(points: readonly Point3[], scale = 1): Point3[] {
  const axis = [1 / 3, 2 / 3, 2 / 3], angle = 0.7;
  const c = Math.cos(angle), s = Math.sin(angle);
  return points.map(([x, y, z]) => {
    // Rodrigues: v cos + (k x v) sin + k (k . v)(1 - cos)
    const dot = axis[0]! * x + axis[1]! * y + axis[2]! * z;
    const cross = [axis[1]! * z - axis[2]! * y, axis[2]! * x - axis[0]! * z, axis[0]! * y - axis[1]! * x];
    const v = [x, y, z].map((value, d) => scale * (value * c + cross[d]! * s + axis[d]! * dot * (1 - c)));
    return [v[0]! + 10, v[1]! - 4, v[2]! + 0.5] as Point3;
  });
}

/** The same kind of curve through moved control points. */
export function moved(shape: Shape, scale = 1): Curve {
  const points = rigidlyMoved(shape.points!, scale);
  return shape.polyline && shape.curve.kind === 'polyline'
    ? createCurve({ kind: 'polyline', points })
    : createCurve({ kind: 'bezier', points });
}
