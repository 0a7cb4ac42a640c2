import { describe, expect, it } from 'vitest';
import { createTrack, type HandleType, type ScalarKey } from '../../../src/engine/index';

const third = 1 / 3;

/** Keys at the given (time, value) pairs, all of one handle type. */
function keysOf(points: ReadonlyArray<readonly [number, number]>, handleType: HandleType, extra: Partial<ScalarKey>[] = []): ScalarKey[] {
  return points.map(([time, value], i) => ({ time, value, handleType, ...extra[i] }));
}

function handles(keys: ScalarKey[], i: number): number[][] {
  const key = createTrack(keys).keys[i]!;
  return [[...key.inHandle], [...key.outHandle]];
}

function expectHandles(actual: number[][], expected: number[][], tolerance = 1e-15): void {
  const worst = Math.max(...actual.flatMap((h, i) => h.map((x, j) => Math.abs(x - expected[i]![j]!))));
  expect(worst, `got ${JSON.stringify(actual)}, expected ${JSON.stringify(expected)}`).toBeLessThanOrEqual(tolerance);
}

describe('keyframes/handles', () => {
  describe('resolveHandles (auto)', () => {
    it('is flat at a middle key that is an extreme: (0,0), (1,1), (2,0) has m = (0 - 0) / 2 = 0', () => {
      const keys = keysOf([[0, 0], [1, 1], [2, 0]], 'auto');
      expectHandles(handles(keys, 1), [[-third, 0], [third, 0]]);
      // and so the curve peaks at the key: derivative 0 there, value 1 the maximum
      const track = createTrack(keys);
      expect(track.derivative(1)).toBe(0);
      for (let t = 0; t <= 2; t += 0.01) expect(track.evaluate(t)).toBeLessThanOrEqual(1);
    });

    it('follows the neighbours\' chord, a third of each interval long, and overshoots where it must', () => {
      // (0,0), (1,2), (2,1): m = (1 - 0) / 2 = 0.5: in [-1/3, -1/6], out [1/3, 1/6]. Segment 1 has
      // V = 2, 2 + 1/6, 1, 1 (last key flat); at s = tau = 0.1:
      // 0.729 (2) + 0.243 (13/6) + 0.027 (1) + 0.001 (1) = 2.0125 > 2, past the key's value
      const keys = keysOf([[0, 0], [1, 2], [2, 1]], 'auto');
      expectHandles(handles(keys, 1), [[-third, -1 / 6], [third, 1 / 6]]);
      expect(Math.abs(createTrack(keys).evaluate(1.1) - 2.0125)).toBeLessThan(1e-15);
    });

    it('is a third of its own interval on uneven times, and flat at the ends', () => {
      // (0,0), (1,1), (4,7): m = 7 / 4; in dt -1/3, out dt 1; first key in mirrored from its out
      const keys = keysOf([[0, 0], [1, 1], [4, 7]], 'auto');
      expectHandles(handles(keys, 1), [[-third, -7 / 12], [1, 7 / 4]]);
      expectHandles(handles(keys, 0), [[-third, 0], [third, 0]]);
      expectHandles(handles(keys, 2), [[-1, 0], [1, 0]]);
    });
  });

  describe('resolveHandles (auto-clamped)', () => {
    it('is flat at a key that is not strictly between its neighbours, where auto is not', () => {
      // (0,0), (1,2), (2,1): the middle key is a maximum; flat handles, V = 2, 2, 1, 1 on segment 1,
      // at s = 0.1: 0.729 (2) + 0.243 (2) + 0.027 + 0.001 = 1.972
      const keys = keysOf([[0, 0], [1, 2], [2, 1]], 'auto-clamped');
      expectHandles(handles(keys, 1), [[-third, 0], [third, 0]]);
      expect(Math.abs(createTrack(keys).evaluate(1.1) - 1.972)).toBeLessThan(1e-15);
      // a repeated value is not strictly between: (0,1), (1,1), (2,3) is flat at key 1
      expectHandles(handles(keysOf([[0, 1], [1, 1], [2, 3]], 'auto-clamped'), 1), [[-third, 0], [third, 0]]);
    });

    it('cuts a handle back to its neighbour\'s value and turns the other onto its line', () => {
      // (0,0), (1,1), (2,10): auto m = 10 / 2 = 5 would put the in handle at 1 - 5/3 < 0 = v_prev;
      // bound min(1 / (1/3), 9 / (1/3)) = 3: in [-1/3, -1] (its value exactly v_prev), out [1/3, 1]
      const keys = keysOf([[0, 0], [1, 1], [2, 10]], 'auto-clamped');
      expectHandles(handles(keys, 1), [[-third, -1], [third, 1]]);
      expectHandles(handles(keysOf([[0, 0], [1, 1], [2, 10]], 'auto'), 1), [[-third, -5 / 3], [third, 5 / 3]]);
      // the right side cuts the same way: (0,0), (1,9), (2,10): m = 5, bound 1 / (1/3) = 3
      expectHandles(handles(keysOf([[0, 0], [1, 9], [2, 10]], 'auto-clamped'), 1), [[-third, -1], [third, 1]]);
    });

    it('is the default handle type, and the default interpolation is bezier', () => {
      const key = createTrack([{ time: 0, value: 0 }, { time: 1, value: 1 }]).keys[0]!;
      expect(key.handleType).toBe('auto-clamped');
      expect(key.interpolation).toBe('bezier');
    });
  });

  describe('resolveHandles (vector)', () => {
    it('points each handle a third of the way to its neighbour; between two vector keys the line', () => {
      // (0,0), (1,3), (3,0): key 1 in [-1/3, -1], out [2/3, -1]; key 0 out [1/3, 1], in mirrored
      const keys = keysOf([[0, 0], [1, 3], [3, 0]], 'vector');
      expectHandles(handles(keys, 1), [[-third, -1], [2 / 3, -1]]);
      expectHandles(handles(keys, 0), [[-third, -1], [third, 1]]);
      expectHandles(handles(keys, 2), [[-2 / 3, 1], [2 / 3, -1]]);
      const track = createTrack(keys);
      // v = 3 t on [0, 1], 3 - 1.5 (t - 1) on [1, 3]
      for (const [t, v] of [[0.5, 1.5], [0.9, 2.7], [2, 1.5]] as const) expect(Math.abs(track.evaluate(t) - v)).toBeLessThan(1e-15);
      expect(Math.abs(track.derivative(0.5) - 3)).toBeLessThan(1e-14);
    });
  });

  describe('resolveHandles (free and aligned)', () => {
    it('keeps free handles as given and gives a missing one the auto-clamped handle', () => {
      const points = [[0, 0], [1, 1], [2, 3]] as const;
      const given = keysOf(points, 'free', [{}, { inHandle: [-0.2, 0.7], outHandle: [0.5, -2] }]);
      expectHandles(handles(given, 1), [[-0.2, 0.7], [0.5, -2]]);
      const outOnly = keysOf(points, 'free', [{}, { outHandle: [0.5, -2] }]);
      // auto-clamped at (1,1) between (0,0) and (2,3): m = 1.5, in [-1/3, -0.5]
      expectHandles(handles(outOnly, 1), [[-third, -0.5], [0.5, -2]]);
    });

    it('turns the in handle onto the out handle\'s line, keeping its length', () => {
      // out [1, 1], in [-0.5, 0.5] (length sqrt(0.5)): in = -(1, 1) sqrt(0.5) / sqrt(2) = [-0.5, -0.5]
      const keys = keysOf([[0, 0], [1, 1], [2, 3]], 'aligned', [{}, { inHandle: [-0.5, 0.5], outHandle: [1, 1] }]);
      expectHandles(handles(keys, 1), [[-0.5, -0.5], [1, 1]]);
    });

    it('aligns a given in handle to the auto-clamped out handle when the out handle is missing', () => {
      // out = auto-clamped [1/3, 0.5] (m = 1.5); in [-0.6, 0.8] has length 1: in = -(1/3, 0.5) / |(1/3, 0.5)|
      const keys = keysOf([[0, 0], [1, 1], [2, 3]], 'aligned', [{}, { inHandle: [-0.6, 0.8] }]);
      const length = Math.hypot(third, 0.5);
      expectHandles(handles(keys, 1), [[-third / length, -0.5 / length], [third, 0.5]]);
    });

    it('leaves the in handle where the out handle has no direction (length 0)', () => {
      const keys = keysOf([[0, 0], [1, 1], [2, 3]], 'aligned', [{}, { inHandle: [-0.6, 0.8], outHandle: [0, 0] }]);
      expectHandles(handles(keys, 1), [[-0.6, 0.8], [0, 0]]);
    });

    it('puts a handle that points the wrong way in time at dt = 0, its dv kept (vertical)', () => {
      const keys = keysOf([[0, 0], [1, 1], [2, 3]], 'free', [{}, { inHandle: [0.5, 1], outHandle: [-1, 2] }]);
      expectHandles(handles(keys, 1), [[0, 1], [0, 2]]);
    });
  });
});
