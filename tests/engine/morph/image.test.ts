import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createImage, requireImage, sampleBilinear } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { gradient, paint } from './images';

describe('image', () => {
  describe('createImage / requireImage', () => {
    it('makes a transparent black image, or copies and checks the data given', () => {
      const empty = createImage(3, 2);
      expect(empty.data.length).toBe(24);           // 4 x 3 x 2
      expect(Array.from(empty.data).every((v) => v === 0)).toBe(true);
      const source = new Array(8).fill(0.25);
      const img = createImage(2, 1, source);
      source[0] = 1;                                 // a copy: the image does not follow
      expect(img.data[0]).toBe(0.25);
    });

    it('refuses bad sizes, data of the wrong length or type, values outside [0, 1] and NaN, with the field named', () => {
      expectInvalidInput(() => createImage(0, 2), 'width');
      expectInvalidInput(() => createImage(2, 1.5), 'height');
      expectInvalidInput(() => createImage(2, 2, [0, 0, 0]), 'data');
      expectInvalidInput(() => requireImage({ width: 2, height: 1, data: new Float32Array(7) }, 'a'), 'a.data');
      expectInvalidInput(() => requireImage({ width: 2, height: 1, data: new Float64Array(8) }, 'a'), 'a.data');
      expectInvalidInput(() => requireImage({ width: -1, height: 1, data: new Float32Array(0) }, 'b'), 'b.width');
      expectInvalidInput(() => requireImage(null, 'b'), 'b');
      const nan = new Float32Array(8); nan[5] = NaN;
      const e = expectInvalidInput(() => requireImage({ width: 2, height: 1, data: nan }), 'image.data');
      expect(e.code).toBe('not-finite');
      expect(e.message).toContain('pixel (1, 0), channel g');  // index 5 = pixel 1, channel 1
      const big = new Float32Array(8); big[2] = 1.5;
      expect(expectInvalidInput(() => requireImage({ width: 2, height: 1, data: big }), 'image.data').code).toBe('out-of-range');
    });
  });

  describe('sampleBilinear', () => {
    it('gives the pixel itself at its centre and the mean of four at a shared corner', () => {
      // 2 x 2, red channel 0, 0.2 / 0.4, 0.6 (rows from the top)
      const img = createImage(2, 2, [0, 0, 0, 1, 0.2, 0, 0, 1, 0.4, 0, 0, 1, 0.6, 0, 0, 1]);
      expect(sampleBilinear(img, 1.5, 0.5)[0]).toBeCloseTo(0.2, 7);
      // (1, 1) is the corner of all four: (0 + 0.2 + 0.4 + 0.6) / 4 = 0.3
      expect(sampleBilinear(img, 1, 1)[0]).toBeCloseTo(0.3, 7);
      // (1.25, 0.5): fx = 0.75 between pixels 0 and 1 of the top row: 0.75 x 0.2 = 0.15
      expect(sampleBilinear(img, 1.25, 0.5)[0]).toBeCloseTo(0.15, 7);
    });

    it('is clamped at the border: outside, the border pixels continue', () => {
      const img = createImage(2, 2, [0, 0, 0, 1, 0.2, 0, 0, 1, 0.4, 0, 0, 1, 0.6, 0, 0, 1]);
      expect(sampleBilinear(img, -5, 0.5)[0]).toBeCloseTo(0, 7);
      expect(sampleBilinear(img, 9, 0.5)[0]).toBeCloseTo(0.2, 7);
      // far below, halfway across the bottom row: (0.4 + 0.6) / 2
      expect(sampleBilinear(img, 1, 40)[0]).toBeCloseTo(0.5, 7);
      expectInvalidInput(() => sampleBilinear(img, NaN, 0), 'x');
    });

    it('reproduces a linear gradient exactly between the outer pixel centres (seeded)', () => {
      const w = 16, h = 12, img = paint(w, h, gradient(w, h));
      fc.assert(fc.property(fc.double({ min: 0.5, max: w - 0.5, noNaN: true }), fc.double({ min: 0.5, max: h - 0.5, noNaN: true }),
        (x, y) => {
          const s = sampleBilinear(img, x, y);
          // bilinear interpolation of a function linear in x and in y is the function
          return Math.abs(s[0]! - x / w) < 1e-6 && Math.abs(s[1]! - y / h) < 1e-6 && Math.abs(s[3]! - 1) < 1e-7;
        }), seeded());
    });
  });
});
