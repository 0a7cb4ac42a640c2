import { describe, expect, it } from 'vitest';
import { evaluateProject, sampleProject, setDuration, setPathKeyTime, setTimingMode, validateProject, type Project } from '../../../src/document/index';
import { O, P, pathOf } from '../helpers';

/** The sample with keys k3 and k5 pinned to frames 40 and 70 (24 fps), timed by key times. */
function pinned(): Project {
  let project = setTimingMode(sampleProject(), O, 'key-times');
  project = setPathKeyTime(project, P, 'k3', 40 / 24);
  return setPathKeyTime(project, P, 'k5', 70 / 24);
}

describe('document/evaluate/timing', () => {
  describe('keyTimesEase (key-times mode)', () => {
    it('puts the object on each timed key at its time: "be at key 3 on frame 40"', () => {
      const project = pinned();
      expect(validateProject(project).ok).toBe(true);
      const evaluated = evaluateProject(project);
      const plane = evaluated.objects[O]!;
      expect(plane.motion.easeError).toBeNull();
      for (const [id, frame] of [['k3', 40], ['k5', 70]] as const) {
        const key = pathOf(project).keys.find((k) => k.id === id)!;
        // Catmull-Rom passes its keys: the position at the key's time is the key
        plane.positionAt(frame / 24)!.forEach((x, d) => expect(x).toBeCloseTo(key.position[d]!, 9));
      }
      // the start and the end are the path's ends, at 0 and at the duration
      plane.positionAt(0)!.forEach((x, d) => expect(x).toBeCloseTo(pathOf(project).keys[0]!.position[d]!, 12));
      plane.positionAt(4)!.forEach((x, d) => expect(x).toBeCloseTo(pathOf(project).keys[5]!.position[d]!, 9));
    });

    it('never runs backwards along the path, whatever the times', () => {
      const evaluated = evaluateProject(pinned());
      const motion = evaluated.objects[O]!.motion.motion!;
      let last = -1;
      for (let i = 0; i <= 400; i++) {
        const s = motion.distanceAt((4 * i) / 400);
        expect(s).toBeGreaterThanOrEqual(last - 1e-12);
        last = s;
      }
    });

    it('refuses a key timed after the end, and one timed at the start that is not the first, in words', () => {
      // timed at 3 s, then the scene shortened to 2 s (a time past the end cannot be typed)
      const late = setDuration(setPathKeyTime(setTimingMode(sampleProject(), O, 'key-times'), P, 'k3', 3), 2);
      const error = evaluateProject(late).objects[O]!.motion.easeError!;
      expect(error.field).toBe('keys[2].timeSec');
      expect(error.code).toBe('out-of-range');
      expect(error.message).toMatch(/key 3 is timed at 3 s, after the end \(2 s\)/);
      expect(pathOf(setPathKeyTime(sampleProject(), P, 'k3', 9)).keys[2]!.timeSec).toBe(4);
      const early = setPathKeyTime(setTimingMode(sampleProject(), O, 'key-times'), P, 'k3', 0);
      expect(evaluateProject(early).objects[O]!.motion.easeError!.message).toMatch(/motion starts at key 1/);
    });
  });
});

describe('document/commands/path', () => {
  describe('setPathKeyTime', () => {
    it('keeps timed keys in path order, a gap apart, and clears a time with null', () => {
      const project = pinned();
      // k4 lies between k3 (40/24 s) and k5 (70/24 s): asked for 5 s it stops a gap before k5
      const k4 = setPathKeyTime(project, P, 'k4', 5, 1 / 24);
      expect(pathOf(k4).keys[3]!.timeSec).toBeCloseTo(69 / 24, 12);
      expect(validateProject(k4).ok).toBe(true);
      expect(pathOf(setPathKeyTime(project, P, 'k3', null)).keys[2]!.timeSec).toBeNull();
      // an out-of-order file is refused by the schema
      const bad = { ...project, paths: { [P]: { ...pathOf(project), keys: pathOf(project).keys.map((k) => (k.id === 'k5' ? { ...k, timeSec: 0.5 } : k)) } } };
      expect(validateProject(bad)).toMatchObject({ ok: false, field: `paths.${P}.keys[4].timeSec` });
    });
  });
});

describe('document/evaluate/rotation', () => {
  describe('buildRotation with Euler channels', () => {
    it('spins once from 0 to 360 degrees typed on y, and twice to 720, where the quaternion methods do not turn', async () => {
      const { setRotationKeyEuler, setRotationMethod, setRotationKeyAt } = await import('../../../src/document/index');
      const { rotationAngle } = await import('../../../src/engine/index');
      let project = sampleProject();
      // two keys, at 0 and 4 s, both typed
      project = { ...project, objects: { ...project.objects, [O]: { ...project.objects[O]!, rotation: { ...project.objects[O]!.rotation, keys: [] } } } };
      project = setRotationKeyAt(project, O, 0, [0, 0, 0, 1]).project;
      project = setRotationKeyAt(project, O, 4, [0, 0, 0, 1]).project;
      project = setRotationKeyEuler(project, O, 'r2', [0, 360, 0]);
      expect(validateProject(project).ok).toBe(true);
      const turned = (p: Project) => {
        const plane = evaluateProject(p).objects[O]!;
        let total = 0;
        let last = plane.orientationAt(0)!;
        for (let i = 1; i <= 400; i++) {
          const q = plane.orientationAt((4 * i) / 400)!;
          total += rotationAngle(last, q);
          last = q;
        }
        return total;
      };
      // both keys are the same orientation: a quaternion spline does not turn at all
      expect(turned(project)).toBeLessThan(1e-9);
      const euler = setRotationMethod(project, O, 'euler');
      expect(turned(euler)).toBeCloseTo(2 * Math.PI, 6);
      expect(turned(setRotationKeyEuler(euler, O, 'r2', [0, 720, 0]))).toBeCloseTo(4 * Math.PI, 6);
    });
  });
});
