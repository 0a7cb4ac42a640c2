/**
 * The one image shape of the engine (DESIGN.md, shared shapes): RGBA, 4 floats a pixel in
 * [0, 1], rows from the top; pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is
 * (i + 0.5, j + 0.5). So the image as a whole covers [0, width] x [0, height] in continuous
 * coordinates, which is the frame the morph grids and feature lines are given in.
 * Also the checks every function that takes an image makes, and bilinear sampling clamped at
 * the border (the texture unit's CLAMP_TO_EDGE + LINEAR, so the GPU path can agree with it).
 */
import { InvalidInputError } from './errors';

/** RGBA, 4 floats a pixel in [0, 1], rows from the top; pixel (i, j) at 4 (j width + i). */
export interface Image2D {
  width: number;
  height: number;
  data: Float32Array;
}

/** The largest side accepted (a 16384 x 16384 RGBA float image is 4 GiB already). */
export const MAX_IMAGE_SIDE = 16384;

function requireSide(value: unknown, field: string): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < 1 || value > MAX_IMAGE_SIDE) {
    throw new InvalidInputError(field, `must be a whole number in [1, ${MAX_IMAGE_SIDE}], got ${String(value)}`,
      'out-of-range', { min: 1, max: MAX_IMAGE_SIDE, value: String(value) });
  }
  return value;
}

/**
 * Throws unless `image` is an Image2D: width and height whole numbers >= 1, data a
 * Float32Array of exactly 4 width height numbers, each in [0, 1] (NaN refused). Fields are
 * named `${field}.width`, `${field}.height`, `${field}.data`. Returns the image.
 */
export function requireImage(image: unknown, field = 'image'): Image2D {
  if (typeof image !== 'object' || image === null) {
    throw new InvalidInputError(field, 'must be an image { width, height, data: Float32Array }');
  }
  const img = image as Partial<Image2D>;
  const width = requireSide(img.width, `${field}.width`);
  const height = requireSide(img.height, `${field}.height`);
  const data = img.data;
  if (!(data instanceof Float32Array)) {
    throw new InvalidInputError(`${field}.data`, 'must be a Float32Array of RGBA values (4 a pixel)');
  }
  const needed = 4 * width * height;
  if (data.length !== needed) {
    throw new InvalidInputError(`${field}.data`, `must hold 4 x ${width} x ${height} = ${needed} numbers, got ${data.length}`,
      'invalid', { needed, got: data.length });
  }
  // one pass of min / max in four independent lanes (a NaN makes Math.min NaN for good),
  // the culprit looked for only when there is one
  let lo0 = 0, lo1 = 0, lo2 = 0, lo3 = 0, hi0 = 1, hi1 = 1, hi2 = 1, hi3 = 1;
  for (let k = 0; k < needed; k += 4) {
    const r = data[k]!, g = data[k + 1]!, b = data[k + 2]!, a = data[k + 3]!;
    lo0 = Math.min(lo0, r); lo1 = Math.min(lo1, g); lo2 = Math.min(lo2, b); lo3 = Math.min(lo3, a);
    hi0 = Math.max(hi0, r); hi1 = Math.max(hi1, g); hi2 = Math.max(hi2, b); hi3 = Math.max(hi3, a);
  }
  if (Math.min(lo0, lo1, lo2, lo3) === 0 && Math.max(hi0, hi1, hi2, hi3) === 1) return img as Image2D;
  for (let k = 0; k < needed; k++) {
    const v = data[k]!;
    if (!(v >= 0 && v <= 1)) {
      const pixel = k >> 2;
      throw new InvalidInputError(`${field}.data`,
        `pixel (${pixel % width}, ${Math.floor(pixel / width)}), channel ${'rgba'[k & 3]}, must lie in [0, 1], got ${v}`,
        Number.isNaN(v) ? 'not-finite' : 'out-of-range', { index: k, value: String(v) });
    }
  }
  return img as Image2D;
}

