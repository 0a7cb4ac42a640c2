import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  evaluateProject, fieldValue, keyField, movePathKey, projectAt, pruneTracks, removeCameraTargetKey, removePathKey, sampleProject,
  setLookAt, setNumbersAt, setPathKeyTangent, trackOf, validateProject, withFieldValue, withFieldValues, type Project, type TrackTarget,
} from '../../src/document/index';
import { C, keyIdAt, P, pathOf, withPath } from './helpers';

/** Key 2's x keyed 0 -> 4 over 0..2 s as linear keys (so the value between is the straight line). */
function animatedKey(): { project: Project; target: TrackTarget } {
  const project = sampleProject();
  const target: TrackTarget = { collection: 'paths', recordId: P, field: `keys.${keyIdAt(project, 1)}.position.0` };
  let next = keyField(project, target, 0, 0).project;
  next = keyField(next, target, 2, 4).project;
  const track = trackOf(next, target)!;
  next = { ...next, tracks: { ...next.tracks, [track.id]: { ...track, keys: track.keys.map((k) => ({ ...k, interpolation: 'linear' as const })) } } };
  return { project: next, target };
}

describe('document/schema/fields', () => {
  const record = { id: 'r', bank: { scale: 2, limitDeg: 30 }, points: [1, 2, 3], keys: [{ id: 'k1', position: [0, 1, 2] }, { id: 'k2', position: [3, 4, 5] }] };

  describe('fieldValue', () => {
    it('reads a field, a field of a field, a list position and a list record by id', () => {
      expect(fieldValue(record, 'bank.scale')).toBe(2);
      expect(fieldValue(record, 'points.2')).toBe(3);
      expect(fieldValue(record, 'keys.k2.position.1')).toBe(4);
      expect(fieldValue(record, 'keys.1.position.2')).toBe(5);
    });

    it('is undefined for what is not a number there: a missing id, a list, a record, text', () => {
      expect(fieldValue(record, 'keys.k9.position.0')).toBeUndefined();
      expect(fieldValue(record, 'points')).toBeUndefined();
      expect(fieldValue(record, 'bank')).toBeUndefined();
      expect(fieldValue(record, 'id')).toBeUndefined();
      expect(fieldValue(record, 'bank.0')).toBeUndefined();
      expect(fieldValue(record, 'toString')).toBeUndefined();
    });
  });

  describe('withFieldValues', () => {
    it('copies each record and list along the paths once, shares the rest, and leaves the source as it was', () => {
      const next = withFieldValues(record, [['keys.k2.position.0', 9], ['keys.k2.position.2', 8], ['bank.scale', 1]]);
      expect(next.keys[1]!.position).toEqual([9, 4, 8]);
      expect(next.bank).toEqual({ scale: 1, limitDeg: 30 });
      expect(next.keys[0]).toBe(record.keys[0]);
      expect(next.points).toBe(record.points);
      expect(record.keys[1]!.position).toEqual([3, 4, 5]);
      expect(record.bank.scale).toBe(2);
    });

    it('gives the same record back when nothing changes or the path names no number', () => {
      expect(withFieldValues(record, [['bank.scale', 2], ['keys.k9.position.0', 1]])).toBe(record);
      expect(withFieldValue(record, 'keys', 1)).toBe(record);
    });

    it('sets what fieldValue then reads, for any seeded set of changes (the last of two to one number wins)', () => {
      const fields = ['bank.scale', 'bank.limitDeg', 'points.0', 'points.2', 'keys.k1.position.0', 'keys.k2.position.1', 'keys.0.position.2'];
      fc.assert(fc.property(fc.array(fc.tuple(fc.constantFrom(...fields), fc.double({ min: -10, max: 10, noNaN: true })), { maxLength: 8 }), (changes) => {
        const next = withFieldValues(record, changes);
        const last = new Map(changes);
        for (const [field, value] of last) expect(fieldValue(next, field)).toBe(value);
        for (const field of fields) if (!last.has(field)) expect(fieldValue(next, field)).toBe(fieldValue(record, field));
      }), { seed: 11, numRuns: 200 });
    });
  });
});

