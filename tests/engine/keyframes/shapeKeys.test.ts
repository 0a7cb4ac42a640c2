import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve, createShapeKeys, createTrack, type ShapeKey } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';

type P = number[];

/**
 * The test's own arc-length resampling: the cumulative lengths of the polyline (closed: with
 * the closing edge), then for each target length a fresh scan from the first edge for the
 * last edge starting at or before it, and the point that far along that edge.
 */
function referenceResample(points: P[], closed: boolean, samples: number): number[][] {
  const q = points.map((p) => [p[0]!, p[1]!, p[2] ?? 0]);
  if (closed) q.push(q[0]!);
  const cumulative = [0];
  for (let i = 1; i < q.length; i++) cumulative.push(cumulative[i - 1]! + Math.hypot(...q[i]!.map((x, d) => x - q[i - 1]![d]!)));
  const length = cumulative[cumulative.length - 1]!;
  const out: number[][] = [];
  for (let j = 0; j < samples; j++) {
    const s = (j / (closed ? samples : samples - 1)) * length;
    let e = 0;
    while (e + 2 < q.length && cumulative[e + 1]! < s) e++;
    const span = cumulative[e + 1]! - cumulative[e]!;
    const w = span > 0 ? Math.min(1, (s - cumulative[e]!) / span) : 0;
    out.push(q[e]!.map((x, d) => x + w * (q[e + 1]![d]! - x)));
  }
  return out;
}

/** Point j of a flat curve. */
const pointOf = (flat: Float64Array, j: number) => Array.from(flat.subarray(3 * j, 3 * j + 3));

function expectCurve(actual: Float64Array, expected: number[][], tolerance: number): void {
  expect(actual.length).toBe(3 * expected.length);
  let worst = 0;
  expected.forEach((p, j) => p.forEach((x, d) => (worst = Math.max(worst, Math.abs(actual[3 * j + d]! - x)))));
  expect(worst).toBeLessThanOrEqual(tolerance);
}

/**
 * The normalized arc length of a point lying on an open polyline: the edge it is nearest
 * to (distance to the segment), the length before that edge plus its projection on it.
 */
function arcLengthOf(points: P[], x: number[]): { s: number; distance: number } {
  let best = { s: 0, distance: Infinity }, before = 0, total = 0;
  for (let i = 0; i + 1 < points.length; i++) total += Math.hypot(points[i + 1]![0]! - points[i]![0]!, points[i + 1]![1]! - points[i]![1]!);
  for (let i = 0; i + 1 < points.length; i++) {
    const [ax, ay] = points[i]!, [bx, by] = points[i + 1]!;
    const ex = bx! - ax!, ey = by! - ay!, len = Math.hypot(ex, ey);
    const w = Math.min(1, Math.max(0, ((x[0]! - ax!) * ex + (x[1]! - ay!) * ey) / (len * len)));
    const distance = Math.hypot(ax! + w * ex - x[0]!, ay! + w * ey - x[1]!);
    if (distance < best.distance) best = { s: (before + w * len) / total, distance };
    before += len;
  }
  return best;
}

/** A random open 2D polyline with x strictly increasing (so no edge overlaps another) of 2..12 points. */
const monotonePolyline = fc.array(fc.tuple(fc.double({ min: 0.05, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })), { minLength: 2, maxLength: 12 })
  .map((steps) => {
    let x = 0;
    return steps.map(([dx, y]) => [(x += dx), y]);
  });

const square = (size: number, [cx, cy]: number[]): P[] => [[cx! - size, cy! - size], [cx! + size, cy! - size], [cx! + size, cy! + size], [cx! - size, cy! + size]];

