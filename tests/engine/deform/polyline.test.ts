import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bindToPolyline, deformByPolyline } from '../../../src/engine/index';
import { expectVecClose, maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { uniform } from './meshes';

const poly = (...xy: number[]): Float64Array => Float64Array.from(xy);

/** A 2D polyline of 2..6 points: steps 0.5..4 long, each turning at most 150 degrees from the last. */
const polylineArb = fc.record({
  start: fc.tuple(uniform(-3, 3), uniform(-3, 3)),
  heading: uniform(-Math.PI, Math.PI),
  steps: fc.array(fc.tuple(uniform(0.5, 4), uniform(-2.6, 2.6)), { minLength: 1, maxLength: 5 }),
}).map(({ start, heading, steps }) => {
  const out = [start[0], start[1]];
  let [x, y] = start, a = heading;
  steps.forEach(([length, turn], k) => {
    if (k > 0) a += turn;
    x += length * Math.cos(a); y += length * Math.sin(a);
    out.push(x, y);
  });
  return Float64Array.from(out);
});

/** Points in the polyline's bounding box grown by 3. */
function pointsAround(p: Float64Array): fc.Arbitrary<Float64Array> {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let k = 0; k < p.length; k += 2) {
    x0 = Math.min(x0, p[k]!); x1 = Math.max(x1, p[k]!); y0 = Math.min(y0, p[k + 1]!); y1 = Math.max(y1, p[k + 1]!);
  }
  const pt = fc.tuple(uniform(x0 - 3, x1 + 3), uniform(y0 - 3, y1 + 3));
  return fc.array(pt, { minLength: 1, maxLength: 30 }).map((ps) => Float64Array.from(ps.flat()));
}

/** Rotates by `angle` about the origin and moves by (tx, ty), 2 numbers a point. */
function rigid(xy: Float64Array, angle: number, tx: number, ty: number): Float64Array {
  const c = Math.cos(angle), s = Math.sin(angle), out = new Float64Array(xy.length);
  for (let k = 0; k < xy.length; k += 2) {
    out[k] = c * xy[k]! - s * xy[k + 1]! + tx;
    out[k + 1] = s * xy[k]! + c * xy[k + 1]! + ty;
  }
  return out;
}

