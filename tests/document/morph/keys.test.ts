import { describe, expect, it } from 'vitest';
import { gridAtTime } from '../../../src/engine/index';
import {
  addMorphLinePair, emptyMorphProject, firstMorph, keyMorphFeatures, morphFeatureFields, morphFeatureKeyTimes, morphFeatureTracks,
  morphFrameAt, moveMorphGridPoint, moveMorphGridPointAt, moveMorphLineEndAt, removeMorphLinePair, setMorphGridSize, stopAnimatingMorphFeatures,
  unkeyMorphFeatures, validateProject, type MorphDoc, type Project,
} from '../../../src/document/index';

const ok = (r: { project: Project } | { refusal: string }): Project => {
  if ('refusal' in r) throw new Error(r.refusal);
  return r.project;
};
const morphOf = (p: Project): MorphDoc => firstMorph(p)!;
const gridsAt = (p: Project, time: number) => {
  const m = morphFrameAt(p, morphOf(p), time).morph;
  return { a: m.gridA, b: m.gridB };
};

/** The empty morph with its grid keyed at the given times, point (i, j) of A at the given places (others as they are). */
function sequence(places: Array<[number, number, number]>, i = 2, j = 2): Project {
  let p = emptyMorphProject();
  const id = morphOf(p).id;
  for (const [time, x, y] of places) p = moveMorphGridPointAt(keyMorphFeatures(p, id, 'grid', time), id, 'a', i, j, x, y, time);
  return p;
}