/**
 * A new image: `data` (copied, then checked) or transparent black. Refused with the field
 * named as requireImage names it.
 */
export function createImage(width: number, height: number, data?: ArrayLike<number>): Image2D {
  requireSide(width, 'width');
  requireSide(height, 'height');
  const image: Image2D = { width, height, data: new Float32Array(4 * width * height) };
  if (data !== undefined) {
    if (data.length !== image.data.length) {
      throw new InvalidInputError('data', `must hold 4 x ${width} x ${height} = ${image.data.length} numbers, got ${data.length}`,
        'invalid', { needed: image.data.length, got: data.length });
    }
    image.data.set(data);
    requireImage(image, 'image');
  }
  return image;
}

/** Throws unless `out` is an Image2D of the given size (its values are not read). */
export function requireOutImage(out: unknown, width: number, height: number, field = 'out'): Image2D {
  if (typeof out !== 'object' || out === null || !((out as Image2D).data instanceof Float32Array)) {
    throw new InvalidInputError(field, 'must be an image { width, height, data: Float32Array }');
  }
  const img = out as Image2D;
  if (img.width !== width || img.height !== height || img.data.length !== 4 * width * height) {
    throw new InvalidInputError(field, `must be ${width} x ${height} with ${4 * width * height} numbers, got `
      + `${String(img.width)} x ${String(img.height)} with ${img.data.length}`, 'invalid', { width, height });
  }
  return img;
}

/**
 * Bilinear sample of raw RGBA rows at the continuous point (x, y), written to out[o..o+3].
 * The four pixel centres around (x, y) are blended by the fractions of (x - 0.5, y - 0.5);
 * the point is clamped into [0.5, width - 0.5] x [0.5, height - 0.5] first, so outside the
 * image the border pixels continue (CLAMP_TO_EDGE). No checks: the hot-loop form.
 */
export function sampleBilinearRaw(data: Float32Array, width: number, height: number, x: number, y: number,
                                  out: Float32Array | Float64Array, o: number): void {
  let fx = x - 0.5, fy = y - 0.5;
  // NaN-safe clamps: a NaN coordinate lands on the pixel at 0
  fx = fx > 0 ? (fx < width - 1 ? fx : width - 1) : 0;
  fy = fy > 0 ? (fy < height - 1 ? fy : height - 1) : 0;
  const i0 = Math.floor(fx), j0 = Math.floor(fy);
  const ax = fx - i0, ay = fy - j0;
  const i1 = i0 + 1 < width ? i0 + 1 : i0, j1 = j0 + 1 < height ? j0 + 1 : j0;
  const r0 = 4 * j0 * width, r1 = 4 * j1 * width;
  const k00 = r0 + 4 * i0, k10 = r0 + 4 * i1, k01 = r1 + 4 * i0, k11 = r1 + 4 * i1;
  const w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
  for (let c = 0; c < 4; c++) {
    out[o + c] = w00 * data[k00 + c]! + w10 * data[k10 + c]! + w01 * data[k01 + c]! + w11 * data[k11 + c]!;
  }
}

/**
 * The image sampled bilinearly at the continuous point (x, y) (pixel centres at half
 * integers), clamped at the border; RGBA written to `out` (4 numbers, a new Float64Array by
 * default) and returned.
 */
export function sampleBilinear(image: Image2D, x: number, y: number, out: Float64Array = new Float64Array(4)): Float64Array {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new InvalidInputError('x', `must be a finite number, got ${String(x)}`, 'not-finite', { value: String(x) });
  if (typeof y !== 'number' || !Number.isFinite(y)) throw new InvalidInputError('y', `must be a finite number, got ${String(y)}`, 'not-finite', { value: String(y) });
  if (!(out instanceof Float64Array) || out.length < 4) throw new InvalidInputError('out', 'must be a Float64Array of at least 4 numbers');
  sampleBilinearRaw(image.data, image.width, image.height, x, y, out, 0);
  return out;
}
