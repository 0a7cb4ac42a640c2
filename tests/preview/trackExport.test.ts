import { describe, expect, it } from 'vitest';
import { ffdSampleProject, keyField, sampleProject, trackCurve, type Project, type TrackTarget } from '../../src/document/index';
import { bindingName, clipJson, playedValues, tracksClip } from '../../src/preview/trackExport';

/** The sample flight with key 2's x and the camera's FOV keyed, and the FFD sample's lattice tracks beside them. */
function mixed(): Project {
  let project = sampleProject();
  const path = Object.values(project.paths)[0]!, camera = Object.values(project.cameras)[0]!;
  const x: TrackTarget = { collection: 'paths', recordId: path.id, field: `keys.${path.keys[1]!.id}.position.0` };
  const fov: TrackTarget = { collection: 'cameras', recordId: camera.id, field: 'fovDeg' };
  for (const [t, v] of [[0, -3], [1, 0], [3, 2]] as const) project = keyField(project, x, t, v).project;
  for (const [t, v] of [[0, 40], [4, 70]] as const) project = keyField(project, fov, t, v).project;
  const ffd = ffdSampleProject();
  return { ...project, meshes: ffd.meshes, deformers: ffd.deformers, tracks: { ...project.tracks, ...Object.fromEntries(Object.entries(ffd.tracks).map(([id, t]) => [`z${id}`, { ...t, id: `z${id}` }])) } };
}

describe('preview/trackExport', () => {
  describe('bindingName', () => {
    it('names each number on its record\'s stand-in: a field, a list\'s number, a number deep in the record', () => {
      const project = mixed();
      const names = Object.values(project.tracks).map(bindingName);
      expect(names.some((n) => /^cameras_[a-z0-9]+\.fovDeg$/.test(n))).toBe(true);
      expect(names.some((n) => /^paths_[a-z0-9]+\.keys_k\d+_position_0$/.test(n))).toBe(true);
      expect(names.some((n) => /^deformers_f\d+\.points\[\d+\]$/.test(n))).toBe(true);
    });
  });

  describe('tracksClip', () => {
    it('plays back in three.js\'s AnimationMixer as the engine evaluates every track (Bezier segments sampled on every frame)', () => {
      const project = mixed();
      const text = clipJson(tracksClip(project, 'mixed'));
      for (const timeSec of [0, 0.5, 1, 2.2, 3.9]) {
        const played = playedValues(text, project, timeSec);
        for (const track of Object.values(project.tracks)) {
          const curve = trackCurve(track);
          const engine = curve.evaluate(Math.min(curve.endTime, Math.max(curve.startTime, timeSec)));
          // linear between frames of a cubic: within a 1/24 s step's sagitta |v''| dt^2 / 8, about 0.0024 for
          // the FOV's 30 degrees over 4 s (v'' <= 11 deg/s^2); a number bound to the wrong place is off by far more
          expect(Math.abs(played.get(track.id)! - engine), `${bindingName(track)} at ${timeSec} s`).toBeLessThan(0.01);
        }
      }
    });
  });
});
