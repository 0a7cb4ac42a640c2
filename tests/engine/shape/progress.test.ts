import { describe, expect, it } from 'vitest';
import { mergeBySheets, mergeOnSphere, sphericalEmbedding } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { cube, mug, radialMesh, rotated } from './meshes';

/** The calls a progress callback heard, as [done, total] pairs. */
function listen(): { calls: Array<[number, number]>; onProgress: (done: number, total: number) => void } {
  const calls: Array<[number, number]> = [];
  return { calls, onProgress: (done, total) => { calls.push([done, total]); } };
}

const ball = radialMesh(() => 1, 20, 24);
const lump = rotated(radialMesh((x, y, z) => 1.5 + 0.3 * x * y + 0.2 * z, 21, 23), [0.3, 0.8, -0.5], 0.7);

describe('shape/spherical', () => {
  describe('mergeOnSphere (onProgress)', () => {
    it("counts A's triangles the walk has reached, never backwards, all of them at the end; the merge the same as without it", () => {
      const { calls, onProgress } = listen();
      const heard = mergeOnSphere(ball, lump, { centerA: [0, 0, 0], centerB: [0, 0, 0], onProgress });
      const quiet = mergeOnSphere(ball, lump, { centerA: [0, 0, 0], centerB: [0, 0, 0] });
      expect(Array.from(heard.a.positions)).toEqual(Array.from(quiet.a.positions));
      // a call every 1024 pairs of faces (the union has about 4 500 here) and one at the end
      expect(calls.length).toBeGreaterThan(2);
      const total = ball.indices.length / 3;
      for (const [k, [done, of]] of calls.entries()) {
        expect(of).toBe(total);
        expect(done).toBeLessThanOrEqual(total);
        if (k > 0) expect(done).toBeGreaterThanOrEqual(calls[k - 1]![0]);
      }
      expect(calls[calls.length - 1]).toEqual([total, total]);
      expect(calls[0]![0]).toBeLessThan(total / 2);
    });
    it('refuses an onProgress that is not a function, naming it', () => {
      expectInvalidInput(() => mergeOnSphere(ball, lump, { centerA: [0, 0, 0], centerB: [0, 0, 0], onProgress: 3 as never }), 'onProgress');
    });
  });
});

describe('shape/sphereEmbed', () => {
  describe('sphericalEmbedding (onProgress)', () => {
    it('counts the sweeps of the iterations, one call a sweep, the last at the total (at once when it settles early)', () => {
      const { calls, onProgress } = listen();
      const s = sphericalEmbedding(mug(16, 3), { iterations: 40, onProgress });
      expect(Array.from(s)).toEqual(Array.from(sphericalEmbedding(mug(16, 3), { iterations: 40 })));
      expect(calls.length).toBeGreaterThan(0);
      expect(calls.length).toBeLessThanOrEqual(40);
      calls.forEach(([done, total], k) => { expect(total).toBe(40); if (k < calls.length - 1) expect(done).toBe(k + 1); });
      expect(calls[calls.length - 1]).toEqual([40, 40]);
    });
  });
});

describe('shape/sheets', () => {
  describe('mergeBySheets (onProgress)', () => {
    it('counts the pairs reduced to single faces of those and the least still to come: rising, done at the end', () => {
      const { calls, onProgress } = listen();
      const heard = mergeBySheets(ball, lump, { onProgress });
      expect(Array.from(heard.b.positions)).toEqual(Array.from(mergeBySheets(ball, lump).b.positions));
      expect(calls.length).toBeGreaterThan(2);
      let last = 0;
      for (const [done, total] of calls) {
        expect(done).toBeLessThanOrEqual(total);
        expect(done).toBeGreaterThanOrEqual(last);
        last = done;
      }
      const [done, total] = calls[calls.length - 1]!;
      expect(done).toBe(total);
      // a leaf is a pair of matched faces, each triangulated into one triangle or more
      expect(done).toBeLessThanOrEqual(heard.a.indices.length / 3);
      // the estimate is a lower bound on the leaves: the first call's total is no more than the end's
      expect(calls[0]![1]).toBeLessThanOrEqual(total);
      expectInvalidInput(() => mergeBySheets(cube(1), ball, { onProgress: 'no' as never }), 'onProgress');
    }, 30_000);
  });
});
