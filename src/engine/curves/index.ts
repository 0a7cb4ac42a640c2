import { InvalidInputError } from '../errors';
import { createBezier, type BezierSpec } from './bezier';
import { createBlendedParabolas, type BlendedParabolasSpec } from './blendedParabolas';
import { createBSpline, type BSplineSpec } from './bSpline';
import { createCatmullRom, type CatmullRomSpec } from './catmullRom';
import type { Curve, CurveKind } from './curve';
import { createFourPoint, type FourPointSpec } from './fourPoint';
import { createHermite, type HermiteSpec } from './hermite';
import { createKochanekBartels, type KochanekBartelsSpec } from './kochanekBartels';
import { createLagrange, type LagrangeSpec } from './lagrange';
import { createPolyline, type PolylineSpec } from './polyline';

export type CurveSpec =
  | PolylineSpec
  | LagrangeSpec
  | HermiteSpec
  | CatmullRomSpec
  | BlendedParabolasSpec
  | BezierSpec
  | BSplineSpec
  | KochanekBartelsSpec
  | FourPointSpec;

export const CURVE_KINDS: readonly CurveKind[] = [
  'polyline', 'lagrange', 'hermite', 'catmull-rom', 'blended-parabolas',
  'bezier', 'b-spline', 'kochanek-bartels', 'four-point',
];

/** Builds any of the chapter's curve formulations from its spec. */
export function createCurve(spec: CurveSpec): Curve {
  switch (spec?.kind) {
    case 'polyline': return createPolyline(spec);
    case 'lagrange': return createLagrange(spec);
    case 'hermite': return createHermite(spec);
    case 'catmull-rom': return createCatmullRom(spec);
    case 'blended-parabolas': return createBlendedParabolas(spec);
    case 'bezier': return createBezier(spec);
    case 'b-spline': return createBSpline(spec);
    case 'kochanek-bartels': return createKochanekBartels(spec);
    case 'four-point': return createFourPoint(spec);
    default:
      throw new InvalidInputError('kind', `must be one of ${CURVE_KINDS.join(', ')}, got ${String((spec as { kind?: unknown })?.kind)}`);
  }
}

export type { Curve, CurveKind } from './curve';
export type {
  PolylineSpec, LagrangeSpec, HermiteSpec, CatmullRomSpec, BlendedParabolasSpec,
  BezierSpec, BSplineSpec, KochanekBartelsSpec, FourPointSpec,
};
export type { CatmullRomParameterization } from './catmullRom';
