import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  copyKeys, deleteKeys, ffdSampleProject, keyField, meshProject, addDeformer, defaultDeformer, baseMesh, boundsOf, pasteKeys, scaleKeys, shiftKeys,
  eggSplatProject, laneOf, lanesOf, rotationLaneId, sampleProject, shapeLaneId, validateProject, type LaneKeyRef, type Project,
} from '../../src/document/index';
import { O } from './helpers';

const FPS = 24;
const TUBE = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };

/** A taper (f1) whose scaleMax is keyed at 0, 1 and 2 s, and whose zMax at 1 s. */
function keyed(): Project {
  let project = addDeformer(meshProject('t', TUBE), 'm1', defaultDeformer('taper', boundsOf(baseMesh(TUBE).positions))).project;
  for (const [t, v] of [[0, 1], [1, 0.5], [2, 0.8]] as const) project = keyField(project, { collection: 'deformers', recordId: 'f1', field: 'scaleMax' }, t, v).project;
  return keyField(project, { collection: 'deformers', recordId: 'f1', field: 'zMax' }, 1, 3.5).project;
}
const trackOfField = (project: Project, field: string) => Object.values(project.tracks).find((t) => t.target.field === field)!;
const refsAt = (project: Project, field: string, times: number[]): LaneKeyRef[] => {
  const track = trackOfField(project, field);
  return track.keys.filter((k) => times.includes(k.timeSec)).map((k) => ({ laneId: track.id, keyId: k.id }));
};
const times = (project: Project, field: string) => trackOfField(project, field).keys.map((k) => k.timeSec);

