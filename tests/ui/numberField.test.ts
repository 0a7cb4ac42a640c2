import { describe, expect, it } from 'vitest';
import { parseTypedNumber } from '../../src/ui/kit/NumberField';
import { timeAxis, zoomWindow } from '../../src/ui/kit/timeAxis';

describe('ui/kit/NumberField', () => {
  describe('parseTypedNumber', () => {
    it('reads plain decimals, exponents and a decimal comma', () => {
      expect(parseTypedNumber('1.5')).toBe(1.5);
      expect(parseTypedNumber(' -2e3 ')).toBe(-2000);
      expect(parseTypedNumber('.25')).toBe(0.25);
      expect(parseTypedNumber('1,5')).toBe(1.5);
      expect(parseTypedNumber('-0,75')).toBe(-0.75);
    });

    it('refuses what Number() would take but a person did not mean: hex, binary, Infinity, thousands groups', () => {
      for (const text of ['0x20', '0b1', 'Infinity', '1,000.5', '1,2,3', '', 'abc', '1.2.3']) expect(parseTypedNumber(text), text).toBeNaN();
    });
  });
});

describe('ui/kit/timeAxis', () => {
  describe('timeAxis', () => {
    it('labels whole frames at a readable spacing and maps time to px and back', () => {
      // 4 s at 24 fps over 960 px: 10 px a frame, so ticks every 5 frames (>= 44 px apart: 50 px)
      const axis = timeAxis(4, 24, 50, 960);
      expect(axis.ticks.slice(0, 3).map((t) => t.label)).toEqual(['0', '5', '10']);
      expect(axis.xOf(2)).toBe(50 + 480);
      expect(axis.timeAt(50 + 480)).toBe(2);
      expect(axis.timeAt(-100)).toBe(0);
    });

    it('over a span: the ticks and the mapping start where the span does', () => {
      const axis = timeAxis(4, 24, 0, 480, 'frames', [1, 2]);
      expect(axis.xOf(1)).toBe(0);
      expect(axis.xOf(2)).toBe(480);
      expect(axis.ticks[0]!.timeSec).toBeGreaterThanOrEqual(1 - 1e-12);
      expect(axis.ticks[axis.ticks.length - 1]!.timeSec).toBeLessThanOrEqual(2 + 1e-12);
    });
  });

  describe('zoomWindow', () => {
    it('zooms about the anchor, keeps inside the motion and never narrower than its minimum', () => {
      // halving [0, 4] about t = 1: 1 stays at a quarter of the span, [0.5, 2.5]
      expect(zoomWindow([0, 4], 4, 0.5, 1)).toEqual([0.5, 2.5]);
      expect(zoomWindow([3, 4], 4, 2, 3.9)).toEqual([2, 4]);
      const tiny = zoomWindow([0, 0.1], 4, 0.01, 0.05, 0, 0.05);
      expect(tiny[1] - tiny[0]).toBeCloseTo(0.05, 12);
      expect(zoomWindow([1, 2], 4, 1, 1.5, 10)).toEqual([3, 4]);
    });
  });
});
