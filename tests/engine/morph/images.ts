/**
 * Procedural test images for the morph tests (never copied files): every channel is a
 * closed-form function of the pixel centre (x, y) = (i + 0.5, j + 0.5).
 */
import type { Image2D } from '../../../src/engine/index';

export type Shader = (x: number, y: number) => [number, number, number, number];

/** An image whose pixel (i, j) is shader(i + 0.5, j + 0.5). */
export function paint(width: number, height: number, shader: Shader): Image2D {
  const data = new Float32Array(4 * width * height);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const [r, g, b, a] = shader(i + 0.5, j + 0.5);
      const k = 4 * (j * width + i);
      data[k] = r; data[k + 1] = g; data[k + 2] = b; data[k + 3] = a;
    }
  }
  return { width, height, data };
}

/** Linear in x (red) and in y (green), blue the product: r = x / w, g = y / h, b = r g. */
export const gradient = (w: number, h: number): Shader => (x, y) => [x / w, y / h, (x / w) * (y / h), 1];

/** A checkerboard of `size`-pixel squares, 0 and 1 in r, g, b. */
export const checker = (size: number): Shader => (x, y) => {
  const v = (Math.floor(x / size) + Math.floor(y / size)) % 2;
  return [v, v, v, 1];
};

/** A white disc of radius r around (cx, cy) on black; alpha 1. */
export const disc = (cx: number, cy: number, r: number): Shader => (x, y) => {
  const v = Math.hypot(x - cx, y - cy) <= r ? 1 : 0;
  return [v, v, v, 1];
};

export function blank(width: number, height: number): Image2D {
  return { width, height, data: new Float32Array(4 * width * height) };
}

/** Largest |a - b| over the pixels with i in [i0, i1), j in [j0, j1) (all channels). */
export function maxPixelDifference(a: Image2D, b: Image2D, i0 = 0, i1 = a.width, j0 = 0, j1 = a.height): number {
  let m = 0;
  for (let j = j0; j < j1; j++) {
    for (let i = i0; i < i1; i++) {
      for (let c = 0; c < 4; c++) {
        const k = 4 * (j * a.width + i) + c;
        m = Math.max(m, Math.abs(a.data[k]! - b.data[k]!));
      }
    }
  }
  return m;
}

/** Mean of channel c over the whole image. */
export function meanChannel(image: Image2D, c: number): number {
  let s = 0;
  for (let k = c; k < image.data.length; k += 4) s += image.data[k]!;
  return s / (image.width * image.height);
}
