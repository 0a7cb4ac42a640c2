import type { CurveKind } from '../../../engine/index';
import { CURVE_LABELS } from '../../kit/curveNames';

const SUMMARIES: Record<CurveKind, string> = {
  polyline: 'Straight lines between keys. Passes through every key; corners at the keys (C0).',
  lagrange: 'One polynomial through all keys. Global control: moving one key moves the whole path, and many keys make it wiggle.',
  hermite: 'Cubic segments with a tangent per key: select a key and drag its square handles (double-click a handle to make it automatic again). C1.',
  'catmull-rom': 'Passes through every key, its tangent there set by the neighbours; smooth at every key. Centripetal spacing avoids loops and cusps.',
  'blended-parabolas': 'Each segment blends the parabolas through its neighbouring keys; equal to Catmull-Rom inside, one parabola at each end.',
  bezier: 'Cubic Bezier segments: select a key to drag its handles, the interior control points, a third of the tangent away. With the same tangents it is the Hermite curve: the handles play the role of the tangents.',
  'b-spline': 'Uniform cubic B-spline: passes near, not through, the keys (dashed control polygon). C2: the smoothest. Needs 4 keys.',
  'kochanek-bartels': 'Catmull-Rom with tension, continuity and bias per key (select a key to set them); all 0 gives uniform Catmull-Rom. Passes through every key.',
  'four-point': 'Each cubic passes through four consecutive keys (3n + 1 keys in all); neighbouring cubics meet with a corner (C0).',
};

/** What each formulation is, in a line an animator can use to choose. */
export const CURVE_INFO: Record<CurveKind, { label: string; summary: string }> = Object.fromEntries(
  (Object.keys(SUMMARIES) as CurveKind[]).map((kind) => [kind, { label: CURVE_LABELS[kind], summary: SUMMARIES[kind] }]),
) as Record<CurveKind, { label: string; summary: string }>;
