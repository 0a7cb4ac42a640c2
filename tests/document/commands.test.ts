import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bezierControlPoints, buildCurve, buildEase, effectiveParameterization, isClosed, insertPathKey, insertTimingKey, keyTangent, movePathKey, moveRotationKeyTime, moveTimingKey,
  removePathKey, removeRotationKey, removeTimingKey, sampleProject, setPathKeyTangent, setPathKind, setPreset, setRotationKeyAt, timingKeyBounds,
  timingKeysFromPreset, validateProject, moveCameraTarget, appendCameraTargetKey, removeCameraTargetKey, setLookAt,
} from '../../src/document/index';
import { createCurve, easeSinePiecewise } from '../../src/engine/index';
import { C, keyIdAt, O, P, pathOf, planeOf, timingOf, withPath, withTiming } from './helpers';

describe('document/commands/timing', () => {
  describe('timingKeysFromPreset', () => {
    // issue 16: distance keys made from an ease must give back the same motion to the eye
    it.each([
      ['sine', {}], ['sine-piecewise', { k1: 0.2, k2: 0.8 }], ['constant-acceleration', { t1: 0.3, t2: 0.6 }], ['cubic', {}],
    ] as const)('gives back the %s ease: at rest at the ends, peak speed within 1 %%, no step in speed, keys a frame apart', (kind, params) => {
      const project = setPreset(sampleProject(), O, { kind, ...params });
      const keyed = timingKeysFromPreset(project, O, 'distanceKeys');
      expect(validateProject(keyed).ok).toBe(true);
      const keys = timingOf(keyed).distanceKeys;
      expect(keys[0]).toMatchObject({ t: 0, s: 0 });
      expect(keys[keys.length - 1]).toMatchObject({ t: 1, s: 1 });
      expect(keys.length).toBeLessThanOrEqual(16);
      // 4 s at 24 fps: a frame is 1/96 of the motion
      for (let i = 1; i < keys.length; i++) expect(keys[i]!.t - keys[i - 1]!.t).toBeGreaterThanOrEqual(1 / 96 - 1e-12);
      const ease = buildEase(timingOf(project));
      const fromKeys = buildEase({ ...timingOf(keyed), mode: 'distance-time' });
      if (!ease.ok || !fromKeys.ok) throw new Error('does not build');
      let peak = 0, peakKeys = 0, worst = 0;
      for (let i = 0; i <= 2000; i++) {
        const t = i / 2000;
        peak = Math.max(peak, ease.value.velocity(t));
        peakKeys = Math.max(peakKeys, fromKeys.value.velocity(t));
        worst = Math.max(worst, Math.abs(fromKeys.value.velocity(t) - ease.value.velocity(t)));
      }
      expect(Math.abs(fromKeys.value.velocity(0) - ease.value.velocity(0))).toBeLessThan(1e-9);
      expect(Math.abs(fromKeys.value.velocity(1) - ease.value.velocity(1))).toBeLessThan(1e-9);
      expect(Math.abs(peakKeys - peak) / peak).toBeLessThan(0.01);
      // a speed everywhere within 1 % of the peak of the ease's: under a pixel on the speed plot
      expect(worst / peak).toBeLessThan(0.01);
      // the preset and the mode are left alone
      expect(timingOf(keyed).preset).toEqual(timingOf(project).preset);
      expect(timingOf(keyed).mode).toBe(timingOf(project).mode);
    });

    it('from the sample ease, no longer speeds up 8 % or leaves the start moving, as nine equal samples did', () => {
      // the defect: nine samples (t, ease(t)) through the monotone curve rose 8 % at the peak
      const project = sampleProject();
      const samples = withTiming(project, (t) => ({
        ...t, mode: 'distance-time',
        distanceKeys: Array.from({ length: 9 }, (_, i) => ({ id: `d${i + 1}`, t: i / 8, s: i === 0 ? 0 : i === 8 ? 1 : easeSinePiecewise(0.2, 0.8)(i / 8) })),
      }));
      const before = buildEase(timingOf(samples));
      const after = buildEase({ ...timingOf(timingKeysFromPreset(project, O, 'distanceKeys')), mode: 'distance-time' });
      if (!before.ok || !after.ok) throw new Error('does not build');
      expect(before.value.velocity(0)).toBeGreaterThan(0.2);
      expect(after.value.velocity(0)).toBeLessThan(1e-9);
    });

    it('samples the ease\'s velocity into velocity keys: (pi / 2) sin(pi t) for the sine', () => {
      const keyed = timingKeysFromPreset(setPreset(sampleProject(), O, { kind: 'sine' }), O, 'velocityKeys');
      expect(validateProject(keyed).ok).toBe(true);
      timingOf(keyed).velocityKeys.forEach(({ t, v }) => expect(v).toBeCloseTo((Math.PI / 2) * Math.sin(Math.PI * t), 12));
    });
  });

  describe('moveTimingKey', () => {
    it('stops a distance key at its neighbours, so distance never goes back', () => {
      const project = sampleProject();
      // distance keys d1..d4: (0, 0) (0.3, 0.15) (0.7, 0.85) (1, 1); d2 may go from s 0 to 0.85
      const moved = moveTimingKey(project, O, 'distanceKeys', 'd2', 0.5, 2);
      expect(timingOf(moved).distanceKeys[1]).toEqual({ id: 'd2', t: 0.5, s: 0.85 });
      expect(validateProject(moved).ok).toBe(true);
      const early = moveTimingKey(project, O, 'distanceKeys', 'd2', -1, -1);
      expect(timingOf(early).distanceKeys[1]!.t).toBeGreaterThan(0);
      expect(timingOf(early).distanceKeys[1]!.s).toBe(0);
    });

    it('keeps the end keys pinned at (0, 0) and (1, 1)', () => {
      const moved = moveTimingKey(sampleProject(), O, 'distanceKeys', 'd4', 0.5, 0.2);
      expect(timingOf(moved).distanceKeys[3]).toEqual({ id: 'd4', t: 1, s: 1 });
    });

    it('never lets speed go below zero', () => {
      const moved = moveTimingKey(sampleProject(), O, 'velocityKeys', 'v2', 0.3, -5);
      expect(timingOf(moved).velocityKeys[1]).toEqual({ id: 'v2', t: 0.3, v: 0 });
      expect(timingKeyBounds(timingOf(sampleProject()), 'velocityKeys', 'v1')).toMatchObject({ tMin: 0, tMax: 0, yMin: 0 });
    });

    it('keeps a key in time when its neighbours are closer than two gaps, so the project stays valid', () => {
      const project = withTiming(sampleProject(), (t) => ({
        ...t, distanceKeys: [[0, 0], [0.5, 0.2], [0.5004, 0.3], [0.5008, 0.4], [1, 1]].map(([tt, s], i) => ({ id: `d${i + 1}`, t: tt!, s: s! })),
      }));
      const moved = moveTimingKey(project, O, 'distanceKeys', 'd3', 0.1, 0.35);
      expect(timingOf(moved).distanceKeys[2]).toEqual({ id: 'd3', t: 0.5004, s: 0.35 });
      expect(validateProject(moved).ok).toBe(true);
    });

    it('leaves the project as it was for an id that is not there', () => {
      const project = sampleProject();
      expect(moveTimingKey(project, O, 'distanceKeys', 'd99', 0.5, 0.5)).toBe(project);
      expect(moveTimingKey(project, 'no-such-object', 'distanceKeys', 'd2', 0.5, 0.5)).toBe(project);
    });
  });

  describe('insertTimingKey / removeTimingKey', () => {
    it('inserts in time order with a new id, clamped between neighbours, and removes interior keys only', () => {
      const { project, keyId } = insertTimingKey(sampleProject(), O, 'distanceKeys', 0.5, 0.95);
      expect(keyId).toBe('d5');
      expect(timingOf(project).distanceKeys.map((k) => k.id)).toEqual(['d1', 'd2', 'd5', 'd3', 'd4']);
      expect(timingOf(project).distanceKeys[2]).toEqual({ id: 'd5', t: 0.5, s: 0.85 });
      expect(removeTimingKey(project, O, 'distanceKeys', 'd1')).toBe(project);
      expect(timingOf(removeTimingKey(project, O, 'distanceKeys', 'd5')).distanceKeys).toHaveLength(4);
    });
  });

  describe('setPreset', () => {
    it('pushes k2 along when k1 passes it, like two range handles', () => {
      const project = setPreset(sampleProject(), O, { k1: 0.9 });
      expect(timingOf(project).preset).toMatchObject({ k1: 0.9, k2: 0.9 });
      expect(buildEase(timingOf(project)).ok).toBe(true);
    });
  });
});