describe('document/commands/morphKeys', () => {
  describe('keyMorphFeatures', () => {
    it('keys every free coordinate of both grids (a border point only along its border), all at one time', () => {
      const p = emptyMorphProject(), m = morphOf(p), keyed = keyMorphFeatures(p, m.id, 'grid', 1);
      // 4 x 4: 9 interior points (x and y) and 12 border points that are not corners (one coordinate each), both grids
      expect(morphFeatureFields(m, 'grid')).toHaveLength(2 * (9 * 2 + 12));
      expect(morphFeatureTracks(keyed, m.id, 'grid')).toHaveLength(60);
      expect(morphFeatureTracks(keyed, m.id, 'grid').every((t) => t.keys.length === 1 && t.keys[0]!.handleType === 'vector')).toBe(true);
      expect(morphFeatureKeyTimes(keyed, m.id, 'grid')).toEqual([1]);
      expect(morphFeatureFields(m, 'grid')).not.toContain('gridA.0');      // a corner is never keyed
      expect(validateProject(JSON.parse(JSON.stringify(keyed))).ok).toBe(true);
    });

    it('keyed at two times, the grid runs between the keyed grids (on the straight line, as gridAtTime); at a key it is that key exactly, the border on the border', () => {
      const p = sequence([[0, 256, 256], [2, 300, 220]]), k = 2 * (2 * 5 + 2);
      expect(gridsAt(p, 0).a.slice(k, k + 2)).toEqual([256, 256]);
      expect(gridsAt(p, 2).a.slice(k, k + 2)).toEqual([300, 220]);
      const mid = gridsAt(p, 1).a;
      expect(mid[k]).toBeGreaterThan(256); expect(mid[k]).toBeLessThan(300);
      expect(mid[k + 1]).toBeLessThan(256); expect(mid[k + 1]).toBeGreaterThan(220);
      expect(mid[k]).toBeCloseTo(278, 9); expect(mid[k + 1]).toBeCloseTo(238, 9);      // half way: (256 + 300) / 2, (256 + 220) / 2
      // the right border's x and the bottom's y stay exactly (they are not keyed)
      for (let jj = 0; jj <= 4; jj++) expect(mid[2 * (jj * 5 + 4)]).toBe(512);
      for (let ii = 0; ii <= 4; ii++) expect(mid[2 * (4 * 5 + ii) + 1]).toBe(512);
    });

    it('between evenly spaced keys every coordinate follows the uniform Catmull-Rom curve through the keyed grids, end keys reflected (the engine\'s gridAtTime) to 1e-9', () => {
      const p = sequence([[0, 256, 256], [1, 300, 220], [2, 210, 280], [3, 270, 300]]);
      const keys = [0, 1, 2, 3].map((time) => ({ time, points: Float64Array.from(gridsAt(p, time).a) }));
      let worst = 0, moved = 0;
      for (let s = 0; s <= 60; s++) {
        const time = s / 20, got = gridsAt(p, time).a, want = gridAtTime(keys, time);
        for (let n = 0; n < want.length; n++) { worst = Math.max(worst, Math.abs(got[n]! - want[n]!)); moved = Math.max(moved, Math.abs(got[n]! - keys[1]!.points[n]!)); }
      }
      expect(moved).toBeGreaterThan(30);          // the point travels
      expect(worst).toBeLessThan(1e-9);
      // by hand, the matrix form at s = 1/2: (-P0 + 9 P1 + 9 P2 - P3) / 16 = (-256 + 2700 + 1890 - 270) / 16 = 254 (the chord's middle: 255)
      const k = 2 * (2 * 5 + 2);
      expect(gridsAt(p, 1.5).a[k]).toBeCloseTo(254, 9);
    });

    it('does not key a grid that crosses itself at that time (a key edited past its neighbour), the project kept', () => {
      const p = sequence([[0, 256, 256], [2, 300, 220]]), id = morphOf(p).id;
      // x of point (2, 2) keyed at 600 at 2 s (as a key typed in the graph editor): at 1 s it is past its neighbour at 384
      const track = morphFeatureTracks(p, id, 'grid').find((t) => t.target.field === `gridA.${2 * (2 * 5 + 2)}`)!;
      const edited: Project = { ...p, tracks: { ...p.tracks, [track.id]: { ...track, keys: track.keys.map((key) => (key.timeSec === 2 ? { ...key, value: 600 } : key)) } } };
      expect(gridsAt(edited, 1).a[2 * (2 * 5 + 2)]).toBeGreaterThan(384);
      expect(keyMorphFeatures(edited, id, 'grid', 1)).toBe(edited);
      expect(keyMorphFeatures(edited, id, 'grid', 0)).toBe(edited);          // keyed there already with these values: nothing to do
      expect(morphFeatureKeyTimes(keyMorphFeatures(edited, id, 'grid', 0.5), id, 'grid')).toEqual([0, 0.5, 2]);   // where it does not cross, keying works
    });
  });

  describe('moveMorphGridPointAt', () => {
    it('without grid keys is moveMorphGridPoint; with them it keys the whole grid at the time, or changes the key there', () => {
      const p = emptyMorphProject(), id = morphOf(p).id;
      expect(moveMorphGridPointAt(p, id, 'a', 1, 1, 150, 100, 2)).toEqual(moveMorphGridPoint(p, id, 'a', 1, 1, 150, 100));
      const keyed = keyMorphFeatures(p, id, 'grid', 0);
      const moved = moveMorphGridPointAt(keyed, id, 'b', 1, 1, 150, 100, 2);
      expect(morphFeatureKeyTimes(moved, id, 'grid')).toEqual([0, 2]);
      expect(morphFeatureTracks(moved, id, 'grid').every((t) => t.keys.length === 2)).toBe(true);
      expect(gridsAt(moved, 2).b.slice(12, 14)).toEqual([150, 100]);
      expect(gridsAt(moved, 0).b.slice(12, 14)).toEqual([128, 128]);
      const again = moveMorphGridPointAt(moved, id, 'b', 1, 1, 160, 90, 2);
      expect(morphFeatureTracks(again, id, 'grid').every((t) => t.keys.length === 2)).toBe(true);
      expect(gridsAt(again, 2).b.slice(12, 14)).toEqual([160, 90]);
    });
  });

  describe('unkeyMorphFeatures and stopAnimatingMorphFeatures', () => {
    it('take keys away: the last key gone, the grid keeps its values; stopping keeps the grid as it is at the playhead', () => {
      const p = sequence([[0, 256, 256], [2, 300, 220]]), id = morphOf(p).id, k = 2 * (2 * 5 + 2);
      const one = unkeyMorphFeatures(p, id, 'grid', 2);
      expect(morphFeatureKeyTimes(one, id, 'grid')).toEqual([0]);
      const none = unkeyMorphFeatures(one, id, 'grid', 0);
      expect(morphFeatureTracks(none, id, 'grid')).toHaveLength(0);
      expect(morphOf(none).gridA.slice(k, k + 2)).toEqual([256, 256]);
      const stopped = stopAnimatingMorphFeatures(p, id, 'grid', 1);
      expect(morphFeatureTracks(stopped, id, 'grid')).toHaveLength(0);
      expect(morphOf(stopped).gridA.slice(k, k + 2)).toEqual(Array.from(gridsAt(p, 1).a.slice(k, k + 2)));
      expect(validateProject(JSON.parse(JSON.stringify(stopped))).ok).toBe(true);
    });

    it('a new grid size lets the grid keys go (their numbers name other points then)', () => {
      const p = sequence([[0, 256, 256], [2, 300, 220]]), id = morphOf(p).id;
      const resized = ok(setMorphGridSize(p, id, 5, 4));
      expect(morphFeatureTracks(resized, id, 'grid')).toHaveLength(0);
      expect(validateProject(JSON.parse(JSON.stringify(resized))).ok).toBe(true);
    });
  });

  describe('lines keyed over time', () => {
    it('a line end dragged at another time keys every line there; the lines run between; a pair removed takes its keys', () => {
      let p = emptyMorphProject();
      const id = morphOf(p).id;
      const first = addMorphLinePair(p, id, [[100, 100], [200, 100]], [[120, 110], [220, 110]]);
      p = ok(addMorphLinePair(ok(first), id, [[100, 300], [200, 300]], [[100, 320], [200, 320]]));
      const [l1, l2] = morphOf(p).lines.map((l) => l.id);
      p = keyMorphFeatures(p, id, 'lines', 0);
      expect(morphFeatureTracks(p, id, 'lines')).toHaveLength(16);
      p = moveMorphLineEndAt(p, id, l1!, 'b', 1, [260, 140], 2);
      expect(morphFeatureKeyTimes(p, id, 'lines')).toEqual([0, 2]);
      const at = (time: number) => morphFrameAt(p, morphOf(p), time).morph.lines[0]!.b[1];
      expect(at(0)).toEqual([220, 110]);
      expect(at(2)).toEqual([260, 140]);
      expect(at(1)[0]).toBeGreaterThan(220); expect(at(1)[0]).toBeLessThan(260);
      const removed = removeMorphLinePair(p, id, l1!);
      expect(morphFeatureTracks(removed, id, 'lines')).toHaveLength(8);
      expect(morphFeatureTracks(removed, id, 'lines').every((t) => t.target.field.startsWith(`lines.${l2}.`))).toBe(true);
      expect(validateProject(JSON.parse(JSON.stringify(removed))).ok).toBe(true);
    });
  });
});
