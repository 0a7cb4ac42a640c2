import { describe, expect, it } from 'vitest';
import {
  addMorphLinePair, drawMorphSample, emptyMorphProject, firstMorph, GRID_GAP, morphFrameAt, morphSampleProject, moveMorphGridPoint, moveMorphLineEnd,
  removeMorphLinePair, setMorphGridSize, setMorphImage, setMorphOptions, validateProject, type Project,
} from '../../../src/document/index';

const ok = (r: { project: Project } | { refusal: string }): Project => {
  if ('refusal' in r) throw new Error(r.refusal);
  return r.project;
};

describe('document/commands/morph', () => {
  describe('morphSampleProject', () => {
    it('is a valid project: the fox and the owl, six line pairs, a 4 x 4 grid, t keyed 0 -> 1 over the duration', () => {
      const project = morphSampleProject(), m = firstMorph(project)!;
      expect(validateProject(JSON.parse(JSON.stringify(project))).ok).toBe(true);
      expect(m.lines).toHaveLength(6);
      expect([m.cols, m.rows, m.gridA.length]).toEqual([4, 4, 50]);
      expect(morphFrameAt(project, m, 0).t).toBe(0);
      expect(morphFrameAt(project, m, project.durationSec / 2).t).toBeCloseTo(0.5, 12);
      expect(morphFrameAt(project, m, project.durationSec).t).toBe(1);
    });
  });

  describe('moveMorphGridPoint', () => {
    it('moves an interior point, keeps a border point on its border and a corner where it is, and keeps GRID_GAP from neighbours', () => {
      const project = emptyMorphProject(), id = firstMorph(project)!.id;
      // 4 x 4 over 512: points every 128; (1, 1) at (128, 128), index 2 (5 + 1)
      const moved = firstMorph(moveMorphGridPoint(project, id, 'a', 1, 1, 150, 100))!;
      expect(moved.gridA.slice(12, 14)).toEqual([150, 100]);
      expect(moved.gridB.slice(12, 14)).toEqual([128, 128]);
      const border = firstMorph(moveMorphGridPoint(project, id, 'b', 2, 0, 300, 40))!;
      expect(border.gridB.slice(4, 6)).toEqual([300, 0]);                       // the top border: y stays 0
      const corner = moveMorphGridPoint(project, id, 'a', 4, 4, 400, 400);
      expect(corner).toBe(project);                                            // nothing to change
      const far = firstMorph(moveMorphGridPoint(project, id, 'a', 1, 1, 900, -50))!;
      expect(far.gridA.slice(12, 14)).toEqual([256 - GRID_GAP, GRID_GAP]);      // held inside the neighbours (256, 0)
    });
  });

  describe('line pairs', () => {
    it('adds, moves an end of, and removes a pair; a line of no length is refused in words', () => {
      const project = emptyMorphProject(), id = firstMorph(project)!.id;
      const added = addMorphLinePair(project, id, [[10, 10], [50, 10]], [[20, 30], [20, 80]]);
      const p1 = ok(added);
      expect(firstMorph(p1)!.lines.map((l) => l.id)).toEqual([added.lineId]);
      const refused = addMorphLinePair(p1, id, [[10, 10], [10, 10]], [[20, 30], [20, 80]]);
      expect('refusal' in refused && refused.refusal).toBe('line pair 2 on A must have a length (its two ends are one point)');
      const p2 = moveMorphLineEnd(p1, id, added.lineId!, 'b', 1, [600, 90]);
      expect(firstMorph(p2)!.lines[0]!.b).toEqual([[20, 30], [512, 90]]);      // clamped into the picture
      expect(moveMorphLineEnd(p2, id, added.lineId!, 'b', 1, [20, 30])).toBe(p2);   // would have no length: not taken
      expect(firstMorph(removeMorphLinePair(p2, id, added.lineId!))!.lines).toEqual([]);
    });
  });

  describe('setMorphImage', () => {
    it('scales grids, lines and a with a new A of other proportions, the border kept exactly', () => {
      const project = ok(setMorphGridSize(morphSampleProject(), 'm1', 2, 2));
      const moved = moveMorphGridPoint(project, 'm1', 'a', 1, 1, 200, 300);
      const next = firstMorph(ok(setMorphImage(moved, 'm1', 'a', { kind: 'sample', sample: 'owl' }, [256, 384])))!;
      expect([next.width, next.height]).toEqual([256, 384]);
      expect(next.gridA).toEqual([0, 0, 128, 0, 256, 0, 0, 192, 100, 225, 256, 192, 0, 384, 128, 384, 256, 384]);
      expect(next.lines[0]!.a[0]).toEqual([184 / 2, 262 * 0.75]);
      expect(next.imageA).toEqual({ kind: 'sample', sample: 'owl' });
    });
  });

  describe('setMorphOptions', () => {
    it('sets a, b, p and the dissolve; refuses a out of range in words', () => {
      const project = emptyMorphProject();
      const r = setMorphOptions(project, 'm1', { a: -1 });
      expect('refusal' in r && r.refusal).toBe('a must be greater than 0');
      const eased = ok(setMorphOptions(ok(setMorphOptions(project, 'm1', { dissolve: 'late', t: 0.5 })), 'm1', { b: 2 }));
      const frame = morphFrameAt(eased, firstMorph(eased)!, 0);
      expect([frame.t, frame.dissolve]).toEqual([0.5, 0.25]);                 // late: t^2
      expect(frame.setup).toMatchObject({ kind: 'features', b: 2 });
    });
  });
});

describe('document/morphSample', () => {
  describe('drawMorphSample', () => {
    it('draws the fox and the owl with their features in other places and sizes', () => {
      const fox = drawMorphSample('fox', 512, 512), owl = drawMorphSample('owl', 512, 512);
      const at = (img: Uint8ClampedArray, x: number, y: number) => Array.from(img.subarray(4 * (y * 512 + x), 4 * (y * 512 + x) + 3));
      const dark = (rgb: number[]) => Math.max(...rgb) < 60;
      // the fox's left eye (202, 262, radius ~20) is dark; there the owl has the yellow of its larger eye
      expect(dark(at(fox, 200, 270))).toBe(true);
      expect(at(owl, 200, 270)[0]).toBeGreaterThan(200);
      // 40 px out from the fox's eye is fur; from the owl's (radius 46) it is still eye
      expect(dark(at(fox, 160, 262))).toBe(false);
      expect(at(owl, 150, 252)[2]).toBeLessThan(100);                          // yellow: little blue
      // the fox's nose low (402), the owl's beak high (298..352): at y = 402 the owl is feathers, at 320 the fox is cheek
      expect(dark(at(fox, 256, 402))).toBe(true);
      expect(dark(at(owl, 256, 402))).toBe(false);
      expect(at(owl, 256, 320)).toEqual([232, 150, 40]);
      expect(fox[3]).toBe(255);
    });
  });
});
