/**
 * Anything that gives an orientation for a curve parameter u in [0, 1], with its keys at
 * u = i / segmentCount: a quaternion spline, or Euler channels interpolated. Reparameterizing
 * by angle and playing over time need no more than this.
 */
export interface OrientationCurve {
  readonly segmentCount: number;
  /** The unit quaternion [x, y, z, w] at u in [0, 1]. */
  at(u: number, out?: Float64Array): Float64Array;
}
