import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, type Curve, type KochanekBartelsSpec } from '../../../src/engine/index';
import { expectVecClose, grid, joinLimits, maxDifference, norm, scale, scaleOf, sub } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { pointSet, seeded, type Point3 } from '../../helpers/seeded';

// P0..P4: chords A_i = P_i - P_{i-1} all different, so every tangent rule gives a different answer
const points: Point3[] = [[0, 0, 0], [1, 0, 0], [1, 2, 0], [4, 2, 1], [4, 0, 3]];
const n = points.length - 1; // 4 segments, dP/du = 4 dP/dv

/** Incoming chord at key i (P_i - P_{i-1}) and outgoing chord (P_{i+1} - P_i). */
const incoming = (i: number): number[] => sub(points[i]!, points[i - 1]!);
const outgoing = (i: number): number[] => sub(points[i + 1]!, points[i]!);

/** Tangents with respect to global u on both sides of interior key j: left = end of segment j-1. */
function keyTangents(curve: Curve, j: number): { into: number[]; outOf: number[] } {
  const { left, right } = joinLimits(curve, 'derivative', j);
  return { into: scale(left, 1 / curve.segmentCount), outOf: scale(right, 1 / curve.segmentCount) };
}

const kb = (spec: Omit<KochanekBartelsSpec, 'kind' | 'points'>, ps: ReadonlyArray<Point3> = points): Curve =>
  createCurve({ kind: 'kochanek-bartels', points: ps, ...spec });

const tcb = fc.double({ min: -1, max: 1, noNaN: true });

