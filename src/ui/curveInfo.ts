import type { CurveKind } from '../engine/index';

/** What each formulation is, in a line an animator can use to choose. */
export const CURVE_INFO: Record<CurveKind, { label: string; summary: string }> = {
  polyline: { label: 'Polyline', summary: 'Straight lines between keys. Passes through every key; corners at the keys (C0).' },
  lagrange: { label: 'Lagrange polynomial', summary: 'One polynomial through all keys. Global control: moving one key moves the whole path, and many keys make it wiggle.' },
  hermite: { label: 'Hermite', summary: 'Cubic segments with a tangent per key: select a key and drag its square handles (double-click a handle to make it automatic again). C1.' },
  'catmull-rom': { label: 'Catmull-Rom', summary: 'Passes through every key, its tangent there set by the neighbours; smooth at every key. Centripetal spacing avoids loops and cusps.' },
  'blended-parabolas': { label: 'Blended parabolas', summary: 'Each segment blends the parabolas through its neighbouring keys; equal to Catmull-Rom inside, one parabola at each end.' },
  bezier: { label: 'Bezier', summary: 'Cubic Bezier segments: select a key to drag its handles, the interior control points, a third of the tangent away. With the same tangents it is the Hermite curve: the handles play the role of the tangents.' },
  'b-spline': { label: 'B-spline', summary: 'Uniform cubic B-spline: passes near, not through, the keys (dashed control polygon). C2: the smoothest. Needs 4 keys.' },
  'kochanek-bartels': { label: 'Kochanek-Bartels', summary: 'Catmull-Rom with tension, continuity and bias per key (select a key to set them); all 0 gives uniform Catmull-Rom. Passes through every key.' },
  'four-point': { label: '4-point form', summary: 'Each cubic passes through four consecutive keys (3n + 1 keys in all); neighbouring cubics meet with a corner (C0).' },
};