describe('keyframes/shapeKeys', () => {
  describe('createShapeKeys', () => {
    it('gives the key curves, resampled by arc length, at the key times', () => {
      // a 3-point L (length 1 + 2 = 3) and a 5-point zigzag; samples default to max(3, 5) = 5
      const a: P[] = [[0, 0], [1, 0], [1, 2]];
      const b: P[] = [[0, 1, 0], [1, 2, 0], [2, 1, 0], [3, 2, 0], [4, 1, 1]];
      const shapes = createShapeKeys([{ time: 0, points: a }, { time: 2, points: b }]);
      expect(shapes.samples).toBe(5);
      // the L at s = 0, 0.75, 1.5, 2.25, 3: (0,0), (0.75,0), (1,0.5), (1,1.25), (1,2)
      expectCurve(shapes.at(0), [[0, 0, 0], [0.75, 0, 0], [1, 0.5, 0], [1, 1.25, 0], [1, 2, 0]], 1e-15);
      expectCurve(shapes.at(0), referenceResample(a, false, 5), 1e-15);
      expectCurve(shapes.at(2), referenceResample(b, false, 5), 1e-14);
      expect(Array.from(shapes.keyCurves.subarray(15))).toEqual(Array.from(shapes.at(2)));
    });

    it('holds the first and last curve outside the keys', () => {
      const shapes = createShapeKeys([{ time: 1, points: [[0, 0], [1, 0]] }, { time: 3, points: [[0, 1], [2, 1]] }]);
      expect(Array.from(shapes.at(-5))).toEqual([0, 0, 0, 1, 0, 0]);
      expect(Array.from(shapes.at(Infinity))).toEqual([0, 1, 0, 2, 1, 0]);
      expect([shapes.startTime, shapes.endTime]).toEqual([1, 3]);
    });

    it('is the average of corresponding points midway between two linear keys', () => {
      // [0,0]-[2,0] at 0 and [0,2]-[4,2] at 1, 3 samples: (0,0),(1,0),(2,0) and (0,2),(2,2),(4,2); at 0.5 (0,1),(1.5,1),(3,1)
      const shapes = createShapeKeys([{ time: 0, points: [[0, 0], [2, 0]] }, { time: 1, points: [[0, 2], [4, 2]] }], { samples: 3 });
      expect(Array.from(shapes.at(0.5))).toEqual([0, 1, 0, 1.5, 1, 0, 3, 1, 0]);
      // a quarter of the way: (1 - 0.25) P_0 + 0.25 P_1, point 2: (0.75 * 2 + 0.25 * 4, 0.5) = (2.5, 0.5)
      expect(pointOf(shapes.at(0.25), 2)).toEqual([2.5, 0.5, 0]);
    });

    it('writes into the given out and allocates none of its own', () => {
      const shapes = createShapeKeys([{ time: 0, points: [[0, 0], [1, 0]] }, { time: 1, points: [[0, 1], [1, 1]] }]);
      const out = new Float64Array(6);
      expect(shapes.at(0.5, out)).toBe(out);
    });

    it('passes the Catmull-Rom curve in time through every key, C1 across them', () => {
      const keys: ShapeKey[] = [
        { time: 0, points: [[0, 0], [1, 0]] },
        { time: 0.5, points: [[0, 1], [1, 2], [2, 1]] },
        { time: 2, points: [[1, 0], [2, 3]] },
        { time: 2.5, points: [[0, -1], [0, 1], [3, 1], [3, -1]] },
      ];
      const shapes = createShapeKeys(keys, { temporal: 'catmull-rom', samples: 7 });
      for (const key of keys) expectCurve(shapes.at(key.time), referenceResample(key.points as P[], false, 7), 1e-14);
      // one-sided first differences at each interior key, O(h) apart from the derivative: h = 1e-6
      const h = 1e-6;
      for (const t of [0.5, 2]) {
        const here = shapes.at(t), left = shapes.at(t - h), right = shapes.at(t + h);
        for (let i = 0; i < here.length; i++) {
          const dl = (here[i]! - left[i]!) / h, dr = (right[i]! - here[i]!) / h;
          expect(Math.abs(dl - dr), `coordinate ${i} at ${t}`).toBeLessThan(1e-4 * (1 + Math.abs(dl)));
        }
      }
    });

    it('is the engine track of each coordinate with the Catmull-Rom tangents of the key times', () => {
      // Barry-Goldman: the slope at t_k of the parabola through three keys, a dt1/(dt0+dt1) + b dt0/(dt0+dt1)
      // (a, b the secants before and after); at the ends the chord. A Bezier key with handles at a third
      // of each interval along that slope is the same cubic Hermite.
      const times = [0, 1, 1.5, 4];
      const keys: ShapeKey[] = times.map((time, k) => ({ time, points: [[k, k * k], [3 - k, 1 + Math.sin(k)]] }));
      const shapes = createShapeKeys(keys, { temporal: 'catmull-rom' });
      for (let i = 0; i < 6; i++) {
        const v = times.map((t) => shapes.at(t)[i]!);
        const slope = times.map((_, k) => {
          if (k === 0) return (v[1]! - v[0]!) / (times[1]! - times[0]!);
          if (k === times.length - 1) return (v[k]! - v[k - 1]!) / (times[k]! - times[k - 1]!);
          const dt0 = times[k]! - times[k - 1]!, dt1 = times[k + 1]! - times[k]!;
          return ((v[k]! - v[k - 1]!) / dt0 * dt1 + (v[k + 1]! - v[k]!) / dt1 * dt0) / (dt0 + dt1);
        });
        const track = createTrack(times.map((time, k) => {
          const before = k > 0 ? (time - times[k - 1]!) / 3 : 0, after = k + 1 < times.length ? (times[k + 1]! - time) / 3 : 0;
          return { time, value: v[k]!, handleType: 'free' as const, inHandle: [-before, -before * slope[k]!] as const, outHandle: [after, after * slope[k]!] as const };
        }));
        for (let t = -0.5; t <= 4.5; t += 0.0625) expect(Math.abs(shapes.at(t)[i]! - track.evaluate(t)), `coordinate ${i} at ${t}`).toBeLessThan(1e-12);
      }
    });

    it('makes Catmull-Rom in time the linear one with two keys (both tangents the chord)', () => {
      // h00 P0 + h01 P1 + (h10 + h11)(P1 - P0) = P0 + s (P1 - P0): 2s^3 - 3s^2 ... sum to s
      const keys: ShapeKey[] = [{ time: 0, points: [[0, 0], [1, 0]] }, { time: 2, points: [[1, 1], [3, 2]] }];
      const linear = createShapeKeys(keys), cubic = createShapeKeys(keys, { temporal: 'catmull-rom' });
      for (const t of [0.3, 1, 1.7]) expectCurve(cubic.at(t), [pointOf(linear.at(t), 0), pointOf(linear.at(t), 1)], 1e-15);
    });

    it('starts a closed key where it best matches the key before, either way round (aligned)', () => {
      // the same square, moved by (5, 0), drawn from another corner and the other way round: aligned, the
      // in-betweens only translate it; 8 samples at j/8 of 8 (every corner and every edge midpoint)
      const first = square(1, [0, 0]);
      const second = [...square(1, [5, 0])].reverse();       // corners (4,1), (6,1), (6,-1), (4,-1)
      const shapes = createShapeKeys([{ time: 0, points: first, closed: true }, { time: 1, points: second, closed: true }], { samples: 8 });
      const start = shapes.at(0), end = shapes.at(1), mid = shapes.at(0.5);
      expectCurve(start, referenceResample(first, true, 8), 1e-15);
      for (let j = 0; j < 8; j++) {
        expect(pointOf(end, j)).toEqual([start[3 * j]! + 5, start[3 * j + 1]!, 0]);
        expect(pointOf(mid, j)).toEqual([start[3 * j]! + 2.5, start[3 * j + 1]!, 0]);
      }
      // 'first-point' keeps the drawn start: the second key's first resampled point is its first point (4, 1)
      const given = createShapeKeys([{ time: 0, points: first, closed: true }, { time: 1, points: second, closed: true }], { samples: 8, closedStart: 'first-point' });
      expectCurve(given.at(1), referenceResample(second, true, 8), 1e-15);
      expect(pointOf(given.at(1), 0)).toEqual([4, 1, 0]);
    });

    it('aligns closed keys of many samples too (beyond 2048, on every third point for 4100)', () => {
      // ceil(4100 / 2048) = 3: starts at multiples of 3 first, then every start within 3 of the best; the
      // second square runs (6,1), (6,-1), (4,-1), (4,1): the first's start (-1,-1) matches (4,-1), sample
      // 2 * 4100 / 4 = 2050, not a multiple of 3
      const first = square(1, [0, 0]), second = [[6, 1], [6, -1], [4, -1], [4, 1]];
      const shapes = createShapeKeys([{ time: 0, points: first, closed: true }, { time: 1, points: second, closed: true }], { samples: 4100 });
      const a = shapes.at(0), b = shapes.at(1);
      let worst = 0;
      for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(b[i]! - a[i]! - (i % 3 === 0 ? 5 : 0)));
      expect(worst).toBeLessThan(1e-12);
    });

    it("resamples the centripetal Catmull-Rom through a key's points by its arc length (keyCurve)", () => {
      // the test's own: the engine's curve (createCurve) as a polyline of 20 000 chords, resampled as above;
      // chords of length h on curvature k sit within k h^2 / 8 of the curve (about 1e-8 here)
      const open: P[] = [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 3, 0]];
      const closed: P[] = [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 3, 0], [0, 1, 0]];
      for (const [points, isClosed] of [[open, false], [closed, true]] as const) {
        const shapes = createShapeKeys([{ time: 0, points, closed: isClosed }, { time: 1, points: points.map(([x, y, z]) => [2 * x!, y!, z!]), closed: isClosed }],
          { samples: 33, keyCurve: 'centripetal', closedStart: 'first-point' });
        const curve = createCurve({ kind: 'catmull-rom', points, parameterization: 'centripetal', closed: isClosed });
        const dense = Array.from({ length: 20001 }, (_, i) => Array.from(curve.point(i / 20000)));
        expectCurve(shapes.at(0), referenceResample(dense, false, isClosed ? 34 : 33).slice(0, 33), 1e-6);
      }
    });

    it('finds the same curves by bisection as in playback order', () => {
      const keys: ShapeKey[] = [0, 1, 2, 3, 4, 5].map((time) => ({ time, points: [[0, time], [1 + time, 0], [2, 2 * time]] }));
      const shapes = createShapeKeys(keys, { temporal: 'catmull-rom' });
      const ts = Array.from({ length: 101 }, (_, i) => i * 0.05);
      const inOrder = ts.map((t) => Array.from(shapes.at(t)));
      const backwards = [...ts].reverse().map((t) => Array.from(shapes.at(t))).reverse();
      expect(backwards).toEqual(inOrder);
      // just before the cached segment's start: at(2.5) caches [2, 3); 1.995 is in [1, 2), as a fresh patch finds
      shapes.at(2.5);
      expect(Array.from(shapes.at(1.995))).toEqual(Array.from(createShapeKeys(keys, { temporal: 'catmull-rom' }).at(1.995)));
    });

    describe('properties (seeded)', () => {
      it('puts point j of every key at normalized arc length j / (samples - 1)', () => {
        fc.assert(fc.property(fc.array(monotonePolyline, { minLength: 2, maxLength: 4 }), fc.integer({ min: 2, max: 40 }), (curves, samples) => {
          const shapes = createShapeKeys(curves.map((points, k) => ({ time: k, points })), { samples });
          curves.forEach((points, k) => {
            const curve = shapes.at(k);
            for (let j = 0; j < samples; j++) {
              const { s, distance } = arcLengthOf(points, pointOf(curve, j));
              expect(distance).toBeLessThan(1e-12);
              expect(Math.abs(s - j / (samples - 1))).toBeLessThan(1e-12);
            }
          });
        }), seeded(100));
      });

      it('gives every key curve as the independent resampling, open or closed (first point kept)', () => {
        const curve = fc.array(fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })), { minLength: 3, maxLength: 15 })
          .filter((points) => points.some((p) => p.some((x, d) => Math.abs(x - points[0]![d]!) > 1e-3)));
        fc.assert(fc.property(fc.array(curve, { minLength: 2, maxLength: 4 }), fc.boolean(), fc.integer({ min: 3, max: 30 }), (curves, closed, samples) => {
          const shapes = createShapeKeys(curves.map((points, k) => ({ time: 0.5 * k, points, closed })), { samples, closedStart: 'first-point' });
          curves.forEach((points, k) => expectCurve(shapes.at(0.5 * k), referenceResample(points, closed, samples), 1e-12));
        }), seeded(100));
      });

      it('is the linear interpolation of corresponding key points at any time between them', () => {
        fc.assert(fc.property(fc.array(monotonePolyline, { minLength: 2, maxLength: 4 }), fc.double({ min: 0, max: 1, noNaN: true }), (curves, f) => {
          const shapes = createShapeKeys(curves.map((points, k) => ({ time: 2 * k, points })));
          const k = Math.min(curves.length - 2, Math.floor(f * (curves.length - 1)));
          const u = f * (curves.length - 1) - k, t = 2 * (k + u);
          const a = shapes.at(2 * k).slice(), b = shapes.at(2 * k + 2).slice(), x = shapes.at(t);
          for (let i = 0; i < x.length; i++) expect(Math.abs(x[i]! - (a[i]! + u * (b[i]! - a[i]!)))).toBeLessThan(1e-12);
        }), seeded());
      });

      it('leaves a closed aligned curve the same point set, its start turned and perhaps reversed', () => {
        fc.assert(fc.property(fc.integer({ min: 3, max: 9 }), fc.integer({ min: 0, max: 20 }), fc.boolean(), fc.double({ min: 0.5, max: 2, noNaN: true }), (sides, turn, reversed, scale) => {
          // a regular polygon, and the same polygon scaled, its start moved by `turn` corners and maybe reversed
          const polygon = (start: number, r: number, dir: number) => Array.from({ length: sides }, (_, i) => {
            const a = (2 * Math.PI * (start + dir * i)) / sides;
            return [r * Math.cos(a), r * Math.sin(a)];
          });
          const second = polygon(turn, scale, reversed ? -1 : 1);
          const shapes = createShapeKeys([{ time: 0, points: polygon(0, 1, 1), closed: true }, { time: 1, points: second, closed: true }], { samples: 2 * sides });
          // aligned, point j of the second key is point j of the first scaled: the polygons are matched corner to corner
          const a = shapes.at(0), b = shapes.at(1);
          for (let i = 0; i < a.length; i++) expect(Math.abs(b[i]! - scale * a[i]!)).toBeLessThan(1e-12);
        }), seeded());
      });
    });

    describe('refusals', () => {
      const line = [[0, 0], [1, 0]];
      it('names the field of each bad input', () => {
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }]), 'keys');
        expectInvalidInput(() => createShapeKeys('x' as never), 'keys');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 0, points: line }]), 'keys[1].time');
        expectInvalidInput(() => createShapeKeys([{ time: 1, points: line }, { time: 0, points: line }]), 'keys[1].time');
        expectInvalidInput(() => createShapeKeys([{ time: NaN, points: line }, { time: 1, points: line }]), 'keys[0].time');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: [[0, 0]] }, { time: 1, points: line }]), 'keys[0].points');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: [[0, 0], [0, NaN]] }]), 'keys[1].points[1]');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: [[0, 0], [1]] }]), 'keys[1].points[1]');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: [[2, 2], [2, 2], [2, 2]] }]), 'keys[1].points');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line, closed: true }, { time: 1, points: line }]), 'keys[0].points');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: square(1, [0, 0]), closed: true }, { time: 1, points: line }]), 'keys[1].closed');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }], { samples: 1 }), 'samples');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }], { samples: 2.5 }), 'samples');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }], { temporal: 'cubic' as never }), 'temporal');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }], { closedStart: 'x' as never }), 'closedStart');
        expectInvalidInput(() => createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }], { keyCurve: 'bezier' as never }), 'keyCurve');
        const shapes = createShapeKeys([{ time: 0, points: line }, { time: 1, points: line }]);
        expectInvalidInput(() => shapes.at(NaN), 'time');
        expectInvalidInput(() => shapes.at(0.5, new Float64Array(5)), 'out');
      });
    });
  });
});
