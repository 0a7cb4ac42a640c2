import type { CatmullRomParameterization } from './catmullRom';
import type { CurveKind } from './curve';

/**
 * What a document or an editor needs to know about a curve kind without building one:
 * how many points it takes, whether it closes, which knot spacings it has, whether its
 * shape is set by a tangent at each key, and where key i sits in the curve parameter u.
 * One record a kind, so these facts live in one place instead of in every panel.
 */
export interface CurveDescriptor {
  readonly kind: CurveKind;
  /** Fewest points createCurve accepts (open; a closed curve needs `minPointsClosed`). */
  readonly minPoints: number;
  readonly minPointsClosed: number;
  /** 'any': any count from the minimum; '3n+1': 4, 7, 10, ... (one cubic every three more). */
  readonly pointCount: 'any' | '3n+1';
  /** Whether the spec takes `closed: true` (the last point joins back to the first). */
  readonly closable: boolean;
  /** The knot spacings its spec takes (first: the default), or null when it has none. */
  readonly parameterizations: readonly CatmullRomParameterization[] | null;
  /** Whether the curve passes through its points (a B-spline only passes near them). */
  readonly interpolating: boolean;
  /**
   * Whether its shape is set by a tangent at each key: Hermite takes them, Bezier's inner
   * control points are those tangents a third of the way out (an editor shows handles).
   */
  readonly tangentHandles: boolean;
  /** Whether an editor should draw the polygon of its points (the curve leaves them). */
  readonly showsControlPolygon: boolean;
  /**
   * Where key i of `count` sits in u: passed there by an interpolating curve, pulled
   * hardest there by an approximating one (a uniform B-spline's point i, at (i - 1)/(N - 3)).
   * For Bezier, control point i; on-curve (u = j/n) when i = 3j.
   */
  keyParameter(index: number, count: number, closed: boolean): number;
}

const evenly = (index: number, count: number, closed: boolean): number =>
  closed ? index / count : index / Math.max(1, count - 1);

function describe(kind: CurveKind, facts: Partial<CurveDescriptor>): CurveDescriptor {
  return {
    kind, minPoints: 2, minPointsClosed: 2, pointCount: 'any', closable: false, parameterizations: null,
    interpolating: true, tangentHandles: false, showsControlPolygon: false, keyParameter: evenly, ...facts,
  };
}

/** Every kind's descriptor (see CurveDescriptor). */
export const CURVE_DESCRIPTORS: Readonly<Record<CurveKind, CurveDescriptor>> = {
  polyline: describe('polyline', {}),
  lagrange: describe('lagrange', { showsControlPolygon: true }),
  hermite: describe('hermite', { tangentHandles: true }),
  'catmull-rom': describe('catmull-rom', {
    closable: true, minPointsClosed: 3, parameterizations: ['centripetal', 'uniform', 'chordal'],
  }),
  'blended-parabolas': describe('blended-parabolas', { minPoints: 3, minPointsClosed: 3, parameterizations: ['uniform', 'chordal'] }),
  // 3n + 1 control points: through every third, the two between are the handles (an editor's
  // keys are the on-curve points, its tangents set the handles: see tangentHandles)
  bezier: describe('bezier', {
    minPoints: 4, minPointsClosed: 4, pointCount: '3n+1', interpolating: false, tangentHandles: true,
    keyParameter: (index, count) => Math.min(1, (3 * index) / Math.max(1, count - 1)),
  }),
  'b-spline': describe('b-spline', {
    minPoints: 4, minPointsClosed: 4, interpolating: false, showsControlPolygon: true,
    keyParameter: (index, count) => Math.min(1, Math.max(0, (index - 1) / Math.max(1, count - 3))),
  }),
  'kochanek-bartels': describe('kochanek-bartels', { closable: true, minPointsClosed: 3 }),
  'four-point': describe('four-point', { minPoints: 4, minPointsClosed: 4, pointCount: '3n+1', showsControlPolygon: true }),
};

/** The descriptor of `kind`. */
export function curveDescriptor(kind: CurveKind): CurveDescriptor {
  return CURVE_DESCRIPTORS[kind];
}
