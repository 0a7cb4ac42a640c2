import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCurve } from '../../src/engine/index';
import {
  applyStroke, countWiggles, drawPath, evaluateObject, evaluateStroke, migrate, parseProject, sampleProject, serializeProject, strokeOfPath,
  updateStroke, validateProject, type Project,
} from '../../src/document/index';

const PATH = 'path';

/** A wobbly stroke across the Top view: a slow sine with the pointer's jitter on it, y at 0.5, drawn over 2 s. */
function wobbly(count = 200, seed = 1): { points: number[]; timesSec: number[] } {
  let state = seed;
  const noise = () => ((state = (state * 16807) % 2147483647) / 2147483647 - 0.5) * 0.12;
  const points: number[] = [], timesSec: number[] = [];
  for (let i = 0; i < count; i++) {
    const x = -5 + (10 * i) / (count - 1);
    points.push(x, 0.5, 2 * Math.sin(x / 1.5) + noise());
    // slow at first, faster later: the pen's time is the square root of the distance drawn
    timesSec.push(2 * Math.sqrt(i / (count - 1)));
  }
  return { points, timesSec };
}

function drawn(project: Project = sampleProject(), stroke = wobbly()): Project {
  const result = drawPath(project, PATH, stroke.points, stroke.timesSec);
  if ('refusal' in result) throw new Error(result.refusal);
  return result.project;
}

/** The largest distance from the points to the path's curve as the document builds it, by dense sampling. */
function farthest(project: Project, points: ArrayLike<number>): number {
  const path = project.paths[PATH]!;
  const curve = createCurve({ kind: 'catmull-rom', points: path.keys.map((k) => k.position), parameterization: path.parameterization });
  const dense = curve.pointsInto(Array.from({ length: 20001 }, (_, i) => i / 20000), new Float64Array(3 * 20001));
  let worst = 0;
  for (let i = 0; i < points.length; i += 3) {
    let best = Infinity;
    for (let j = 0; j < dense.length; j += 3) best = Math.min(best, Math.hypot(points[i]! - dense[j]!, points[i + 1]! - dense[j + 1]!, points[i + 2]! - dense[j + 2]!));
    worst = Math.max(worst, best);
  }
  return worst;
}

