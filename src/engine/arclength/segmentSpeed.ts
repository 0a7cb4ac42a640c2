import { hasPolynomialSegments, type Curve } from '../curves/curve';

/**
 * |dP/dv| on segment `segment` at its local v in [0, 1]: the integrand of arc length.
 * Working per segment keeps quadrature nodes and one-sided speeds at the joins inside
 * the segment they belong to, even where the curve is only C0.
 */
export type SegmentSpeed = (segment: number, v: number) => number;

/** Writes P on segment `segment` at local v into out[offset..offset+2]. */
export type SegmentPoint = (segment: number, v: number, out: Float64Array, offset: number) => void;

const scratch = new Float64Array(3);

/** The arc-length integrand of `curve`, inlined on the coefficients when it is a piecewise cubic. */
export function segmentSpeed(curve: Curve): SegmentSpeed {
  if (hasPolynomialSegments(curve) && curve.degree === 3) {
    const c = curve.coefficients;
    return (segment, v) => {
      const o = segment * 12;
      const x = c[o + 3]! + v * (2 * c[o + 6]! + 3 * v * c[o + 9]!);
      const y = c[o + 4]! + v * (2 * c[o + 7]! + 3 * v * c[o + 10]!);
      const z = c[o + 5]! + v * (2 * c[o + 8]! + 3 * v * c[o + 11]!);
      return Math.sqrt(x * x + y * y + z * z);
    };
  }
  const n = curve.segmentCount;
  return (segment, v) => {
    curve.derivative(Math.min(1, (segment + v) / n), scratch);
    return Math.hypot(scratch[0]!, scratch[1]!, scratch[2]!) / n;
  };
}

/** Points of `curve` by segment and local v, inlined on the coefficients when it is a piecewise cubic. */
export function segmentPoint(curve: Curve): SegmentPoint {
  if (hasPolynomialSegments(curve) && curve.degree === 3) {
    const c = curve.coefficients;
    return (segment, v, out, offset) => {
      const o = segment * 12;
      for (let d = 0; d < 3; d++) {
        out[offset + d] = c[o + d]! + v * (c[o + 3 + d]! + v * (c[o + 6 + d]! + v * c[o + 9 + d]!));
      }
    };
  }
  const n = curve.segmentCount;
  return (segment, v, out, offset) => {
    curve.point(Math.min(1, (segment + v) / n), scratch);
    out[offset] = scratch[0]!;
    out[offset + 1] = scratch[1]!;
    out[offset + 2] = scratch[2]!;
  };
}

/**
 * d|dP/dv|/dv = (P' . P'') / |P'| on a segment: how fast the speed changes, used to
 * predict the error left after a Newton step.
 */
export function segmentSpeedSlope(curve: Curve): SegmentSpeed {
  if (hasPolynomialSegments(curve) && curve.degree === 3) {
    const c = curve.coefficients;
    return (segment, v) => {
      const o = segment * 12;
      let dot = 0, squared = 0;
      for (let d = 0; d < 3; d++) {
        const first = c[o + 3 + d]! + v * (2 * c[o + 6 + d]! + 3 * v * c[o + 9 + d]!);
        const second = 2 * c[o + 6 + d]! + 6 * v * c[o + 9 + d]!;
        dot += first * second;
        squared += first * first;
      }
      return squared > 0 ? dot / Math.sqrt(squared) : 0;
    };
  }
  const n = curve.segmentCount;
  const second = new Float64Array(3);
  return (segment, v) => {
    const u = Math.min(1, (segment + v) / n);
    curve.derivative(u, scratch);
    curve.secondDerivative(u, second);
    const squared = scratch[0]! ** 2 + scratch[1]! ** 2 + scratch[2]! ** 2;
    const dot = scratch[0]! * second[0]! + scratch[1]! * second[1]! + scratch[2]! * second[2]!;
    // dP/dv = P'(u) / n, d2P/dv2 = P''(u) / n^2
    return squared > 0 ? dot / Math.sqrt(squared) / (n * n) : 0;
  };
}
