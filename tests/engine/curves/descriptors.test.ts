/**
 * The descriptors are facts about createCurve; each is checked against the curve it
 * describes, so a descriptor cannot drift from the construction.
 */
import { describe, expect, it } from 'vitest';
import { CURVE_DESCRIPTORS, CURVE_KINDS, createCurve, type CurveKind, type CurveSpec } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';

const POINTS: [number, number, number][] = [[0, 0, 0], [1, 2, 0.5], [3, 1, -1], [4, -1, 0], [6, 0, 2], [7, 3, 1], [9, 2, 0]];

/** A spec of `kind` through the first `count` sample points, with what the kind needs besides. */
function specOf(kind: CurveKind, count: number, extra: Record<string, unknown> = {}): CurveSpec {
  const points = POINTS.slice(0, count);
  const tangents = points.map((_, i) => [1, i % 2, 0.5]);
  return { kind, points, ...(kind === 'hermite' ? { tangents } : {}), ...extra } as CurveSpec;
}

describe('engine/curves/descriptors', () => {
  describe('CURVE_DESCRIPTORS', () => {
    it('describes every kind', () => {
      expect(Object.keys(CURVE_DESCRIPTORS).sort()).toEqual([...CURVE_KINDS].sort());
      for (const kind of CURVE_KINDS) expect(CURVE_DESCRIPTORS[kind].kind).toBe(kind);
    });

    it.each(CURVE_KINDS)('%s: builds from minPoints and refuses one fewer, in words and with a code', (kind) => {
      const d = CURVE_DESCRIPTORS[kind];
      expect(() => createCurve(specOf(kind, d.minPoints))).not.toThrow();
      const error = expectInvalidInput(() => createCurve(specOf(kind, d.minPoints - 1)), 'points');
      expect(error.code).toBe('too-few-points');
      expect(error.details).toEqual({ needed: d.minPoints, got: d.minPoints - 1 });
    });

    it.each(CURVE_KINDS)('%s: the point-count rule holds (3n + 1 kinds refuse 5 points)', (kind) => {
      const d = CURVE_DESCRIPTORS[kind];
      if (d.pointCount === '3n+1') {
        expect(expectInvalidInput(() => createCurve(specOf(kind, 5)), 'points').code).toBe('point-count');
        expect(() => createCurve(specOf(kind, 7))).not.toThrow();
      } else {
        expect(() => createCurve(specOf(kind, 5))).not.toThrow();
      }
    });

    it.each(CURVE_KINDS.filter((k) => CURVE_DESCRIPTORS[k].closable))('%s: closes from minPointsClosed, and the closed curve ends where it starts', (kind) => {
      const d = CURVE_DESCRIPTORS[kind];
      const curve = createCurve(specOf(kind, d.minPointsClosed, { closed: true }));
      expect(Array.from(curve.point(1))).toEqual(Array.from(curve.point(0)).map((x) => expect.closeTo(x, 12)));
      expectInvalidInput(() => createCurve(specOf(kind, d.minPointsClosed - 1, { closed: true })), 'points');
    });

    it.each(CURVE_KINDS.filter((k) => CURVE_DESCRIPTORS[k].parameterizations))('%s: takes each spacing it lists and refuses another', (kind) => {
      const d = CURVE_DESCRIPTORS[kind];
      for (const parameterization of d.parameterizations!) {
        expect(() => createCurve(specOf(kind, 5, { parameterization }))).not.toThrow();
      }
      expectInvalidInput(() => createCurve(specOf(kind, 5, { parameterization: 'sideways' })), 'parameterization');
    });

    it.each(CURVE_KINDS)('%s: interpolating agrees with the curve built', (kind) => {
      const d = CURVE_DESCRIPTORS[kind];
      expect(createCurve(specOf(kind, 7)).interpolating).toBe(d.interpolating);
    });

    // Bezier and the 4-point form pass their on-curve points at j/n for j = 0..n (every third
    // point); the editor's keys for Bezier are those points, so keyParameter is checked on
    // the kinds whose every point is a key the curve passes
    it.each(CURVE_KINDS.filter((k) => CURVE_DESCRIPTORS[k].interpolating && CURVE_DESCRIPTORS[k].pointCount === 'any' && k !== 'bezier'))(
      '%s: passes key i at keyParameter(i), open and closed', (kind) => {
        const d = CURVE_DESCRIPTORS[kind];
        for (const closed of d.closable ? [false, true] : [false]) {
          const curve = createCurve(specOf(kind, 6, closed ? { closed } : {}));
          for (let i = 0; i < 6; i++) {
            const p = curve.point(d.keyParameter(i, 6, closed));
            for (let c = 0; c < 3; c++) expect(p[c]).toBeCloseTo(POINTS[i]![c]!, 10);
          }
        }
      });

    it('b-spline: key i pulls hardest at keyParameter(i): the basis weight of point i peaks there', () => {
      // the uniform cubic B-spline basis has its peak 2/3 at the knot joining segments i - 2 and
      // i - 1, u = (i - 1) / (N - 3); moving point i moves the curve most there
      const d = CURVE_DESCRIPTORS['b-spline'];
      const base = createCurve(specOf('b-spline', 7));
      const moved = POINTS.slice(0, 7).map((p, j) => (j === 3 ? [p[0], p[1] + 1, p[2]] : p));
      const shifted = createCurve({ kind: 'b-spline', points: moved as [number, number, number][] });
      const at = (u: number) => shifted.point(u)[1]! - base.point(u)[1]!;
      const peak = d.keyParameter(3, 7, false);
      expect(at(peak)).toBeCloseTo(2 / 3, 12);
      for (const u of [peak - 0.05, peak + 0.05]) expect(at(u)).toBeLessThan(2 / 3);
    });
  });
});