describe('document/evaluate/projectAt', () => {
  describe('projectAt', () => {
    it('is the project itself where no path or camera is animated', () => {
      const project = sampleProject();
      expect(projectAt(project, 1.3)).toBe(project);
    });

    it('sets an animated number to its track then and shares every other record', () => {
      const { project, target } = animatedKey();
      const at = projectAt(project, 0.5);
      // linear from 0 at 0 s to 4 at 2 s: 1 at 0.5 s
      expect(fieldValue(at.paths[P]!, target.field)).toBeCloseTo(1, 12);
      expect(at.cameras).toBe(project.cameras);
      expect(at.objects).toBe(project.objects);
      expect(at.paths[P]!.keys[0]).toBe(project.paths[P]!.keys[0]);
      expect(validateProject(at).ok).toBe(true);
    });

    it('moves the plane as a path built by hand with that key there does (sampleAt reads the project at its time)', () => {
      const { project } = animatedKey();
      for (const timeSec of [0.25, 1, 1.75]) {
        // the reference: the same path with key 2's x typed in, no track
        const byHand = withPath(sampleProject(), (path) => ({ ...path, keys: path.keys.map((k, i) => (i === 1 ? { ...k, position: [2 * timeSec, k.position[1], k.position[2]] } : k)) }));
        const expected = evaluateProject(byHand).sampleAt(timeSec).objects;
        const got = evaluateProject(project).sampleAt(timeSec).objects;
        for (const id of Object.keys(expected)) {
          expected[id]!.position!.forEach((x, d) => expect(got[id]!.position![d]).toBeCloseTo(x, 10));
        }
      }
    });

    it('animates a camera number as its panel shows it', () => {
      let project = sampleProject();
      const fov: TrackTarget = { collection: 'cameras', recordId: C, field: 'fovDeg' };
      project = keyField(keyField(project, fov, 0, 30).project, fov, 4, 90).project;
      expect(projectAt(project, 0).cameras[C]!.fovDeg).toBe(30);
      expect(projectAt(project, 4).cameras[C]!.fovDeg).toBe(90);
      // auto-clamped keys: flat at both, so the middle is the mean by symmetry
      expect(projectAt(project, 2).cameras[C]!.fovDeg).toBeCloseTo(60, 10);
    });
  });
});

describe('document/commands/track', () => {
  describe('setNumbersAt', () => {
    it('keys an animated number at the time, sets the others, and adds no key to an animated number left as it is', () => {
      const { project, target } = animatedKey();
      const keyId = keyIdAt(project, 1);
      const at = projectAt(project, 1);
      const [x, y, z] = at.paths[P]!.keys[1]!.position;
      // a drag in the front view moves x and y; z is kept
      const moved = movePathKey(project, P, keyId, [x + 1, y + 2, z], 1);
      expect(trackOf(moved, target)!.keys.map((k) => [k.timeSec, k.value])).toEqual([[0, 0], [1, x + 1], [2, 4]]);
      expect(pathOf(moved).keys[1]!.position).toEqual([pathOf(project).keys[1]!.position[0], y + 2, z]);
      const unchanged = setNumbersAt(project, 'paths', P, [[target.field, x]], 1);
      expect(unchanged).toBe(project);
    });
  });

  describe('pruneTracks', () => {
    it('drops the tracks of a removed path key, so the project stays valid', () => {
      const { project } = animatedKey();
      const removed = removePathKey(project, P, keyIdAt(project, 1));
      expect(Object.keys(removed.tracks)).toHaveLength(0);
      expect(validateProject(removed).ok).toBe(true);
      expect(pruneTracks(project)).toBe(project);
    });

    it('drops the tracks of a tangent made automatic again and of a removed target key', () => {
      let project = sampleProject();
      const keyId = keyIdAt(project, 1);
      project = setPathKeyTangent(project, P, keyId, [1, 0, 0]);
      project = keyField(project, { collection: 'paths', recordId: P, field: `keys.${keyId}.tangent.0` }, 0, 1).project;
      expect(Object.keys(setPathKeyTangent(project, P, keyId, null).tracks)).toHaveLength(0);
      project = setLookAt(project, C, { kind: 'path' });
      const [, , third] = project.cameras[C]!.lookAt.path;
      if (!third) throw new Error('the sample target path has three keys');
      project = keyField(project, { collection: 'cameras', recordId: C, field: `lookAt.path.${third.id}.position.1` }, 0, 2).project;
      const removed = removeCameraTargetKey(project, C, third.id);
      expect(Object.keys(removed.tracks).filter((id) => removed.tracks[id]!.target.collection === 'cameras')).toHaveLength(0);
      expect(validateProject(removed).ok).toBe(true);
    });
  });
});

describe('document/schema/track', () => {
  it('refuses a track whose field names no number of its record, naming the field', () => {
    const { project } = animatedKey();
    const [id] = Object.keys(project.tracks);
    const broken = { ...project, tracks: { [id!]: { ...project.tracks[id!]!, target: { ...project.tracks[id!]!.target, field: 'keys.k99.position.0' } } } };
    const checked = validateProject(broken);
    expect(checked.ok).toBe(false);
    if (!checked.ok) expect(checked.error).toMatch(/tracks.*field.*names no number of paths.*keys\.k99\.position\.0/);
  });
});