describe('document/dopesheet', () => {
  describe('shiftKeys', () => {
    it('moves the selected keys by whole frames, keeping the others', () => {
      const project = keyed();
      // 0.3 s is 7.2 frames: snapped to 7 frames = 0.291666 s
      const moved = shiftKeys(project, [...refsAt(project, 'scaleMax', [1]), ...refsAt(project, 'zMax', [1])], 0.3, FPS);
      expect(times(moved, 'scaleMax')).toEqual([0, 1 + 7 / 24, 2]);
      expect(times(moved, 'zMax')).toEqual([1 + 7 / 24]);
      expect(validateProject(moved).ok).toBe(true);
    });

    it('lets a key pass another of its track (time order kept) but never land on it, and never before 0', () => {
      const project = keyed();
      const past = shiftKeys(project, refsAt(project, 'scaleMax', [0]), 1.5, FPS);
      expect(times(past, 'scaleMax')).toEqual([1, 1.5, 2]);
      expect(trackOfField(past, 'scaleMax').keys.map((k) => k.value)).toEqual([0.5, 1, 0.8]);
      expect(shiftKeys(project, refsAt(project, 'scaleMax', [0]), 1, FPS)).toBe(project);
      expect(times(shiftKeys(project, refsAt(project, 'zMax', [1]), -5, FPS), 'zMax')).toEqual([0]);
    });

    it('keeps every track valid for any seeded moves of any selection', () => {
      fc.assert(fc.property(fc.subarray([0, 1, 2]), fc.double({ min: -3, max: 3, noNaN: true }), (picked, delta) => {
        const project = keyed();
        const moved = shiftKeys(project, refsAt(project, 'scaleMax', picked), delta, FPS);
        expect(validateProject(moved).ok).toBe(true);
        // every moved key on a frame
        for (const t of times(moved, 'scaleMax')) expect(Math.abs(t * FPS - Math.round(t * FPS))).toBeLessThan(1e-9);
      }), { seed: 20261217, numRuns: 60 });
    });
  });

  describe('scaleKeys', () => {
    it('scales about the playhead: twice as far from 1 s', () => {
      const project = keyed();
      // about 1 s by 2: t' = 1 + 2 (t - 1); 0 -> -1, held at 0 (never before the start); 1 stays; 2 -> 3
      const scaled = scaleKeys(project, refsAt(project, 'scaleMax', [0, 1, 2]), 2, 1, FPS);
      expect(times(scaled, 'scaleMax')).toEqual([0, 1, 3]);
      // by 0.5 about 0: 0, 0.5, 1
      expect(times(scaleKeys(project, refsAt(project, 'scaleMax', [0, 1, 2]), 0.5, 0, FPS), 'scaleMax')).toEqual([0, 0.5, 1]);
      expect(scaleKeys(project, refsAt(project, 'scaleMax', [1]), 0, 0, FPS)).toBe(project);
      expect(scaleKeys(project, refsAt(project, 'scaleMax', [1]), Number.NaN, 0, FPS)).toBe(project);
    });
  });

  describe('deleteKeys, copyKeys, pasteKeys', () => {
    it('deletes keys (a track left without keys stops animating, its value kept), and pastes copies at the playhead', () => {
      const project = keyed();
      const gone = deleteKeys(project, refsAt(project, 'zMax', [1]));
      expect(Object.values(gone.tracks).some((t) => t.target.field === 'zMax')).toBe(false);
      const d = gone.deformers.f1!;
      expect(d.kind === 'taper' && d.zMax).toBe(3.5);
      const copied = copyKeys(project, refsAt(project, 'scaleMax', [1, 2]));
      expect(copied.map((c) => c.offsetSec)).toEqual([0, 1]);
      const pasted = pasteKeys(project, copied, 2.5, FPS);
      expect(times(pasted.project, 'scaleMax')).toEqual([0, 1, 2, 2.5, 3.5]);
      expect(trackOfField(pasted.project, 'scaleMax').keys.map((k) => k.value)).toEqual([1, 0.5, 0.8, 0.5, 0.8]);
      expect(pasted.refs).toHaveLength(2);
      // pasting onto a key's frame replaces it
      const over = pasteKeys(project, copied.slice(0, 1), 2, FPS);
      expect(trackOfField(over.project, 'scaleMax').keys.map((k) => k.value)).toEqual([1, 0.5, 0.5]);
      expect(validateProject(over.project).ok).toBe(true);
    });

    it('moves every key of the FFD sample\'s lattice at 2 s to 2.5 s and keeps the project valid', () => {
      const project = ffdSampleProject();
      const refs = Object.values(project.tracks).flatMap((t) => t.keys.filter((k) => k.timeSec === 2).map((k) => ({ laneId: t.id, keyId: k.id })));
      expect(refs).toHaveLength(64);
      const moved = shiftKeys(project, refs, 0.5, FPS);
      expect(Object.values(moved.tracks).every((t) => t.keys[1]!.timeSec === 2.5)).toBe(true);
      expect(validateProject(moved).ok).toBe(true);
    });
  });

  describe('lanes of orientation keys and shape outlines', () => {
    it('moves, scales, copies, pastes and deletes an object\'s orientation keys as a track\'s, keeping each key\'s quaternion', () => {
      const project = sampleProject();
      const lane = laneOf(project, rotationLaneId(O))!;
      expect(lane.keys.map((k) => k.timeSec)).toEqual([0, 1.4, 2.7, 4]);
      const [first, second] = project.objects[O]!.rotation.keys;
      const refs = [{ laneId: lane.id, keyId: second!.id }];
      // 1.4 s + 0.5 s = 45.6 frames at 24 fps, snapped to frame 46
      const moved = shiftKeys(project, refs, 0.5, FPS);
      expect(moved.objects[O]!.rotation.keys.map((k) => k.timeSec)).toEqual([0, 46 / 24, 2.7, 4]);
      expect(moved.objects[O]!.rotation.keys[1]!.q).toEqual(second!.q);
      expect(validateProject(moved).ok).toBe(true);
      // scaled by 2 about 1 s: 1.8 s, frame 43.2 snapped to 43
      expect(scaleKeys(project, refs, 2, 1, FPS).objects[O]!.rotation.keys[1]!.timeSec).toBe(43 / 24);
      const pasted = pasteKeys(project, copyKeys(project, [{ laneId: lane.id, keyId: first!.id }]), 2, FPS);
      expect(pasted.project.objects[O]!.rotation.keys.map((k) => [k.timeSec, k.q])).toContainEqual([2, first!.q]);
      expect(validateProject(pasted.project).ok).toBe(true);
      expect(deleteKeys(project, refs).objects[O]!.rotation.keys).toHaveLength(3);
    });

    it('moves a shape\'s key outline in time with its points, and the egg still splats in order', () => {
      const project = eggSplatProject();
      const [shapeId] = Object.keys(project.shapes);
      const lane = laneOf(project, shapeLaneId(shapeId!))!;
      const last = lane.keys[lane.keys.length - 1]!;
      const moved = shiftKeys(project, [{ laneId: lane.id, keyId: last.id }], 1, FPS);
      const keys = moved.shapes[shapeId!]!.keys;
      expect(keys[keys.length - 1]!.timeSec).toBe(Math.round((last.timeSec + 1) * FPS) / FPS);
      expect(keys[keys.length - 1]!.points).toBe(project.shapes[shapeId!]!.keys[keys.length - 1]!.points);
      expect(validateProject(moved).ok).toBe(true);
      expect(lanesOf(project).map((l) => l.id)).toContain(lane.id);
    });

    it('names nothing for an object without orientation keys or a lane of a removed record', () => {
      expect(laneOf(ffdSampleProject(), rotationLaneId('nothing'))).toBeNull();
      expect(laneOf(sampleProject(), 'shape/nothing')).toBeNull();
    });
  });
});
