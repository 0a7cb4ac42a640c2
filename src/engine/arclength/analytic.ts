import { hasPolynomialSegments, type Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { forEachPiece, LengthTableBuilder, type LengthTable } from './lengthTable';

/**
 * Exact arc length where a segment has a closed form. A straight segment P(v) = c0 + c1 v
 * has s = |c1| (vb - va). A cubic has |P'| = sqrt(quartic in v), whose integral is elliptic
 * with no elementary closed form (the chapter: "can't always be solved analytically"), so
 * any segment that is not straight is refused, naming the methods that do apply.
 */
export function analyticTable(curve: Curve, from: number, to: number): LengthTable {
  const c = hasPolynomialSegments(curve) ? curve.coefficients : null;
  const stride = c && hasPolynomialSegments(curve) ? (curve.degree + 1) * 3 : 0;
  const builder = new LengthTableBuilder();
  forEachPiece(curve.segmentCount, from, to, (segment, va, vb) => {
    const o = segment * stride;
    let straight = c !== null;
    for (let k = 6; straight && k < stride; k++) if (c![o + k] !== 0) straight = false;
    if (!straight) {
      throw new InvalidInputError('method', `'analytic' needs straight segments (a polyline); segment ${segment} of this ${curve.kind} curve is curved and |P'| = sqrt(quartic) has no closed-form integral. Use 'adaptive-gauss' (the default), 'gauss', 'adaptive', 'supersampling' or 'forward-differencing'`);
    }
    const speed = Math.hypot(c![o + 3]!, c![o + 4]!, c![o + 5]!);
    builder.add(segment, va, vb, speed * (vb - va));
  });
  return builder.build('analytic', curve.segmentCount, 'linear');
}