describe('document/strokes', () => {
  describe('drawPath', () => {
    it('keeps the drawing and fits the path with a few keys within the tolerance of the smoothed points', () => {
      const project = drawn();
      expect(validateProject(project).ok).toBe(true);
      const stroke = strokeOfPath(project, PATH)!;
      expect(stroke.points).toHaveLength(600);
      const path = project.paths[PATH]!;
      expect(path.keys.length).toBeGreaterThanOrEqual(4);
      expect(path.keys.length).toBeLessThan(30);
      const result = evaluateStroke(stroke, path.kind, path.parameterization);
      // measured independently of the fit's own error: dense samples of the saved path (keys rounded to 1e-6)
      expect(farthest(project, result.smoothed!)).toBeLessThanOrEqual(stroke.tolerance + 1e-5);
      expect(result.fit!.maxError).toBeLessThanOrEqual(stroke.tolerance);
    });

    it('smooths out the jitter: fewer wiggles, and more passes fewer still', () => {
      const project = drawn();
      const stroke = strokeOfPath(project, PATH)!;
      const path = project.paths[PATH]!;
      const four = evaluateStroke(stroke, path.kind, path.parameterization).wiggles;
      expect(four.smoothed!).toBeLessThan(four.raw / 2);
      const more = updateStroke(project, stroke.id, { smoothing: { iterations: 30 } });
      if ('refusal' in more) throw new Error(more.refusal);
      const thirty = evaluateStroke(more.project.strokes[stroke.id]!, path.kind, path.parameterization).wiggles;
      expect(thirty.smoothed!).toBeLessThan(four.smoothed!);
    });

    it('takes the speed from the drawing when asked: key times as the pen passed them, scaled to the shot', () => {
      const project = drawn();
      const stroke = strokeOfPath(project, PATH)!;
      const timed = updateStroke(project, stroke.id, { speedFromDrawing: true });
      if ('refusal' in timed) throw new Error(timed.refusal);
      const keys = timed.project.paths[PATH]!.keys;
      expect(keys[0]!.timeSec).toBe(0);
      expect(keys[keys.length - 1]!.timeSec).toBeCloseTo(timed.project.durationSec, 3);
      for (let j = 1; j < keys.length; j++) expect(keys[j]!.timeSec!).toBeGreaterThan(keys[j - 1]!.timeSec!);
      expect(timed.project.objects.plane!.timing.mode).toBe('key-times');
      // drawn slow first (t = 2 sqrt(d)): half the shot reaches a quarter of the way along x
      const object = evaluateObject(timed.project.objects.plane!, timed.project.paths[PATH]!, timed.project.durationSec);
      const half = object.positionAt(timed.project.durationSec / 2)!;
      expect(half[0]).toBeCloseTo(-5 + 10 * 0.25, 0);
    });

    it('refuses a drawing without length, smoothing that needs more points, and bad settings, in words', () => {
      const project = sampleProject();
      const still = drawPath(project, PATH, [1, 0, 1, 1, 0, 1, 1, 0, 1], [0, 0.1, 0.2]);
      expect('refusal' in still && still.refusal).toContain('no length');
      const short = drawn(project, { points: [0, 0, 0, 1, 0, 0, 2, 0, 1], timesSec: [0, 0.1, 0.2] });
      const id = strokeOfPath(short, PATH)!.id;
      const cubic = updateStroke(short, id, { smoothing: { method: 'cubic' } });
      expect('refusal' in cubic && cubic.refusal).toContain('5 or more');
      const bad = updateStroke(short, id, { tolerance: -1 });
      expect('refusal' in bad && bad.refusal).toContain('tolerance');
      const nan = updateStroke(short, id, { smoothing: { width: Number.NaN } });
      expect('refusal' in nan && nan.refusal).toContain('width');
      expect(applyStroke(short, 'nothing')).toEqual({ refusal: 'there is no drawn path "nothing"' });
    });

    it('lets go of an earlier drawing of the same path, and saves, opens and migrates', () => {
      const twice = drawn(drawn(), wobbly(150, 7));
      expect(Object.keys(twice.strokes)).toEqual(['s2']);
      const opened = parseProject(serializeProject(twice));
      expect(opened.ok && opened.project).toEqual(twice);
      const old = { ...JSON.parse(serializeProject(sampleProject())), version: 5 };
      delete old.strokes;
      expect((migrate(old) as Project).strokes).toEqual({});
    });

    it('fits any seeded wobbly drawing within its tolerance with far fewer keys than points', () => {
      fc.assert(fc.property(fc.integer({ min: 1, max: 1e6 }), fc.integer({ min: 40, max: 300 }), (seed, count) => {
        const project = drawn(sampleProject(), wobbly(count, seed));
        const stroke = strokeOfPath(project, PATH)!;
        const path = project.paths[PATH]!;
        const result = evaluateStroke(stroke, path.kind, path.parameterization);
        expect(result.fit!.maxError).toBeLessThanOrEqual(stroke.tolerance);
        expect(path.keys.length).toBeLessThan(count / 3);
      }), { seed: 20261217, numRuns: 15 });
    });
  });

  describe('countWiggles', () => {
    it('counts the changes of turning direction: none on an arc, one on an S, none on a line', () => {
      const arc = Array.from({ length: 20 }, (_, i) => [Math.cos(i / 10), 0, Math.sin(i / 10)]).flat();
      const s = Array.from({ length: 40 }, (_, i) => [i / 10, 0, Math.sin(i / 6)]).flat();
      const line = Array.from({ length: 10 }, (_, i) => [i, 0, 2 * i]).flat();
      expect(countWiggles(arc, 0, 2)).toBe(0);
      // sin(x / 0.6) over x in [0, 3.9]: its inflection at x = 0.6 pi = 1.88 is the one change
      expect(countWiggles(s, 0, 2)).toBe(1);
      expect(countWiggles(line, 0, 2)).toBe(0);
    });
  });
});
