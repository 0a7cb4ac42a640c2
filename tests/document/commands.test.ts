import { describe, expect, it } from 'vitest';
import {
  buildCurve, buildEase, insertTimingKey, keyTangent, moveTimingKey, removeTimingKey, sampleProject, setPathKind,
  setPreset, timingKeyBounds, timingKeysFromPreset, validateProject, bezierControlPoints, setKeyTangent,
} from '../../src/document/index';
import { createCurve, easeSine } from '../../src/engine/index';

describe('document/commands', () => {
  describe('timingKeysFromPreset', () => {
    it('samples the ease into distance keys whose curve stays close to it', () => {
      const project = setPreset(sampleProject(), { kind: 'sine' });
      const keyed = timingKeysFromPreset(project, 'distanceKeys');
      expect(validateProject(keyed).ok).toBe(true);
      // (t, (1 - cos(pi t)) / 2) at t = i / 8, ends exact
      expect(keyed.timing.distanceKeys).toHaveLength(9);
      expect(keyed.timing.distanceKeys[0]).toEqual([0, 0]);
      expect(keyed.timing.distanceKeys[8]).toEqual([1, 1]);
      expect(keyed.timing.distanceKeys[4]![1]).toBeCloseTo(0.5, 15);
      expect(keyed.timing.distanceKeys[2]![1]).toBeCloseTo((1 - Math.cos(Math.PI / 4)) / 2, 15);
      // the monotone curve through nine samples of the sine ease is within 1% of it
      const built = buildEase({ ...keyed.timing, mode: 'distance-time' });
      expect(built.ok).toBe(true);
      const sine = easeSine();
      for (let i = 0; i <= 100; i++) expect(Math.abs(built.ok ? built.value(i / 100) - sine(i / 100) : 1)).toBeLessThan(0.01);
      // the preset and the mode are left alone
      expect(keyed.timing.preset).toEqual(project.timing.preset);
      expect(keyed.timing.mode).toBe(project.timing.mode);
    });

    it('samples the ease\'s velocity into velocity keys: (pi / 2) sin(pi t) for the sine', () => {
      const keyed = timingKeysFromPreset(setPreset(sampleProject(), { kind: 'sine' }), 'velocityKeys');
      expect(validateProject(keyed).ok).toBe(true);
      keyed.timing.velocityKeys.forEach(([t, v]) => expect(v).toBeCloseTo((Math.PI / 2) * Math.sin(Math.PI * t), 12));
    });
  });

  describe('moveTimingKey', () => {
    it('stops a distance key at its neighbours, so distance never goes back', () => {
      const project = sampleProject();
      // distanceKeys: [0,0] [0.3,0.15] [0.7,0.85] [1,1]; key 1 may go from s 0 to 0.85
      const moved = moveTimingKey(project, 'distanceKeys', 1, 0.5, 2);
      expect(moved.timing.distanceKeys[1]).toEqual([0.5, 0.85]);
      expect(validateProject(moved).ok).toBe(true);
      const early = moveTimingKey(project, 'distanceKeys', 1, -1, -1);
      expect(early.timing.distanceKeys[1]![0]).toBeGreaterThan(0);
      expect(early.timing.distanceKeys[1]![1]).toBe(0);
    });

    it('keeps the end keys pinned at (0, 0) and (1, 1)', () => {
      const moved = moveTimingKey(sampleProject(), 'distanceKeys', 3, 0.5, 0.2);
      expect(moved.timing.distanceKeys[3]).toEqual([1, 1]);
    });

    it('never lets speed go below zero', () => {
      const moved = moveTimingKey(sampleProject(), 'velocityKeys', 1, 0.3, -5);
      expect(moved.timing.velocityKeys[1]).toEqual([0.3, 0]);
      expect(timingKeyBounds(sampleProject().timing, 'velocityKeys', 0)).toMatchObject({ tMin: 0, tMax: 0, yMin: 0 });
    });
  });

  describe('insertTimingKey / removeTimingKey', () => {
    it('inserts in time order, clamped between neighbours, and removes interior keys only', () => {
      const { project, index } = insertTimingKey(sampleProject(), 'distanceKeys', 0.5, 0.95);
      expect(index).toBe(2);
      expect(project.timing.distanceKeys[2]).toEqual([0.5, 0.85]);
      expect(removeTimingKey(project, 'distanceKeys', 0)).toBe(project);
      expect(removeTimingKey(project, 'distanceKeys', 2).timing.distanceKeys).toHaveLength(4);
    });
  });

  describe('setPreset', () => {
    it('pushes k2 along when k1 passes it, like two range handles', () => {
      const project = setPreset(sampleProject(), { k1: 0.9 });
      expect(project.timing.preset).toMatchObject({ k1: 0.9, k2: 0.9 });
      expect(buildEase(project.timing).ok).toBe(true);
    });
  });

  describe('setPathKind', () => {
    it('moves a centripetal path to chordal knots for blended parabolas, which have no centripetal form', () => {
      const project = setPathKind(sampleProject(), 'blended-parabolas');
      expect(project.path.parameterization).toBe('chordal');
      expect(buildCurve(project.path).ok).toBe(true);
    });
  });
});