describe('deform/polyline', () => {
  describe('bindToPolyline', () => {
    it('records segment, signed distance (left positive) and ratio on a straight polyline', () => {
      // one segment (0,0) -> (4,0); both boundary lines are perpendiculars, so r = x / 4
      const b = bindToPolyline(poly(0, 0, 4, 0), poly(1, 2, 3, -1, 4, 0.5));
      expect(Array.from(b.segment)).toEqual([0, 0, 0]);
      expect(Array.from(b.distance)).toEqual([2, -1, 0.5]);
      expect(Array.from(b.ratio)).toEqual([0.25, 0.75, 1]);
      expect(b.segmentCount).toBe(1);
    });

    it('cuts the parallel line at the bisector of a joint: a right-angle left turn', () => {
      // (0,0) -> (2,0) -> (2,2); the bisector at (2,0) runs along (-1, 1)
      const p = poly(0, 0, 2, 0, 2, 2);
      // (1, 0.5): the line y = 0.5 runs from x = 0 (the end perpendicular) to x = 1.5 (the bisector):
      // r = 1 / 1.5. Segment 1 would have its start line at s0 = d tan 45 = 1 > s = 0.5: not held.
      // (3.5, -1): past segment 0's bisector on the outside; segment 1 (n = (-1, 0)) gives d = -1.5,
      // the line x = 3.5 from y = -1.5 (bisector) to y = 2 (perpendicular): r = 0.5 / 3.5.
      const b = bindToPolyline(p, poly(1, 0.5, 3.5, -1));
      expect(Array.from(b.segment)).toEqual([0, 1]);
      expect(b.distance[0]).toBeCloseTo(0.5, 15);
      expect(b.ratio[0]).toBeCloseTo(2 / 3, 15);
      expect(b.distance[1]).toBeCloseTo(-1.5, 15);
      expect(b.ratio[1]).toBeCloseTo(1 / 7, 15);
    });

    it('takes the segment with the smallest |d| among those whose boundary lines hold the point', () => {
      // a U: (0,0) -> (4,0) -> (4,1) -> (0,1). (2, 0.3) is held by segments 0 and 2 (their
      // regions overlap inside the U); it is 0.3 from segment 0 and 0.7 from segment 2
      const p = poly(0, 0, 4, 0, 4, 1, 0, 1);
      const b = bindToPolyline(p, poly(2, 0.3, 2, 0.8));
      expect(Array.from(b.segment)).toEqual([0, 2]);
      expect(b.distance[0]).toBeCloseTo(0.3, 15);
      expect(b.distance[1]).toBeCloseTo(0.2, 15);    // segment 2 runs -x: its left is -y
    });

    it('carries the end segments on past the polyline: r below 0 or above 1', () => {
      const b = bindToPolyline(poly(0, 0, 4, 0), poly(-1, 1, 6, -2));
      expect(Array.from(b.segment)).toEqual([0, 0]);
      expect(Array.from(b.distance)).toEqual([1, -2]);
      expect(Array.from(b.ratio)).toEqual([-0.25, 1.5]);
    });

    it('refuses a polyline of fewer than 2 points, coincident points, a fold, or bad numbers', () => {
      const pts = poly(0, 0);
      expect(expectInvalidInput(() => bindToPolyline(poly(1, 1), pts), 'polyline').code).toBe('too-few-points');
      expect(expectInvalidInput(() => bindToPolyline(poly(0, 0, 1, 0, 1, 0, 2, 3), pts), 'polyline').code).toBe('coincident-points');
      expectInvalidInput(() => bindToPolyline(poly(0, 0, 2, 0, 1, 0), pts), 'polyline');      // doubles back
      expectInvalidInput(() => bindToPolyline(poly(0, 0, 2, 0, 1), pts), 'polyline');
      expectInvalidInput(() => bindToPolyline(poly(0, 0, NaN, 0), pts), 'polyline');
      expectInvalidInput(() => bindToPolyline(poly(0, 0, 1, 0), poly(0, Infinity)), 'points');
      expectInvalidInput(() => bindToPolyline(poly(0, 0, 1, 0), poly(0, 1, 2)), 'points');
    });
  });

  describe('deformByPolyline', () => {
    it('re-places a point d from the moved segment, the same fraction along: rotation and stretch', () => {
      const b = bindToPolyline(poly(0, 0, 4, 0), poly(1, 2));
      // turned 90 degrees about the origin: (0,0) + 2 (-1, 0) + 0.25 * 4 (0, 1) = (-2, 1)
      expectVecClose(deformByPolyline(b, poly(0, 0, 0, 4), new Float64Array(2)), [-2, 1], 1e-15, 'turned');
      // stretched to 8 long: r = 0.25 of 8 along, d = 2 kept
      expectVecClose(deformByPolyline(b, poly(0, 0, 8, 0), new Float64Array(2)), [2, 2], 0, 'stretched');
    });

    it('bends a straight polyline at its joint as the chapter draws it', () => {
      // rest (0,0) (2,0) (4,0); moved (0,0) (2,0) (2,2): a left turn of 90 degrees at (2,0)
      // (3, 0.5): segment 1, d = 0.5, r = 0.5. Moved segment 1 runs up from (2,0), n' = (-1,0);
      // its start line is the bisector: s0' = 0.5 tan 45 = 0.5, s1' = 2: s' = 0.5 + 0.5 * 1.5 = 1.25,
      // at (2,0) + 0.5 (-1,0) + 1.25 (0,1) = (1.5, 1.25).
      // (1, -0.5): segment 0, d = -0.5, r = 0.5; its end line is now the bisector: s1' = 2 + 0.5 = 2.5,
      // s' = 1.25, at (1.25, -0.5).
      const b = bindToPolyline(poly(0, 0, 2, 0, 4, 0), poly(3, 0.5, 1, -0.5));
      const out = deformByPolyline(b, poly(0, 0, 2, 0, 2, 2), new Float64Array(4));
      expectVecClose(out.subarray(0, 2), [1.5, 1.25], 1e-15, 'inside the bend');
      expectVecClose(out.subarray(2, 4), [1.25, -0.5], 1e-15, 'outside the bend');
    });

    it('is the identity at rest (seeded)', () => {
      const arb = polylineArb.chain((p) => fc.tuple(fc.constant(p), pointsAround(p)));
      fc.assert(fc.property(arb, ([p, pts]) => {
        const out = deformByPolyline(bindToPolyline(p, pts), p, new Float64Array(pts.length));
        expect(maxDifference(out, pts)).toBeLessThanOrEqual(1e-11);
      }), seeded());
    });

    it('moves bound points rigidly with a rigid motion of the polyline (seeded)', () => {
      const motion = fc.tuple(uniform(-Math.PI, Math.PI), uniform(-10, 10),
        uniform(-10, 10));
      const arb = polylineArb.chain((p) => fc.tuple(fc.constant(p), pointsAround(p), motion));
      fc.assert(fc.property(arb, ([p, pts, [angle, tx, ty]]) => {
        const out = deformByPolyline(bindToPolyline(p, pts), rigid(p, angle, tx, ty), new Float64Array(pts.length));
        expect(maxDifference(out, rigid(pts, angle, tx, ty))).toBeLessThanOrEqual(1e-10);
      }), seeded());
    });

    it('is continuous across a bisector: the two sides of it land together on the moved polyline (seeded)', () => {
      const arb = fc.record({
        lengths: fc.tuple(uniform(1, 4), uniform(1, 4)),
        turn: uniform(-2, 2),
        along: uniform(-0.25, 0.25),
        jitter: fc.array(uniform(-0.4, 0.4), { minLength: 6, maxLength: 6 }),
      });
      fc.assert(fc.property(arb, ({ lengths: [l0, l1], turn, along, jitter }) => {
        const p = poly(-l0, 0, 0, 0, l1 * Math.cos(turn), l1 * Math.sin(turn));
        // on the bisector at the joint (the origin), `along` of the shorter segment away from it
        const bx = -Math.sin(turn / 2), by = Math.cos(turn / 2);
        const t = along * Math.min(l0, l1);
        const tx = Math.cos(turn / 2), ty = Math.sin(turn / 2), eps = 1e-9;
        const pts = poly(t * bx - eps * tx, t * by - eps * ty, t * bx + eps * tx, t * by + eps * ty);
        const b = bindToPolyline(p, pts);
        expect(Array.from(b.segment)).toEqual([0, 1]);
        const moved = p.map((v, k) => v + jitter[k]!);
        const out = deformByPolyline(b, moved, new Float64Array(4));
        expect(Math.hypot(out[0]! - out[2]!, out[1]! - out[3]!)).toBeLessThan(1e-7);
      }), seeded());
    });

    it('refuses a polyline of another point count, a bad binding and a wrong out', () => {
      const b = bindToPolyline(poly(0, 0, 1, 0, 2, 1), poly(0.5, 0.5, 1, 1));
      expectInvalidInput(() => deformByPolyline(b, poly(0, 0, 1, 0), new Float64Array(4)), 'polyline');
      expectInvalidInput(() => deformByPolyline(b, poly(0, 0, 1, 0, 1, 0), new Float64Array(4)), 'polyline');
      expectInvalidInput(() => deformByPolyline(b, poly(0, 0, 1, 0, 2, 1), new Float64Array(2)), 'out');
      // a binding made by hand to the three arrays alone: its segments are checked against the polyline
      const byHand = { segment: Int32Array.of(1, 0), distance: Float64Array.of(0.5, 0), ratio: Float64Array.of(0.5, 1) };
      // segment 1 runs up from (1,0) after a left turn of 90 degrees: s0 = 0.5 tan 45, s1 = 2, s = 0.5 + 0.5 * 1.5
      expectVecClose(deformByPolyline(byHand, poly(0, 0, 1, 0, 1, 2), new Float64Array(4)), [0.5, 1.25, 1, 0], 1e-15, 'by hand');
      expectInvalidInput(() => deformByPolyline(byHand, poly(0, 0, 1, 0), new Float64Array(4)), 'binding');
      const broken = { ...b, segment: Int32Array.of(0, 5) };
      expectInvalidInput(() => deformByPolyline(broken, poly(0, 0, 1, 0, 2, 1), new Float64Array(4)), 'binding');
      expectInvalidInput(() => deformByPolyline({ ...b, ratio: Float64Array.of(0, NaN) }, poly(0, 0, 1, 0, 2, 1), new Float64Array(4)), 'binding');
    });
  });
});
