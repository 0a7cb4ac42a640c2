import { describe, expect, it } from 'vitest';
import {
  addShape, eggSplatProject, evaluateShape, keyOutline, parseProject, removeShapeKey, serializeProject, setShapeKeyTime, validateProject, type Project,
} from '../../src/document/index';

const empty = (): Project => ({ ...eggSplatProject(), shapes: {} });
const square = (size: number, cx = 0) => [cx - size, 0, cx + size, 0, cx + size, 2 * size, cx - size, 2 * size];

describe('document/shapes', () => {
  describe('keyOutline', () => {
    it('keys outlines in time order, replaces one drawn again at the same time, and refuses in words', () => {
      const { project, shapeId } = addShape(empty(), 'Box', true);
      const one = keyOutline(project, shapeId, 1, square(1));
      if ('refusal' in one) throw new Error(one.refusal);
      const two = keyOutline(one.project, shapeId, 0, square(2));
      if ('refusal' in two) throw new Error(two.refusal);
      expect(two.project.shapes[shapeId]!.keys.map((k) => k.timeSec)).toEqual([0, 1]);
      const again = keyOutline(two.project, shapeId, 1, square(3));
      if ('refusal' in again) throw new Error(again.refusal);
      expect(again.project.shapes[shapeId]!.keys).toHaveLength(2);
      expect(again.project.shapes[shapeId]!.keys[1]!.points[2]).toBe(3);
      expect(keyOutline(project, shapeId, 0, [0, 0, 1, 1])).toEqual({ refusal: expect.stringContaining('at least 3 points') });
      expect(keyOutline(project, shapeId, -1, square(1))).toEqual({ refusal: 'the time must not be negative' });
      expect(keyOutline(project, 'none', 0, square(1))).toEqual({ refusal: 'there is no shape "none"' });
      const moved = setShapeKeyTime(again.project, shapeId, again.project.shapes[shapeId]!.keys[0]!.id, 2);
      expect('refusal' in moved && moved.refusal).toContain('later than the key before');
      expect(removeShapeKey(again.project, shapeId, again.project.shapes[shapeId]!.keys[0]!.id).shapes[shapeId]!.keys).toHaveLength(1);
    });
  });

  describe('evaluateShape', () => {
    it('gives each key at its time and, linear in time, the average of corresponding points midway', () => {
      let { project, shapeId } = addShape(empty(), 'Box', true);
      for (const [t, size] of [[0, 1], [2, 3]] as const) {
        const r = keyOutline(project, shapeId, t, square(size));
        if ('refusal' in r) throw new Error(r.refusal);
        project = r.project;
      }
      const shape = evaluateShape(project.shapes[shapeId]!);
      const a = shape.at(0)!, b = shape.at(2)!, mid = shape.at(1)!;
      // squares of half-size 1 and 3 standing on y = 0: midway every point is the mean, a square of half-size 2
      for (let i = 0; i < mid.length; i++) expect(mid[i]).toBeCloseTo((a[i]! + b[i]!) / 2, 12);
      expect(Math.max(...Array.from(mid).filter((_, i) => i % 2 === 0))).toBeCloseTo(2, 9);
      expect(Math.max(...Array.from(mid).filter((_, i) => i % 2 === 1))).toBeCloseTo(4, 9);
    });

    it('the egg splat: outlines of 48, 120 and 80 points, valid, saved and opened; the in-between at the squash is on the floor', () => {
      const project = eggSplatProject();
      expect(validateProject(project).ok).toBe(true);
      const opened = parseProject(serializeProject(project));
      expect(opened.ok && opened.project).toEqual(project);
      const shape = evaluateShape(Object.values(project.shapes)[0]!);
      expect(shape.error).toBeNull();
      const squash = shape.at(0.55)!;
      // keyed flat on the floor there: no point below it, and some on it
      const ys = Array.from(squash).filter((_, i) => i % 2 === 1);
      expect(Math.min(...ys)).toBeGreaterThanOrEqual(-1e-9);
      expect(Math.min(...ys)).toBeLessThan(1e-6);
      // falling: the egg's top at 0.2 s is between its height at 0 s and at 0.45 s
      const top = (t: number) => Math.max(...Array.from(shape.at(t)!).filter((_, i) => i % 2 === 1));
      expect(top(0.2)).toBeLessThan(top(0));
      expect(top(0.2)).toBeGreaterThan(top(0.45));
    });
  });
});
