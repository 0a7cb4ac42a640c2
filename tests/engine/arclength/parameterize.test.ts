import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, parameterizeByArcLength, type Curve } from '../../../src/engine/index';
import { arcLengthReference, bezierSpeed, type Point3 } from '../../reference/arcLengthReference';
import { expectInvalidInput } from '../../helpers/invalid';
import { CORE_SHAPES, catmullRom, helix, nearCusp, referenceLength, tightLoop } from './shapes';

const SHAPES = [...CORE_SHAPES, catmullRom, helix];

describe('arclength/parameterize', () => {
  describe('parameterizeByArcLength', () => {
    it('has the length of arcLength and reports its method', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        expect(p.method).toBe('adaptive-gauss');
        expect(Math.abs(p.length - shape.length) / shape.length).toBeLessThan(1e-12);
      }
      expect(parameterizeByArcLength(tightLoop.curve, { method: 'gauss' }).method).toBe('gauss');
    });

    it('inverts s(u): distanceAt(parameterAt(s)) = s (property)', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (fraction) => {
          const s = fraction * p.length;
          expect(Math.abs(p.distanceAt(p.parameterAt(s)) - s) / p.length).toBeLessThan(2e-12);
        }), { seed: 42, numRuns: 100 });
      }
    });

    it('puts u(s) where the reference measures s, to 1e-10 of the length (property)', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (fraction) => {
          const s = fraction * p.length;
          expect(Math.abs(referenceLength(shape, 0, p.parameterAt(s)) - s) / shape.length).toBeLessThan(1e-10);
        }), { seed: 42, numRuns: 100 });
      }
    });

    it('gives s(u) as the reference does, and u(s(u)) lands on the same point of the curve (property)', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
          expect(Math.abs(p.distanceAt(u) - referenceLength(shape, 0, u)) / shape.length).toBeLessThan(1e-12);
          // compare along the curve, not in u: near the cusp a tiny distance is a large step in u
          const back = p.parameterAt(p.distanceAt(u));
          expect(referenceLength(shape, Math.min(u, back), Math.max(u, back)) / shape.length).toBeLessThan(1e-10);
        }), { seed: 42, numRuns: 100 });
      }
    });

    it('steps equal distances: 100 equal steps in s are equal reference arc lengths', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        const n = 100, step = p.length / n;
        let previous = 0, worst = 0;
        for (let i = 1; i <= n; i++) {
          const u = p.parameterAt((p.length * i) / n);
          worst = Math.max(worst, Math.abs(referenceLength(shape, previous, u) - step) / step);
          previous = u;
        }
        // measured ~1e-10; the chord methods' linear tables are off by 1e-4 here
        expect(worst, shape.name).toBeLessThan(1e-9);
      }
    });

    it('is monotone in both directions', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        let lastU = 0, lastS = 0, backwards = 0;
        for (let i = 0; i <= 5000; i++) {
          const u = p.parameterAt((p.length * i) / 5000);
          const s = p.distanceAt(i / 5000);
          if (u < lastU || s < lastS) backwards++;
          lastU = u;
          lastS = s;
        }
        expect(backwards, shape.name).toBe(0);
      }
    });

    it('maps the ends exactly: u(0) = 0, u(length) = 1, s(0) = 0, s(1) = length', () => {
      for (const shape of SHAPES) {
        const p = parameterizeByArcLength(shape.curve);
        expect(p.parameterAt(0)).toBe(0);
        expect(p.parameterAt(p.length)).toBe(1);
        expect(p.distanceAt(0)).toBe(0);
        expect(p.distanceAt(1)).toBe(p.length);
      }
    });

    it('answers the same whether asked in playback order or at random (its leaf cache is only a shortcut)', () => {
      const p = parameterizeByArcLength(nearCusp.curve);
      const fresh = parameterizeByArcLength(nearCusp.curve);
      const ss = Array.from({ length: 400 }, (_, i) => (p.length * i) / 399);
      const inOrder = ss.map((s) => p.parameterAt(s));
      const shuffled = ss.map((_, i) => (i * 157) % 400);
      for (const i of shuffled) expect(fresh.parameterAt(ss[i]!)).toBe(inOrder[i]);
    });

    it('answers a random lookup at leaf boundaries and over a stop as playback does, to the tolerance', () => {
      // the leaf boundaries themselves (where two leaves hold s), and a polyline that stops
      // (a piece of zero length, where a span of u has one s)
      const stop = createCurve({ kind: 'polyline', points: [[0, 0, 0], [3, 4, 0], [3, 4, 0], [3, 4, 12], [9, 4, 12]] });
      for (const [name, curve] of [['near-cusp', nearCusp.curve], ['tight loop', tightLoop.curve], ['stop', stop]] as const) {
        const p = parameterizeByArcLength(curve);
        const ss = [...Array.from(p.table().s, (x) => Math.min(p.length, x * p.length)), ...Array.from({ length: 300 }, (_, i) => (p.length * i) / 299)]
          .sort((a, b) => a - b);
        const playback = parameterizeByArcLength(curve), scattered = parameterizeByArcLength(curve);
        const inOrder = ss.map((s) => playback.parameterAt(s));
        for (let n = 0; n < ss.length; n++) {
          const i = (n * 97) % ss.length;
          const u = scattered.parameterAt(ss[i]!);
          // the same point of the curve (at a stop, u may be either end of the span: one point)
          const a = curve.point(u), b = curve.point(inOrder[i]!);
          expect(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!), `${name} s = ${ss[i]}`).toBeLessThan(1e-9 * p.length);
        }
      }
    });

    it('solves a piecewise cubic on its coefficients as it solves any curve through its derivative, to the tolerance', () => {
      // the same curves with their coefficients hidden take the general lookup (speed from
      // curve.derivative); on a piecewise cubic the lookup writes |dP/dv| out on the coefficients
      for (const shape of [catmullRom, tightLoop, nearCusp]) {
        const c = shape.curve;
        const general: Curve = {
          kind: c.kind, segmentCount: c.segmentCount, interpolating: c.interpolating,
          point: (u, out) => c.point(u, out), derivative: (u, out) => c.derivative(u, out),
          secondDerivative: (u, out) => c.secondDerivative(u, out), pointsInto: (us, out) => c.pointsInto(us, out),
        };
        const fast = parameterizeByArcLength(c), slow = parameterizeByArcLength(general);
        fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (fraction) => {
          const a = fast.parameterAt(fraction * fast.length), b = slow.parameterAt(fraction * slow.length);
          expect(referenceLength(shape, Math.min(a, b), Math.max(a, b)) / shape.length, shape.name).toBeLessThan(4e-12);
        }), { seed: 42, numRuns: 200 });
      }
    });

    it('finds u across an exact cusp, where the speed is 0 and Newton has no slope', () => {
      // B = (0,0), (1,1), (0,1), (1,0): speed 3|w| sqrt(1 + w^2), w = 1 - 2u, symmetric, so u(L/2) = 1/2
      const points: Point3[] = [[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0]];
      const p = parameterizeByArcLength(createCurve({ kind: 'bezier', points }));
      expect(Math.abs(p.length - (2 * Math.SQRT2 - 1))).toBeLessThan(1e-12);
      const reference = arcLengthReference(bezierSpeed(points));
      for (const fraction of [0.5, 0.4999999, 0.5000001, 0.3, 0.7]) {
        const s = fraction * p.length;
        const u = p.parameterAt(s);
        expect(Math.abs(reference(0, u) - s) / p.length).toBeLessThan(1e-10);
      }
    });

    it('keeps the position continuous across a polyline piece of zero length', () => {
      const curve = createCurve({ kind: 'polyline', points: [[0, 0, 0], [3, 4, 0], [3, 4, 0], [3, 4, 12]] });
      const p = parameterizeByArcLength(curve, { method: 'analytic' });
      expect(p.length).toBe(17);
      for (const s of [4.999999, 5, 5.000001]) {
        const point = curve.point(p.parameterAt(s));
        expect(Math.hypot(point[0]! - 3, point[1]! - 4, point[2]!)).toBeLessThan(1e-5);
      }
    });

    describe('table()', () => {
      it('is normalized: u and s run from 0 to 1, u increasing, s never decreasing', () => {
        for (const shape of SHAPES) {
          const { u, s } = parameterizeByArcLength(shape.curve).table();
          expect(u.length).toBe(s.length);
          expect(u[0]).toBe(0);
          expect(s[0]).toBe(0);
          expect(u[u.length - 1]).toBe(1);
          expect(s[s.length - 1]).toBe(1);
          for (let k = 1; k < u.length; k++) {
            expect(u[k]!).toBeGreaterThan(u[k - 1]!);
            expect(s[k]!).toBeGreaterThan(s[k - 1]!);
          }
        }
      });

      it('holds pairs on the curve: s[k] * length is the reference distance to u[k]', () => {
        const p = parameterizeByArcLength(tightLoop.curve);
        const { u, s } = p.table();
        for (let k = 0; k < u.length; k += 7) {
          expect(Math.abs(s[k]! * p.length - referenceLength(tightLoop, 0, u[k]!)) / p.length).toBeLessThan(1e-12);
        }
      });

      it('is a copy: changing it leaves the parameterization alone', () => {
        const p = parameterizeByArcLength(tightLoop.curve);
        const before = p.parameterAt(p.length / 3);
        const table = p.table();
        table.u.fill(0);
        table.s.fill(0);
        expect(p.parameterAt(p.length / 3)).toBe(before);
        expect(p.table().u[1]).toBeGreaterThan(0);
      });
    });

    it('refuses a curve of zero length', () => {
      for (const curve of [
        createCurve({ kind: 'polyline', points: [[1, 2, 3], [1, 2, 3]] }),
        createCurve({ kind: 'bezier', points: [[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3]] }),
      ]) {
        expectInvalidInput(() => parameterizeByArcLength(curve), 'curve');
        expectInvalidInput(() => parameterizeByArcLength(curve, { method: 'supersampling' }), 'curve');
      }
    });

    it('refuses s outside [0, length] (beyond rounding) and u outside [0, 1]', () => {
      const p = parameterizeByArcLength(tightLoop.curve);
      for (const s of [-1e-6, p.length * (1 + 1e-9), p.length + 1, Number.NaN, Number.POSITIVE_INFINITY]) {
        expectInvalidInput(() => p.parameterAt(s), 's');
      }
      for (const u of [-1e-9, 1 + 1e-9, Number.NaN]) expectInvalidInput(() => p.distanceAt(u), 'u');
      // length * i / n may round an ulp past the end: that is accepted as the end
      expect(p.parameterAt(p.length * (1 + 1e-15))).toBe(1);
      expect(p.parameterAt(-1e-15 * p.length)).toBe(0);
    });

    it('refuses the options arcLength refuses', () => {
      expectInvalidInput(() => parameterizeByArcLength(tightLoop.curve, { tolerance: 0 }), 'tolerance');
      expectInvalidInput(() => parameterizeByArcLength(tightLoop.curve, { method: 'analytic' }), 'method');
      expectInvalidInput(() => parameterizeByArcLength(tightLoop.curve, { method: 'supersampling', samples: 0 }), 'samples');
    });
  });
});
