import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  addDeformer, baseMesh, boundsOf, defaultDeformer, keyField, meshProject, moveGraphKey, setKeyHandle, setKeysHandleType, setKeysInterpolation,
  trackCurve, validateProject, type Project,
} from '../../src/document/index';

const TUBE = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };

/** A taper whose scaleMax is keyed 1, 0.4, 0.9 at 0, 1 and 2 s (auto-clamped Bezier keys). */
function keyed(): Project {
  let project = addDeformer(meshProject('t', TUBE), 'm1', defaultDeformer('taper', boundsOf(baseMesh(TUBE).positions))).project;
  for (const [t, v] of [[0, 1], [1, 0.4], [2, 0.9]] as const) project = keyField(project, { collection: 'deformers', recordId: 'f1', field: 'scaleMax' }, t, v).project;
  return project;
}
const track = (p: Project) => Object.values(p.tracks)[0]!;
const middle = (p: Project) => track(p).keys[1]!;

describe('document/graph', () => {
  describe('moveGraphKey', () => {
    it('moves a key in time and value, kept between its neighbours', () => {
      const project = keyed();
      const moved = moveGraphKey(project, track(project).id, middle(project).id, 1.25, 0.6);
      expect(middle(moved)).toMatchObject({ timeSec: 1.25, value: 0.6 });
      // past the next key (2 s): held just before it
      const far = moveGraphKey(project, track(project).id, middle(project).id, 5, 0.6);
      expect(middle(far).timeSec).toBeLessThan(2);
      expect(middle(far).timeSec).toBeGreaterThan(1.999);
      expect(validateProject(far).ok).toBe(true);
      expect(moveGraphKey(project, track(project).id, middle(project).id, Number.NaN, 0)).toBe(project);
    });
  });

  describe('setKeyHandle', () => {
    it('turns an auto-clamped key aligned: the dragged handle where dropped, the other in line on the far side, its length kept', () => {
      const project = keyed();
      const before = trackCurve(track(project)).keys[1]!;
      const dragged = setKeyHandle(project, track(project).id, middle(project).id, 'out', [0.3, 0.2]);
      const key = middle(dragged);
      expect(key.handleType).toBe('aligned');
      expect(key.outHandle).toEqual([0.3, 0.2]);
      // in = -(out / |out|) |in before|: (-0.3, -0.2) / 0.3606 x |in before|
      const keep = Math.hypot(before.inHandle[0], before.inHandle[1]);
      expect(key.inHandle![0]).toBeCloseTo((-0.3 / Math.hypot(0.3, 0.2)) * keep, 12);
      expect(key.inHandle![1]).toBeCloseTo((-0.2 / Math.hypot(0.3, 0.2)) * keep, 12);
      // and the curve is C1 there: the same slope either side
      const curve = trackCurve(track(dragged));
      expect(curve.derivative(1 - 1e-7)).toBeCloseTo(curve.derivative(1 + 1e-7), 4);
    });

    it('turns a vector key free (only the dragged handle moves), and never lets an in handle reach forward in time', () => {
      let project = keyed();
      project = setKeysHandleType(project, [{ trackId: track(project).id, keyId: middle(project).id }], 'vector');
      expect(middle(project)).toMatchObject({ handleType: 'vector', inHandle: null, outHandle: null });
      const resolved = trackCurve(track(project)).keys[1]!;
      const dragged = setKeyHandle(project, track(project).id, middle(project).id, 'in', [0.4, 0.1]);
      expect(middle(dragged).handleType).toBe('free');
      // dt clamped to 0 (time monotone); the out handle left as the vector rule had it
      expect(middle(dragged).inHandle).toEqual([0, 0.1]);
      expect(middle(dragged).outHandle).toEqual([resolved.outHandle[0], resolved.outHandle[1]]);
    });

    it('keeps the track valid and its curve finite everywhere for any seeded handle drag', () => {
      fc.assert(fc.property(fc.constantFrom<'in' | 'out'>('in', 'out'), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), (side, dt, dv) => {
        const project = keyed();
        const dragged = setKeyHandle(project, track(project).id, middle(project).id, side, [dt, dv]);
        expect(validateProject(dragged).ok).toBe(true);
        const curve = trackCurve(track(dragged));
        // sampled densely: finite everywhere, even with overlong handles (the engine scales them into the segment)
        for (let i = 0; i <= 200; i++) expect(Number.isFinite(curve.evaluate((2 * i) / 200))).toBe(true);
      }), { seed: 20261217, numRuns: 50 });
    });
  });

  describe('setKeysInterpolation, setKeysHandleType', () => {
    it('set the selected keys only; free and aligned write out the handles the key had', () => {
      const project = keyed();
      const refs = [{ trackId: track(project).id, keyId: middle(project).id }];
      const linear = setKeysInterpolation(project, refs, 'linear');
      expect(track(linear).keys.map((k) => k.interpolation)).toEqual(['bezier', 'linear', 'bezier']);
      const before = trackCurve(track(project)).keys[1]!;
      const free = setKeysHandleType(project, refs, 'free');
      expect(middle(free).inHandle).toEqual([before.inHandle[0], before.inHandle[1]]);
      expect(middle(free).outHandle).toEqual([before.outHandle[0], before.outHandle[1]]);
      // the same curve: writing out the auto-clamped handles changes nothing
      for (const t of [0.3, 0.9, 1.4]) expect(trackCurve(track(free)).evaluate(t)).toBeCloseTo(trackCurve(track(project)).evaluate(t), 12);
    });
  });
});
