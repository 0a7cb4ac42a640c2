import type { CurveKind } from '../../engine/index';

/** Each curve kind's name as the editor says it. */
export const CURVE_LABELS: Record<CurveKind, string> = {
  polyline: 'Polyline',
  lagrange: 'Lagrange polynomial',
  hermite: 'Hermite',
  'catmull-rom': 'Catmull-Rom',
  'blended-parabolas': 'Blended parabolas',
  bezier: 'Bezier',
  'b-spline': 'B-spline',
  'kochanek-bartels': 'Kochanek-Bartels',
  'four-point': '4-point form',
};
