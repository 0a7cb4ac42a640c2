import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  evaluateProject, movePathKey, parseProject, sampleProject, serializeProject, setDuration, setLookAt, setName, setPathKind, setRotationMethod,
  TRIAD_COUNT, type Project,
} from '../../../src/document/index';
import { createCurve, createPathMotion, easeSinePiecewise } from '../../../src/engine/index';
import { C, O, P, pathOf } from '../helpers';

describe('document/evaluate/project', () => {
  describe('evaluateProject', () => {
    it('puts the plane where the engine puts it, built by hand from the same keys and ease', () => {
      const project = sampleProject();
      const curve = createCurve({ kind: 'catmull-rom', points: pathOf(project).keys.map((k) => k.position), parameterization: 'centripetal' });
      const motion = createPathMotion(curve, easeSinePiecewise(0.2, 0.8), { durationSec: 4 });
      const evaluated = evaluateProject(project);
      for (const t of [0, 0.7, 1.9, 3.3, 4]) {
        const sample = evaluated.sampleAt(t).objects[O]!;
        const expected = motion.positionAt(t);
        sample.position!.forEach((x, d) => expect(x).toBeCloseTo(expected[d]!, 9));
        // orientation keys: unit quaternions
        expect(Math.hypot(...sample.orientation!)).toBeCloseTo(1, 12);
      }
      expect(evaluated.sampleAt(1).cameras[C]!.pose).toHaveLength(16);
    });

    it('clamps times outside the scene to its ends', () => {
      const evaluated = evaluateProject(sampleProject());
      expect(evaluated.sampleAt(-1)).toEqual(evaluated.sampleAt(0));
      expect(evaluated.sampleAt(99)).toEqual(evaluated.sampleAt(4));
    });

    it('evaluates a project file read in Node, as a library user would', () => {
      const text = readFileSync(resolve(__dirname, '../../../public/samples/sample-flight.inbetween.json'), 'utf8');
      const result = parseProject(text);
      expect(result.ok).toBe(true);
      if (!result.ok) return;
      expect(evaluateProject(result.project).sampleAt(2)).toEqual(evaluateProject(sampleProject()).sampleAt(2));
    });

    it('recomputes only what an edit touched', () => {
      const project = sampleProject();
      const a = evaluateProject(project);
      expect(evaluateProject(project)).toBe(a);
      // a rename touches no record: every derived object is the same
      const renamed = evaluateProject(setName(project, 'Other'));
      expect(renamed.paths[P]).toBe(a.paths[P]);
      expect(renamed.objects[O]).toBe(a.objects[O]);
      expect(renamed.cameras[C]).toBe(a.cameras[C]);
      // an orientation method keeps the path and its measuring
      const turned = evaluateProject(setRotationMethod(project, O, 'slerp'));
      expect(turned.paths[P]).toBe(a.paths[P]);
      expect(turned.objects[O]!.motion).toBe(a.objects[O]!.motion);
      expect(turned.objects[O]!.rotation).not.toBe(a.objects[O]!.rotation);
      // a moved key rebuilds the path and what rides it
      const moved = evaluateProject(movePathKey(project, P, 'k2', [0, 0, 0]));
      expect(moved.paths[P]).not.toBe(a.paths[P]);
      expect(moved.cameras[C]).not.toBe(a.cameras[C]);
    });

    it('is plain data after serialization: the same file gives the same samples', () => {
      const project = sampleProject();
      const copy = JSON.parse(serializeProject(project)) as Project;
      expect(evaluateProject(copy).sampleAt(1.25)).toEqual(evaluateProject(project).sampleAt(1.25));
    });
  });
});

describe('document/evaluate/camera', () => {
  describe('evaluateCamera', () => {
    it('samples the camera at every duration, including those where duration * i / n rounds past the end', () => {
      // 1.6 * 48 / 48 = 1.6000000000000003: the last triad used to fall outside the motion
      for (const durationSec of [0.1, 0.2, 1.6, 2.7, 3.2, 5.4, 5.9, 599.9]) {
        const camera = evaluateProject(setDuration(sampleProject(), durationSec)).cameras[C]!;
        expect(camera.problem, `${durationSec} s`).toBeNull();
        const axes = camera.axes()!;
        expect(axes.positions.length).toBe(3 * (TRIAD_COUNT + 1));
        // the last triad is the camera at the end of the move
        expect(Array.from(axes.positions.slice(-3))).toEqual(Array.from(camera.path!.positionAt(durationSec)));
      }
    });

    it('says the path is why there is no camera move, with the path\'s typed reason, and still shows the target', () => {
      const project = setLookAt(setPathKind(sampleProject(), P, 'four-point'), C, { kind: 'point', point: [1, 2, 3] });
      const camera = evaluateProject(project).cameras[C]!;
      expect(camera.path).toBeNull();
      expect(camera.problem).toMatchObject({ kind: 'rides' });
      expect(camera.problem?.error?.code).toBe('point-count');
      expect(camera.target).toEqual({ kind: 'point', keys: [{ id: null, position: [1, 2, 3] }], line: null });
      expect(camera.flipsSec()).toEqual([]);
    });

    it('finds no flip on the sample, and reads its readouts only when asked', () => {
      const camera = evaluateProject(sampleProject()).cameras[C]!;
      expect(camera.flipsSec()).toEqual([]);
      expect(camera.flipsSec()).toBe(camera.flipsSec());
    });
  });
});
