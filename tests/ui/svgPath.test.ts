import { describe, expect, it } from 'vitest';
import { SvgPolylineCache, svgPolylineOf } from '../../src/ui/kit/svgPath';

const toPx = (scale: number) => (points: ArrayLike<number>, offset: number): [number, number] => [points[offset]! * scale, -points[offset + 2]! * scale];

function line(count: number, seed: number): Float64Array {
  return Float64Array.from({ length: count * 3 }, (_, i) => Math.sin(i * 0.731 + seed) * 50);
}

describe('ui/kit/svgPath', () => {
  describe('SvgPolylineCache', () => {
    it('gives the text svgPolylineOf gives, through edits of a part, of the whole, of the length and of the mapping', () => {
      const cache = new SvgPolylineCache();
      let points = line(401, 1);
      const steps: { points: Float64Array; scale: number }[] = [];
      // a local edit (points 150-180 move), another inside one run, one at the last point
      for (const [from, to] of [[150, 181], [40, 41], [400, 401]] as const) {
        points = points.slice();
        for (let i = from * 3; i < to * 3; i++) points[i]! += 0.37;
        steps.push({ points, scale: 2 });
      }
      steps.push({ points: line(401, 2), scale: 2 }); // every point
      steps.push({ points: line(37, 3), scale: 2 }); // fewer points, not a whole run
      steps.push({ points: steps[steps.length - 1]!.points, scale: 3 }); // the same points in a new view
      steps.push({ points: new Float64Array(0), scale: 3 });
      steps.push({ points: line(64, 4), scale: 3 }); // exactly two runs
      let mapping = { scale: 2 };
      for (const step of steps) {
        if (step.scale !== mapping.scale) mapping = { scale: step.scale };
        expect(cache.of(step.points, mapping, toPx(step.scale))).toBe(svgPolylineOf(step.points, toPx(step.scale)));
      }
    });

    it('makes again only the runs whose points changed', () => {
      const cache = new SvgPolylineCache();
      const mapping = {};
      let calls = 0;
      const counting = (points: ArrayLike<number>, offset: number): [number, number] => { calls++; return toPx(1)(points, offset); };
      const points = line(320, 5);
      cache.of(points, mapping, counting);
      expect(calls).toBe(320);
      const moved = points.slice();
      moved[100 * 3 + 1]! += 1; // point 100: the run of points 96-127
      calls = 0;
      const text = cache.of(moved, mapping, counting);
      expect(calls).toBe(32); // that run again, no other
      expect(text).toBe(svgPolylineOf(moved, toPx(1)));
      // the same points in the same view: the last text, nothing mapped
      calls = 0;
      expect(cache.of(moved, mapping, counting)).toBe(text);
      expect(calls).toBe(0);
    });
  });
});