describe('document/commands/path', () => {
  describe('setPathKind', () => {
    it('gives blended parabolas, which have no centripetal form, chordal knots, and the same curve back on return', () => {
      const project = setPathKind(sampleProject(), P, 'blended-parabolas');
      expect(effectiveParameterization(pathOf(project))).toBe('chordal');
      expect(buildCurve(pathOf(project)).ok).toBe(true);
      // there and back: the stored spacing was kept, so Catmull-Rom is centripetal again
      const back = setPathKind(project, P, 'catmull-rom');
      expect(pathOf(back)).toEqual(pathOf(sampleProject()));
    });

    it('draws a closed path open in a kind that cannot close, and closed again on return', () => {
      const closed = withPath(sampleProject(), (p) => ({ ...p, closed: true }));
      expect(isClosed(pathOf(setPathKind(closed, P, 'b-spline')))).toBe(false);
      expect(isClosed(pathOf(setPathKind(setPathKind(closed, P, 'b-spline'), P, 'kochanek-bartels')))).toBe(true);
    });
  });

  describe('insertPathKey / movePathKey / removePathKey', () => {
    it('gives a new key a new id, and moves and removes keys by id', () => {
      const { project, keyId } = insertPathKey(sampleProject(), P, 2, [9, 9, 9]);
      expect(keyId).toBe('k7');
      expect(pathOf(project).keys.map((k) => k.id)).toEqual(['k1', 'k2', 'k7', 'k3', 'k4', 'k5', 'k6']);
      const moved = movePathKey(project, P, 'k7', [1, 2, 3]);
      expect(pathOf(moved).keys[2]!.position).toEqual([1, 2, 3]);
      expect(pathOf(removePathKey(moved, P, 'k7')).keys.map((k) => k.id)).toEqual(['k1', 'k2', 'k3', 'k4', 'k5', 'k6']);
      expect(validateProject(moved).ok).toBe(true);
    });

    // the point of ids: an edit meant for one key lands on it however the keys around it changed
    it('an edit by id lands on the same key after keys are inserted and removed around it (seeded)', () => {
      fc.assert(fc.property(fc.array(fc.tuple(fc.boolean(), fc.nat(8)), { minLength: 1, maxLength: 10 }), (changes) => {
        let project = sampleProject();
        const target = keyIdAt(project, 3);
        for (const [insert, at] of changes) {
          if (insert) project = insertPathKey(project, P, at, [at, 0, 0]).project;
          else {
            const key = pathOf(project).keys[at % pathOf(project).keys.length]!;
            if (key.id !== target) project = removePathKey(project, P, key.id);
          }
        }
        const moved = movePathKey(project, P, target, [7, 7, 7]);
        const changed = pathOf(moved).keys.filter((k, i) => k !== pathOf(project).keys[i]);
        expect(changed).toEqual([{ ...pathOf(project).keys.find((k) => k.id === target)!, position: [7, 7, 7] }]);
        expect(new Set(pathOf(moved).keys.map((k) => k.id)).size).toBe(pathOf(moved).keys.length);
      }), { seed: 7, numRuns: 100 });
    });
  });
});

