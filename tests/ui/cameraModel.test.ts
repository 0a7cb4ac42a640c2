import { describe, expect, it } from 'vitest';
import { cameraDemos, sampleProject, setDuration, setLookAt, type Project } from '../../src/document/index';
import { deriveCameraModel, TRIAD_COUNT } from '../../src/ui/cameraModel';
import { deriveCurveModel, deriveMotionModel } from '../../src/ui/pathModel';

function modelOf(project: Project) {
  const curve = deriveCurveModel(project.path);
  return deriveCameraModel(project.camera, project.path, curve, deriveMotionModel(curve, project.timing), project.fps);
}

describe('ui/cameraModel', () => {
  describe('deriveCameraModel', () => {
    it('samples the camera at every duration, including those where duration * i / n rounds past the end', () => {
      // 1.6 * 48 / 48 = 1.6000000000000003: the last triad used to fall outside the motion
      for (const durationSec of [0.1, 0.2, 1.6, 2.7, 3.2, 5.4, 5.9, 599.9]) {
        const model = modelOf(setDuration(sampleProject(), durationSec));
        expect(model.error, `${durationSec} s`).toBeNull();
        expect(model.axes!.positions.length).toBe(3 * (TRIAD_COUNT + 1));
        // the last triad is the camera at the end of the move
        const end = model.path!.positionAt(durationSec);
        expect(Array.from(model.axes!.positions.slice(-3))).toEqual(Array.from(end));
      }
    });

    it('says why there is no camera move when the path cannot be built, and still shows the target', () => {
      const project = setLookAt({ ...sampleProject(), path: { ...sampleProject().path, kind: 'four-point' } }, { kind: 'point', point: [1, 2, 3] });
      const model = modelOf(project);
      expect(model.path).toBeNull();
      expect(model.error).toMatch(/^No camera move until the path works: .*3n \+ 1/);
      expect(model.target).toEqual({ kind: 'point', keys: [[1, 2, 3]], line: null });
    });

    it('draws a target path through its keys, ending on the last', () => {
      const project = setLookAt(sampleProject(), { kind: 'path', path: [[0, 0, 0], [2, 1, 0], [4, 0, 3]] });
      const line = modelOf(project).target!.line!;
      expect(Array.from(line.slice(0, 3))).toEqual([0, 0, 0]);
      expect(Array.from(line.slice(-3)).map((x) => Math.round(x * 1e12) / 1e12)).toEqual([4, 0, 3]);
    });

    it('builds every demo', () => {
      for (const demo of cameraDemos()) {
        const model = modelOf({ ...sampleProject(), path: demo.path, camera: demo.camera, timing: { ...sampleProject().timing, durationSec: demo.durationSec } });
        expect(model.error, demo.id).toBeNull();
      }
    });
  });
});

describe('ui/cameraModel flips', () => {
  it('finds the frames where Frenet turns the S-curve demo over, and none in the modes that do not flip', () => {
    const demo = cameraDemos().find((d) => d.id === 's-curve')!;
    const project: Project = { ...sampleProject(), path: demo.path, camera: demo.camera, timing: { ...sampleProject().timing, durationSec: demo.durationSec } };
    const curve = deriveCurveModel(project.path), motion = deriveMotionModel(curve, project.timing);
    const frenet = deriveCameraModel(project.camera, project.path, curve, motion, 24);
    // measured 0.667, 2.792, 3.042, 3.250, 5.375 s: the inflection in the middle (at 3 s, where
    // the S crosses its axis) and the spline's end segments, which bend the other way
    expect(frenet.flipsSec.some((t) => t > 2.5 && t < 3.5)).toBe(true);
    expect(frenet.flipsSec.some((t) => t < 1)).toBe(true);
    expect(frenet.flipsSec.some((t) => t > 5)).toBe(true);
    for (const orientation of ['rotation-minimizing', 'world-up', 'incremental-up'] as const) {
      expect(deriveCameraModel({ ...project.camera, orientation }, project.path, curve, motion, 24).flipsSec, orientation).toEqual([]);
    }
  });
});
