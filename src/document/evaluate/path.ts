import {
  createCurve, curveDescriptor, parameterizeByArcLength,
  type ArcLengthParameterization, type Curve, type CurveSpec, type InvalidInputError,
} from '../../engine/index';
import type { PathDoc, Vec3 } from '../schema/index';
import { attempt, type Built } from './built';
import { memoize } from './memo';

/** How many segments the drawn curve has: CURVE_SAMPLES + 1 points at equal u. */
export const CURVE_SAMPLES = 400;

/**
 * The tangent a key uses in Hermite and Bezier paths: its own when the user set one,
 * otherwise the automatic one of uniform Catmull-Rom, (P_{i+1} - P_{i-1}) / 2, with
 * one-sided chords at the ends (as Blender's "auto" handles follow their neighbours).
 */
export function keyTangent(path: PathDoc, index: number): Vec3 {
  const key = path.keys[index]!;
  if (key.tangent) return key.tangent;
  const keys = path.keys;
  const before = keys[Math.max(0, index - 1)]!.position;
  const after = keys[Math.min(keys.length - 1, index + 1)]!.position;
  const scale = index === 0 || index === keys.length - 1 ? 1 : 0.5;
  return [0, 1, 2].map((d) => (after[d]! - before[d]!) * scale) as Vec3;
}

/**
 * Bezier control points from keys and tangents: between keys K_i and K_{i+1}, the handles
 * K_i + T_i / 3 and K_{i+1} - T_{i+1} / 3, since a cubic Bezier's end tangent is three
 * times its first control leg. The Bezier path then equals the Hermite path on the same
 * keys: the interior control points play the role of the tangents.
 */
export function bezierControlPoints(path: PathDoc): Vec3[] {
  const out: Vec3[] = [];
  path.keys.forEach((key, i) => {
    const t = keyTangent(path, i);
    const p = key.position;
    if (i > 0) out.push([p[0] - t[0] / 3, p[1] - t[1] / 3, p[2] - t[2] / 3]);
    out.push(p);
    if (i < path.keys.length - 1) out.push([p[0] + t[0] / 3, p[1] + t[1] / 3, p[2] + t[2] / 3]);
  });
  return out;
}

/**
 * The knot spacing a path's kind uses: the stored one when the kind has it, else the
 * nearest it has (blended parabolas have no centripetal form: chordal); null for a kind
 * without knot spacing.
 */
export function effectiveParameterization(path: PathDoc): PathDoc['parameterization'] | null {
  const allowed = curveDescriptor(path.kind).parameterizations;
  if (!allowed) return null;
  return allowed.includes(path.parameterization) ? path.parameterization : 'chordal';
}

/** Whether the path is closed as drawn: closed and of a kind that can close. */
export function isClosed(path: PathDoc): boolean {
  return path.closed && curveDescriptor(path.kind).closable;
}

/** The engine spec for the document's path. */
export function curveSpecFromPath(path: PathDoc): CurveSpec {
  const points = path.keys.map((key) => key.position);
  switch (path.kind) {
    case 'catmull-rom':
      return { kind: 'catmull-rom', points, parameterization: path.parameterization, closed: path.closed };
    case 'blended-parabolas':
      return { kind: 'blended-parabolas', points, parameterization: effectiveParameterization(path) === 'uniform' ? 'uniform' : 'chordal' };
    case 'kochanek-bartels':
      return {
        kind: 'kochanek-bartels', points, closed: path.closed,
        tension: path.keys.map((k) => k.tension), continuity: path.keys.map((k) => k.continuity), bias: path.keys.map((k) => k.bias),
      };
    case 'hermite':
      return { kind: 'hermite', points, tangents: path.keys.map((_, i) => keyTangent(path, i)) };
    case 'bezier':
      return { kind: 'bezier', points: bezierControlPoints(path) };
    default:
      return { kind: path.kind, points };
  }
}

/** The path as an engine curve, or the engine's reason it cannot be built (too few keys, ...). */
export function buildCurve(path: PathDoc): Built<Curve> {
  return attempt(() => createCurve(curveSpecFromPath(path)));
}

/**
 * How many keys the document's path of `kind` needs at least: Bezier keys are on-curve
 * points with handles between them, so two make a segment; otherwise the curve's own minimum.
 */
export function minimumKeys(kind: PathDoc['kind'], closed: boolean): number {
  if (kind === 'bezier') return 2;
  const d = curveDescriptor(kind);
  return closed && d.closable ? d.minPointsClosed : d.minPoints;
}

/** Where key `index` of the path sits in u (the curve passes it there, or it pulls hardest there). */
export function keyParameter(path: PathDoc, index: number): number {
  // Bezier keys are every third control point
  if (path.kind === 'bezier') return index / Math.max(1, path.keys.length - 1);
  return curveDescriptor(path.kind).keyParameter(index, path.keys.length, isClosed(path));
}

/** The path as the engine sees it, derived from the document (never stored). */
export interface EvaluatedPath {
  readonly path: PathDoc;
  readonly curve: Curve | null;
  /** Why the path cannot be built or measured (the engine's typed refusal), when it cannot. */
  readonly error: InvalidInputError | null;
  /** CURVE_SAMPLES + 1 points at equal u. */
  readonly samples: Float64Array | null;
  readonly arcLength: ArcLengthParameterization | null;
}

/** Where the drawn curve is sampled: CURVE_SAMPLES + 1 equal steps in u (read, never written: made once). */
const SAMPLE_US = Float64Array.from({ length: CURVE_SAMPLES + 1 }, (_, i) => i / CURVE_SAMPLES);

/** Builds, samples and measures a path; memoized on the path record. */
export const evaluatePath = memoize((path: PathDoc): EvaluatedPath => {
  const built = buildCurve(path);
  if (!built.ok) return { path, curve: null, error: built.error, samples: null, arcLength: null };
  const curve = built.value;
  const samples = curve.pointsInto(SAMPLE_US, new Float64Array(SAMPLE_US.length * 3));
  const measured = attempt(() => parameterizeByArcLength(curve));
  return measured.ok
    ? { path, curve, error: null, samples, arcLength: measured.value }
    : { path, curve, error: measured.error, samples, arcLength: null };
});