describe('document/evaluate/path', () => {
  describe('bezierControlPoints', () => {
    it('gives the Bezier path that equals the Hermite path on the same keys and tangents', () => {
      const hermiteProject = setPathKeyTangent(setPathKind(sampleProject(), P, 'hermite'), P, 'k3', [4, -1, 2]);
      const path = pathOf(hermiteProject);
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
      // keys 2 and 4: [-3, 2, -1.5] and [0.5, 2.5, 0.5] -> ((0.5 + 3) / 2, (2.5 - 2) / 2, (0.5 + 1.5) / 2)
      expect(keyTangent(pathOf(sampleProject()), 2)).toEqual([1.75, 0.25, 1]);
    });
  });

  describe('buildCurve', () => {
    it('reports the engine\'s typed reason when the keys do not fit the kind', () => {
      const result = buildCurve(pathOf(setPathKind(sampleProject(), P, 'four-point')));
      expect(result.ok).toBe(false);
      expect(!result.ok && result.error.field).toBe('points');
      expect(!result.ok && result.error.code).toBe('point-count');
      expect(!result.ok && result.error.details).toEqual({ rule: '3n+1', got: 6 });
    });
  });
});

describe('document/commands/rotation', () => {
  describe('setRotationKeyAt', () => {
    it('replaces the key at that time or inserts one in time order, by id', () => {
      const project = sampleProject();
      // sample keys r1..r4 at 0, 1.4, 2.7, 4 s
      const replaced = setRotationKeyAt(project, O, 1.4, [0, 0, 0, 1]);
      expect(replaced.keyId).toBe('r2');
      expect(planeOf(replaced.project).rotation.keys).toHaveLength(4);
      expect(planeOf(replaced.project).rotation.keys[1]!.q).toEqual([0, 0, 0, 1]);
      const inserted = setRotationKeyAt(project, O, 2, [0, 1, 0, 0]);
      expect(inserted.keyId).toBe('r5');
      expect(planeOf(inserted.project).rotation.keys.map((k) => [k.id, k.timeSec])).toEqual([['r1', 0], ['r2', 1.4], ['r5', 2], ['r3', 2.7], ['r4', 4]]);
      expect(validateProject(inserted.project).ok).toBe(true);
      // moved past its neighbour, a key stops just before it
      const moved = moveRotationKeyTime(project, O, 'r2', 3.5);
      expect(planeOf(moved).rotation.keys[1]!.timeSec).toBeCloseTo(2.7 - 1e-3, 12);
      expect(planeOf(removeRotationKey(project, O, 'r1')).rotation.keys.map((k) => k.id)).toEqual(['r2', 'r3', 'r4']);
    });
  });
});