describe('document/derive', () => {
  describe('bezierControlPoints', () => {
    it('gives the Bezier path that equals the Hermite path on the same keys and tangents', () => {
      const path = setKeyTangent(setPathKind(sampleProject(), 'hermite'), 2, [4, -1, 2]).path;
      const hermite = buildCurve(path);
      const bezier = createCurve({ kind: 'bezier', points: bezierControlPoints(path) });
      expect(hermite.ok).toBe(true);
      for (let i = 0; i <= 50; i++) {
        const a = hermite.ok ? hermite.value.point(i / 50) : null;
        const b = bezier.point(i / 50);
        for (let d = 0; d < 3; d++) expect(b[d]).toBeCloseTo(a![d]!, 12);
      }
    });
  });

  describe('keyTangent', () => {
    it('is (P_{i+1} - P_{i-1}) / 2 when automatic', () => {
      const path = sampleProject().path;
      // keys 1 and 3: [-3, 2, -1.5] and [0.5, 2.5, 0.5] -> ((0.5 + 3) / 2, (2.5 - 2) / 2, (0.5 + 1.5) / 2)
      expect(keyTangent(path, 2)).toEqual([1.75, 0.25, 1]);
    });
  });

  describe('buildCurve', () => {
    it('reports the engine\'s reason when the keys do not fit the kind', () => {
      const result = buildCurve(setPathKind(sampleProject(), 'four-point').path);
      expect(result.ok).toBe(false);
      expect(!result.ok && result.error.field).toBe('points');
    });
  });
});

describe('document/commands (tight keys)', () => {
  describe('moveTimingKey', () => {
    it('keeps a key in time when its neighbours are closer than two gaps, so the project stays valid', () => {
      const project = sampleProject();
      project.timing.distanceKeys = [[0, 0], [0.5, 0.2], [0.5004, 0.3], [0.5008, 0.4], [1, 1]];
      const moved = moveTimingKey(project, 'distanceKeys', 2, 0.1, 0.35);
      expect(moved.timing.distanceKeys[2]).toEqual([0.5004, 0.35]);
      expect(validateProject(moved).ok).toBe(true);
    });
  });
});

describe('document/commands (rotation)', () => {
  describe('setRotationKeyAt', () => {
    it('replaces the key at that time or inserts one in time order', async () => {
      const { setRotationKeyAt, removeRotationKey, moveRotationKeyTime } = await import('../../src/document/index');
      const project = sampleProject();
      // sample keys at 0, 1.4, 2.7, 4 s
      const replaced = setRotationKeyAt(project, 1.4, [0, 0, 0, 1]);
      expect(replaced.index).toBe(1);
      expect(replaced.project.rotation.keys).toHaveLength(4);
      expect(replaced.project.rotation.keys[1]!.q).toEqual([0, 0, 0, 1]);
      const inserted = setRotationKeyAt(project, 2, [0, 1, 0, 0]);
      expect(inserted.index).toBe(2);
      expect(inserted.project.rotation.keys.map((k) => k.timeSec)).toEqual([0, 1.4, 2, 2.7, 4]);
      expect(validateProject(inserted.project).ok).toBe(true);
      // moved past its neighbour, a key stops just before it
      const moved = moveRotationKeyTime(project, 1, 3.5);
      expect(moved.rotation.keys[1]!.timeSec).toBeCloseTo(2.7 - 1e-3, 12);
      expect(removeRotationKey(project, 0).rotation.keys).toHaveLength(3);
    });
  });
});