describe('curves/kochanekBartels', () => {
  describe('createCurve({ kind: "kochanek-bartels" })', () => {
    it('interpolates, one segment between each pair of keys', () => {
      const curve = kb({ tension: 0.2, continuity: -0.3, bias: 0.5 });
      expect(curve.kind).toBe('kochanek-bartels');
      expect(curve.interpolating).toBe(true);
      expect(curve.segmentCount).toBe(n);
      points.forEach((p, i) => expectVecClose(curve.point(i / n), p, 1e-14, `P(${i}/${n})`));
    });

    it('with tension = continuity = bias = 0 equals uniform Catmull-Rom, open and closed (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 3, maxLength: 9 }), fc.boolean(), (ps, closed) => {
        const a = createCurve({ kind: 'kochanek-bartels', points: ps, closed });
        const explicit = createCurve({ kind: 'kochanek-bartels', points: ps, closed, tension: 0, continuity: [...ps.map(() => 0)], bias: 0 });
        const b = createCurve({ kind: 'catmull-rom', points: ps, closed, parameterization: 'uniform' });
        const S = scaleOf(ps);
        for (const u of grid(8 * ps.length)) {
          // A/2 + B/2 against (P_{i+1} - P_{i-1})/2: equal up to rounding
          expectVecClose(a.point(u), b.point(u), 1e-14 * S, `P(${u})`);
          expectVecClose(a.derivative(u), b.derivative(u), 1e-13 * S * ps.length, `P'(${u})`);
          expect(maxDifference(explicit.point(u), a.point(u))).toBe(0);
        }
      }), seeded());
    });

    it('bias = 1 makes both tangents at a key the incoming chord', () => {
      const curve = kb({ bias: 1 });
      for (let j = 1; j < n; j++) {
        // TS = (1+c)(1+b)/2 A + (1-c)(1-b)/2 B = A; TD = (1-c)(1+b)/2 A + (1+c)(1-b)/2 B = A
        const { into, outOf } = keyTangents(curve, j);
        expectVecClose(into, incoming(j), 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, incoming(j), 1e-12, `outgoing tangent at key ${j}`);
      }
    });

    it('bias = -1 makes both tangents the outgoing chord', () => {
      const curve = kb({ bias: -1 });
      for (let j = 1; j < n; j++) {
        // (1+b) = 0, (1-b) = 2: TS = B, TD = B
        const { into, outOf } = keyTangents(curve, j);
        expectVecClose(into, outgoing(j), 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, outgoing(j), 1e-12, `outgoing tangent at key ${j}`);
      }
    });

    it('continuity = 1 makes the incoming tangent the next chord and the outgoing the previous one', () => {
      const curve = kb({ continuity: 1 });
      for (let j = 1; j < n; j++) {
        // (1-c) = 0, (1+c) = 2: TD = B (the chord after the key), TS = A (the chord before it)
        const { into, outOf } = keyTangents(curve, j);
        expectVecClose(into, outgoing(j), 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, incoming(j), 1e-12, `outgoing tangent at key ${j}`);
      }
      // so the curve is not C1 at a key whose chords differ: key 1 has A = (1,0,0), B = (0,2,0)
      const { into, outOf } = keyTangents(curve, 1);
      expect(norm(sub(into, outOf))).toBeGreaterThan(1);
    });

    it('continuity = -1 makes the incoming tangent the previous chord and the outgoing the next one', () => {
      const curve = kb({ continuity: -1 });
      for (let j = 1; j < n; j++) {
        const { into, outOf } = keyTangents(curve, j);
        expectVecClose(into, incoming(j), 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, outgoing(j), 1e-12, `outgoing tangent at key ${j}`);
      }
    });

    it('tension = 1 gives zero tangents: each segment runs along its chord, easing in and out', () => {
      const curve = kb({ tension: 1 });
      expectVecClose(curve.derivative(0), [0, 0, 0], 0, "P'(0)");
      expectVecClose(curve.derivative(1), [0, 0, 0], 1e-14, "P'(1)"); // 2c2 + 3c3 = 0 up to rounding
      for (let j = 1; j < n; j++) {
        const { into, outOf } = keyTangents(curve, j);
        expectVecClose(into, [0, 0, 0], 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, [0, 0, 0], 1e-12, `outgoing tangent at key ${j}`);
      }
      // Hermite with m0 = m1 = 0: P(v) = P_i + (3v^2 - 2v^3)(P_{i+1} - P_i); at v = 1/4 that is 5/32
      for (let i = 0; i < n; i++) {
        const expected = points[i]!.map((x, d) => x + (5 / 32) * outgoing(i)[d]!);
        expectVecClose(curve.point((i + 0.25) / n), expected, 1e-14, `segment ${i} at v = 1/4`);
      }
    });

    it('tension = -1 doubles the Catmull-Rom tangents', () => {
      const curve = kb({ tension: -1 });
      for (let j = 1; j < n; j++) {
        // (1 - t) = 2: TS = TD = A + B = P_{j+1} - P_{j-1}
        const { into, outOf } = keyTangents(curve, j);
        const doubled = sub(points[j + 1]!, points[j - 1]!);
        expectVecClose(into, doubled, 1e-12, `incoming tangent at key ${j}`);
        expectVecClose(outOf, doubled, 1e-12, `outgoing tangent at key ${j}`);
      }
    });

    it('takes one value per key from an array', () => {
      // key 2 alone has tension 1: its tangents vanish, the other keys keep Catmull-Rom's
      const curve = kb({ tension: [0, 0, 1, 0, 0] });
      const at2 = keyTangents(curve, 2);
      expectVecClose(at2.into, [0, 0, 0], 1e-12, 'key 2 incoming');
      expectVecClose(at2.outOf, [0, 0, 0], 1e-12, 'key 2 outgoing');
      // key 1: (P2 - P0)/2 = (1/2, 1, 0); key 3: (P4 - P2)/2 = (3/2, -1, 3/2)
      expectVecClose(keyTangents(curve, 1).outOf, [0.5, 1, 0], 1e-12, 'key 1 outgoing');
      expectVecClose(keyTangents(curve, 3).into, [1.5, -1, 1.5], 1e-12, 'key 3 incoming');
    });

    it('follows Kochanek & Bartels eq. 8-9 for any tension, continuity and bias per key (seeded)', () => {
      const perKey = fc.array(tcb, { minLength: points.length, maxLength: points.length });
      fc.assert(fc.property(perKey, perKey, perKey, (t, c, b) => {
        const curve = kb({ tension: t, continuity: c, bias: b });
        for (let j = 1; j < n; j++) {
          const A = incoming(j), B = outgoing(j);
          const k = (1 - t[j]!) / 2;
          // TS_j = (1-t)(1+c)(1+b)/2 A + (1-t)(1-c)(1-b)/2 B, TD_j = (1-t)(1-c)(1+b)/2 A + (1-t)(1+c)(1-b)/2 B
          const TS = [0, 1, 2].map((d) => k * (1 + c[j]!) * (1 + b[j]!) * A[d]! + k * (1 - c[j]!) * (1 - b[j]!) * B[d]!);
          const TD = [0, 1, 2].map((d) => k * (1 - c[j]!) * (1 + b[j]!) * A[d]! + k * (1 + c[j]!) * (1 - b[j]!) * B[d]!);
          const { into, outOf } = keyTangents(curve, j);
          expectVecClose(outOf, TS, 1e-11, `TS at key ${j}`);
          expectVecClose(into, TD, 1e-11, `TD at key ${j}`);
        }
      }), seeded());
    });

    it('is C1 wherever continuity is 0, whatever the tension and bias (seeded)', () => {
      fc.assert(fc.property(pointSet({ minLength: 3, maxLength: 9 }).chain((ps) => fc.tuple(
        fc.constant(ps),
        fc.array(tcb, { minLength: ps.length, maxLength: ps.length }),
        fc.array(tcb, { minLength: ps.length, maxLength: ps.length }),
        fc.boolean(),
      )), ([ps, tension, bias, closed]) => {
        const curve = kb({ tension, bias, continuity: 0, closed }, ps);
        const m = curve.segmentCount, S = scaleOf(ps);
        for (let j = 1; j < m; j++) {
          const p = joinLimits(curve, 'point', j), d = joinLimits(curve, 'derivative', j);
          expectVecClose(p.left, p.right, 1e-12 * S, `C0 at ${j}/${m}`);
          expectVecClose(d.left, d.right, 1e-11 * S * m, `C1 at ${j}/${m}`);
        }
        if (closed) {
          expectVecClose(curve.point(1), curve.point(0), 1e-13 * S, 'closed: P(1) = P(0)');
          expectVecClose(curve.derivative(1), curve.derivative(0), 1e-12 * S * m, "closed: P'(1) = P'(0)");
        }
      }), seeded());
    });

    it('open ends use the reflected phantom points', () => {
      // P_{-1} = 2P0 - P1, so at key 0 both chords are P1 - P0 = (1,0,0); with bias 0.5 and
      // continuity 0: TS = (1.5/2 + 0.5/2)(1,0,0) = (1,0,0). At the last key both are
      // P4 - P3 = (0,-2,2). dP/du = 4 times these.
      const curve = kb({ bias: 0.5 });
      expectVecClose(curve.derivative(0), [4, 0, 0], 1e-14, "P'(0)");
      expectVecClose(curve.derivative(1), [0, -8, 8], 1e-14, "P'(1)");
    });

    it('refuses per-key arrays of the wrong length and values that are not finite', () => {
      expectInvalidInput(() => kb({ tension: [0, 0, 0, 0] }), 'tension');
      expectInvalidInput(() => kb({ tension: [0, 0, 0, 0, 0, 0] }), 'tension');
      expectInvalidInput(() => kb({ continuity: [] }), 'continuity');
      expectInvalidInput(() => kb({ bias: [1, 1] }), 'bias');
      expectInvalidInput(() => kb({ tension: NaN }), 'tension');
      expectInvalidInput(() => kb({ continuity: Infinity }), 'continuity');
      expectInvalidInput(() => kb({ bias: -Infinity }), 'bias');
      expectInvalidInput(() => kb({ tension: [0, NaN, 0, 0, 0] }), 'tension[1]');
      expectInvalidInput(() => kb({ continuity: [0, 0, 0, 0, Infinity] }), 'continuity[4]');
      expectInvalidInput(() => kb({ bias: [0, 0, 0, NaN, 0] }), 'bias[3]');
      // closed curves: one value per key too, and at least 3 keys
      expectInvalidInput(() => kb({ tension: [0, 0, 0], closed: true }, points.slice(0, 4)), 'tension');
      expectInvalidInput(() => kb({ closed: true }, points.slice(0, 2)), 'points');
      expectInvalidInput(() => kb({}, points.slice(0, 1)), 'points');
    });
  });
});