describe('document/commands/camera', () => {
  describe('moveCameraTarget / appendCameraTargetKey / removeCameraTargetKey', () => {
    it('moves the look-at point or a target key by id, adds a key continuing the last step, keeps two', () => {
      const project = setLookAt(sampleProject(), C, { kind: 'path' });
      expect(project.cameras[C]!.lookAt.path.map((k) => k.id)).toEqual(['t1', 't2', 't3']);
      const moved = moveCameraTarget(project, C, 't2', [5, 5, 5]);
      expect(moved.cameras[C]!.lookAt.path[1]).toEqual({ id: 't2', position: [5, 5, 5] });
      expect(moveCameraTarget(project, C, null, [1, 2, 3]).cameras[C]!.lookAt.point).toEqual([1, 2, 3]);
      // t2 (0, 1, -4) -> t3 (4, 0, -3) continues to (8, -1, -2)
      const added = appendCameraTargetKey(project, C);
      expect(added.keyId).toBe('t4');
      expect(added.project.cameras[C]!.lookAt.path[3]).toEqual({ id: 't4', position: [8, -1, -2] });
      let shrunk = removeCameraTargetKey(project, C, 't1');
      shrunk = removeCameraTargetKey(shrunk, C, 't2');
      expect(shrunk.cameras[C]!.lookAt.path.map((k) => k.id)).toEqual(['t2', 't3']);
      expect(validateProject(added.project).ok).toBe(true);
    });
  });
});
