import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createCurve, createFfd, createFrameField, createKeyedLattice, createLattice, createLatticeTraversal, createPathMotion,
  createVec3Track, easeLinear, ffdDeformer, type Lattice,
} from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { uniform } from '../meshes';

const box = (): Lattice => createLattice({ origin: [0, 0, 0], axes: [[4, 0, 0], [0, 2, 0], [0, 0, 2]], divisions: [3, 2, 2] });
/** The index of point (i, j, k) of a 3 x 2 x 2 lattice. */
const at = (i: number, j: number, k: number) => (i * 3 + j) * 3 + k;
const pointOf = (lat: Lattice, q: number) => Array.from(lat.controlPoints.subarray(3 * q, 3 * q + 3));

describe('deform/ffd/animated', () => {
  describe('createKeyedLattice', () => {
    it('sets the keyed control points to their tracks\' values, and the deformation follows (linear keys: closed form)', () => {
      const lat = box();
      // the middle top point (i, j, k) = (1, 1, 2), rest (4/3, 1, 2), keyed up by 1 between 0 s and 2 s, linearly
      const q = at(1, 1, 2), rest = pointOf(lat, q);
      const keyed = createKeyedLattice(lat, [{ point: q, keys: [
        { time: 0, value: rest, interpolation: 'linear' }, { time: 2, value: [rest[0]!, rest[1]!, rest[2]! + 1], interpolation: 'linear' },
      ] }]);
      expect(keyed.startTime).toBe(0);
      expect(keyed.endTime).toBe(2);
      const p = Float64Array.of(4 / 3, 1, 2, 0, 0, 0);
      const ffd = createFfd(lat, p);
      keyed.setTime(0);
      expect(Array.from(ffd.apply(new Float64Array(6)))).toEqual(Array.from(p));
      keyed.setTime(1.5);
      // 3/4 of the way: the point at the control point's rest place has weight B_1^3(1/3) B_1^2(1/2) B_2^2(1) = (4/9)(1/2)(1) = 2/9
      expectVecClose(pointOf(lat, q), [rest[0]!, rest[1]!, rest[2]! + 0.75], 1e-15, 'keyed point');
      expectVecClose(ffd.apply(new Float64Array(6)), [4 / 3, 1, 2 + 0.75 * (2 / 9), 0, 0, 0], 1e-15, 'deformed');
      // after the last key the last value holds
      keyed.setTime(5);
      expect(pointOf(lat, q)[2]).toBe(3);
    });

    it('plays any vec3 track: the keyed points are the tracks at every time, the others untouched (seeded)', () => {
      const keysArb = fc.array(fc.tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), { minLength: 2, maxLength: 5 });
      fc.assert(fc.property(fc.uniqueArray(fc.integer({ min: 0, max: 35 }), { minLength: 1, maxLength: 6 }), keysArb, uniform(-1, 5),
        (indices, values, time) => {
          const lat = box();
          lat.controlPoints[0] = -9;   // an edit of an unkeyed point (index 0 is keyed only if drawn, then overwritten)
          const tracks = indices.map((_, n) => createVec3Track(values.map((v, k) => ({ time: k, value: [v[0] + n, v[1], v[2]] }))));
          const keyed = createKeyedLattice(lat, indices.map((point, n) => ({ point, track: tracks[n]! })));
          keyed.setTime(time);
          indices.forEach((q, n) => expect(pointOf(lat, q)).toEqual(Array.from(tracks[n]!.evaluate(time))));
          if (!indices.includes(0)) expect(lat.controlPoints[0]).toBe(-9);
          for (let q = 1; q < 36; q++) if (!indices.includes(q)) expect(pointOf(lat, q)).toEqual(Array.from(lat.restPoints.subarray(3 * q, 3 * q + 3)));
        }), seeded(100));
    });

    it('refuses points that are not control points or keyed twice, entries without a track, bad keys and times, the field named', () => {
      const lat = box();
      const keys = [{ time: 0, value: [0, 0, 0] }];
      expectInvalidInput(() => createKeyedLattice(lat, [{ point: 36, keys }]), 'keyed[0].point');
      expectInvalidInput(() => createKeyedLattice(lat, [{ point: 1.5, keys }]), 'keyed[0].point');
      expectInvalidInput(() => createKeyedLattice(lat, [{ point: 1, keys }, { point: 1, keys }]), 'keyed[1].point');
      expectInvalidInput(() => createKeyedLattice(lat, [{ point: 1 } as never]), 'keyed[0]');
      expectInvalidInput(() => createKeyedLattice(lat, [{ point: 1, keys: [{ time: 0, value: [0, 0] }] }]), 'keyed[0].keys[0].value');
      expectInvalidInput(() => createKeyedLattice(lat, {} as never), 'keyed');
      const keyed = createKeyedLattice(lat, [{ point: 1, track: { evaluate: (_t, out) => out.fill(NaN) } }]);
      expectInvalidInput(() => keyed.setTime(NaN), 'time');
      expectInvalidInput(() => keyed.setTime(0), 'keyed[0].track');
    });
  });

  describe('createLatticeTraversal', () => {
    // a lattice bulged in its middle (top middle points raised by 0.5) over x 0..4; a small object travelling along x
    const bulged = () => {
      const lat = box();
      for (const j of [0, 1, 2]) for (const i of [1, 2]) lat.controlPoints[3 * at(i, j, 2) + 2]! += 0.5;
      return lat;
    };
    const object = Float64Array.of(-1, 1, 1.5, -0.5, 1, 1.5, -1, 0.5, 1, -0.75, 1.5, 1.8);
    const straight = createPathMotion(createCurve({ kind: 'polyline', points: [[0, 0, 0], [6, 0, 0]] }), easeLinear(), { durationSec: 3 });

    it('carries the object along the path and deforms it where it is: at t, the lattice\'s FFD of p + P(t) - P(0) (seeded)', () => {
      const lat = bulged(), travel = createLatticeTraversal(lat, object, straight);
      fc.assert(fc.property(uniform(0, 3), (t) => {
        // the polyline at linear speed: P(t) = (2 t, 0, 0)
        const placed = object.map((v, k) => (k % 3 === 0 ? v + 2 * t : v));
        expectVecClose(travel.place(t, new Float64Array(12)), placed, 1e-12, 'placed');
        const expected = ffdDeformer(lat).apply(placed, new Float64Array(12));
        expectVecClose(travel.at(t, new Float64Array(12)), expected, 1e-12, 'deformed');
      }), seeded(100));
      // at t = 0 the object is still outside (x < 0): undeformed; at 1 s it is inside (x 1..1.5) and rises
      expectVecClose(travel.at(0, new Float64Array(12)), object, 1e-15, 'outside at 0');
      const mid = travel.at(1, new Float64Array(12));
      expect(mid[2]).toBeGreaterThan(object[2]! + 0.01);
    });

    it('changes shape continuously as it goes (seeded)', () => {
      const lat = bulged(), travel = createLatticeTraversal(lat, object, straight);
      fc.assert(fc.property(uniform(0.001, 2.999), (t) => {
        const a = travel.at(t - 1e-7, new Float64Array(12)), b = travel.at(t + 1e-7, new Float64Array(12));
        // the motion is 2 units a second: 4e-7 of travel; the bulge's slope is below 2
        expect(maxDifference(a, b)).toBeLessThan(4e-6);
      }), seeded(100));
    });

    it('turns with the path\'s frame when given one: rigid placement, the object as it is at time 0', () => {
      // starting along (1, 1, 1), so the frame at 0 is not the identity
      const curve = createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [1, 1, 1], [3, 1, 0], [3, 3, 1]] });
      const motion = createPathMotion(curve, easeLinear(), { durationSec: 2 });
      const travel = createLatticeTraversal(bulged(), object, motion, { frames: createFrameField(curve) });
      expectVecClose(travel.place(0, new Float64Array(12)), object, 1e-14, 'at 0');
      const end = travel.place(2, new Float64Array(12));
      const distance = (p: Float64Array, a: number, b: number) => Math.hypot(p[3 * a]! - p[3 * b]!, p[3 * a + 1]! - p[3 * b + 1]!, p[3 * a + 2]! - p[3 * b + 2]!);
      for (const [a, b] of [[0, 1], [0, 2], [1, 3], [2, 3]]) expect(distance(end, a!, b!)).toBeCloseTo(distance(object, a!, b!), 12);
      // it turned: the first edge (along +x at 0) is not along +x at the end
      expect(Math.abs(end[3]! - end[0]!)).toBeLessThan(0.49);
    });

    it('refuses a non-finite object, a missing motion, a bad frame field, times outside the motion', () => {
      expectInvalidInput(() => createLatticeTraversal(box(), Float64Array.of(0, NaN, 0), straight), 'positions');
      expectInvalidInput(() => createLatticeTraversal(box(), object, {} as never), 'motion');
      expectInvalidInput(() => createLatticeTraversal(box(), object, straight, { frames: {} as never }), 'frames');
      const travel = createLatticeTraversal(box(), object, straight);
      expectInvalidInput(() => travel.at(4, new Float64Array(12)), 'timeSec');
      expectInvalidInput(() => travel.at(1, new Float64Array(9)), 'out');
    });
  });
});
