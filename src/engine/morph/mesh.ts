/**
 * Mesh warping in two passes (Smythe, "A Two-Pass Mesh Warping Algorithm for Object
 * Transformation and Image Interpolation", ILM 1990; Wolberg, Digital Image Warping, 7.5;
 * the chapter's "Morphing"). Two grids of (cols+1)(rows+1) points, `from` over the content
 * as it is and `to` where it should end, point (i, j) at 2 (j (cols+1) + i), border points
 * on their border. Grid lines are uniform Catmull-Rom curves through the points, in the point
 * index, with reflected end points P_-1 = 2 P_0 - P_1 (so a row of evenly spaced points is a
 * straight, evenly parameterized line).
 *
 * Pass 1 (x): the auxiliary grid takes x from `to` and y from `from`. Each vertical grid
 * curve of `from` and its partner in the auxiliary grid have the same y(s), so they cross a
 * pixel row's centre line at the same parameter s: x_from(s) and x_aux(s) are where that row
 * has to be taken from and put to. Pass 2 (y): the same down each pixel column, between the
 * horizontal curves of the auxiliary grid and of `to` (they share x(s)).
 * In each pass the crossings on a scan line are joined by the uniform Catmull-Rom curve through
 * them (in the curve index), which gives the map F from output to input positions; output
 * pixel [c, c+1) is the mean of the input scan line, read as a step function (each pixel
 * constant on its cell, the border pixels continued outside), over [F(c), F(c+1)]: resampling
 * by area (Fant 1986), exactly (a running sum of whole pixels plus the part of one), so no holes when stretching and no aliasing when
 * compressing. Equal grids make F the identity and give the image back.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints } from '../mesh';
import { requireImage, requireOutImage, type Image2D } from '../image';

/** Throws unless grid is [cols, rows], whole numbers in [1, 1024] (fields 'grid[0]', 'grid[1]'); returns it. */
export function requireGridSize(grid: unknown): [number, number] {
  if (!Array.isArray(grid) || grid.length !== 2) throw new InvalidInputError('grid', 'must be [cols, rows]');
  for (let d = 0; d < 2; d++) {
    const v = grid[d] as unknown;
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > 1024) {
      throw new InvalidInputError(`grid[${d}]`, `must be a whole number in [1, 1024], got ${String(v)}`, 'out-of-range', { min: 1, max: 1024, value: String(v) });
    }
  }
  return grid as [number, number];
}

/**
 * Throws unless `points` is a mesh-warp grid over a width x height image: a Float64Array of
 * 2 (cols+1)(rows+1) finite numbers, the first and last column at x = 0 and x = width, the
 * first and last row at y = 0 and y = height, x strictly increasing along every row and y
 * down every column. The field named is `field`, the point at fault in the message.
 */
export function requireMeshGrid(points: unknown, grid: [number, number], width: number, height: number, field: string): Float64Array {
  const [cols, rows] = grid, nx = cols + 1, count = nx * (rows + 1);
  requireFlatPoints(points, 2, field);
  const g = points as Float64Array;
  if (g.length !== 2 * count) {
    throw new InvalidInputError(field, `must hold 2 x (${cols} + 1) x (${rows} + 1) = ${2 * count} numbers for a ${cols} x ${rows} grid, got ${g.length}`,
      'invalid', { needed: 2 * count, got: g.length });
  }
  for (let j = 0; j <= rows; j++) {
    for (let i = 0; i <= cols; i++) {
      const k = 2 * (j * nx + i), x = g[k]!, y = g[k + 1]!;
      const where = `point (${i}, ${j})`;
      if ((i === 0 && x !== 0) || (i === cols && x !== width)) throw new InvalidInputError(field, `${where} must lie on the ${i === 0 ? 'left' : 'right'} border, x = ${i === 0 ? 0 : width}, got ${x}`);
      if ((j === 0 && y !== 0) || (j === rows && y !== height)) throw new InvalidInputError(field, `${where} must lie on the ${j === 0 ? 'top' : 'bottom'} border, y = ${j === 0 ? 0 : height}, got ${y}`);
      if (i > 0 && !(x > g[k - 2]!)) throw new InvalidInputError(field, `${where}: x must increase along the row (left neighbour at ${g[k - 2]}, got ${x})`);
      if (j > 0 && !(y > g[k - 2 * nx + 1]!)) throw new InvalidInputError(field, `${where}: y must increase down the column (neighbour above at ${g[k - 2 * nx + 1]}, got ${y})`);
    }
  }
  return g;
}

/** The evenly spaced grid over a width x height image: point (i, j) at (width i / cols, height j / rows). */
export function uniformMeshGrid(grid: [number, number], width: number, height: number): Float64Array {
  const [cols, rows] = requireGridSize(grid), out = new Float64Array(2 * (cols + 1) * (rows + 1));
  for (let j = 0; j <= rows; j++) {
    for (let i = 0; i <= cols; i++) {
      const k = 2 * (j * (cols + 1) + i);
      out[k] = i === cols ? width : (width * i) / cols;
      out[k + 1] = j === rows ? height : (height * j) / rows;
    }
  }
  return out;
}

/**
 * Uniform Catmull-Rom segment k (of n) through v[off + m stride], m = 0..n, as the cubic
 * c0 + c1 s + c2 s^2 + c3 s^3, s in [0, 1]: the matrix form
 *   P(s) = 1/2 [1 s s^2 s^3] [[0 2 0 0] [-1 0 1 0] [2 -5 4 -1] [-1 3 -3 1]] [P_k-1 P_k P_k+1 P_k+2]^T
 * with the end points reflected, P_-1 = 2 P_0 - P_1 and P_n+1 = 2 P_n - P_n-1.
 */
export function crCoefficients(v: Float64Array, off: number, stride: number, n: number, k: number, out: Float64Array, o: number): void {
  const p1 = v[off + k * stride]!, p2 = v[off + (k + 1) * stride]!;
  const p0 = k > 0 ? v[off + (k - 1) * stride]! : 2 * p1 - p2;
  const p3 = k + 1 < n ? v[off + (k + 2) * stride]! : 2 * p2 - p1;
  out[o] = p1;
  out[o + 1] = 0.5 * (p2 - p0);
  out[o + 2] = 0.5 * (2 * p0 - 5 * p1 + 4 * p2 - p3);
  out[o + 3] = 0.5 * (-p0 + 3 * p1 - 3 * p2 + p3);
}

export function cubicAt(c: Float64Array, o: number, s: number): number {
  return c[o]! + s * (c[o + 1]! + s * (c[o + 2]! + s * c[o + 3]!));
}

/**
 * The s in [0, 1] where the cubic at c[o..o+3] equals `target`, for a cubic that starts at or
 * below it and ends at or above it (clamped to 0 or 1 otherwise): Newton steps kept inside
 * a shrinking bracket, bisection when a step would leave it.
 */
export function solveCubic(c: Float64Array, o: number, target: number): number {
  const c0 = c[o]! - target, c1 = c[o + 1]!, c2 = c[o + 2]!, c3 = c[o + 3]!;
  const f0 = c0, f1 = c0 + c1 + c2 + c3;
  if (f0 >= 0) return 0;
  if (f1 <= 0) return 1;
  let lo = 0, hi = 1, s = -f0 / (f1 - f0);
  for (let it = 0; it < 60; it++) {
    const f = c0 + s * (c1 + s * (c2 + s * c3));
    if (f === 0) return s;
    if (f < 0) lo = s; else hi = s;
    const d = c1 + s * (2 * c2 + 3 * s * c3);
    let next = s - f / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (Math.abs(next - s) < 1e-14 || hi - lo < 1e-14) return next;
    s = next;
  }
  return s;
}

const unit = (v: number): number => (v > 0 ? (v < 1 ? v : 1) : 0);

/** Scratch reused between calls (grown as needed): no allocation per scan line or pixel. */
const scratch = {
  image: new Float32Array(0),
  cross: new Float64Array(0), lineCoef: new Float64Array(0), segment: new Int32Array(0),
};
function grow<T extends Float32Array | Float64Array | Int32Array>(a: T, n: number, make: (n: number) => T): T {
  return a.length >= n ? a : make(n);
}

/**
 * Where each of the C grid curves (E segments each, 12 numbers a segment as passCurves lays
 * them) crosses the line at `at` (a coordinate across the lines): out[o + 2c] is the position
 * along the line in the input, out[o + 2c + 1] in the output. `segment` (C numbers) is where
 * each curve's search starts and is left at the segment found (curves are monotone across the
 * lines, so a caller walking the lines in order walks on); zeros start from the first segment.
 */
export function crossLine(curves: Float64Array, C: number, E: number, at: number, segment: Int32Array, out: Float64Array, o: number): void {
  for (let c = 0; c < C; c++) {
    let e = segment[c]!;
    while (e < E - 1 && curves[12 * (c * E + e + 1)]! <= at) e++;
    segment[c] = e;
    const k = 12 * (c * E + e), u = solveCubic(curves, k, at);
    out[o + 2 * c] = cubicAt(curves, k + 4, u);
    out[o + 2 * c + 1] = cubicAt(curves, k + 8, u);
  }
}

/** crossLine for every scan line L = 0..lines-1 at its centre L + 1/2: 2C numbers a line, from out[2 C L]. */
function crossLines(curves: Float64Array, C: number, E: number, lines: number, out: Float64Array): Float64Array {
  scratch.segment = grow(scratch.segment, C, (m) => new Int32Array(m));
  const seg = scratch.segment;
  seg.fill(0, 0, C);
  for (let L = 0; L < lines; L++) crossLine(curves, C, E, L + 0.5, seg, out, 2 * C * L);
  return out;
}

/**
 * One pass. The image lines (count `lines`, each of n pixels; pixel q of line L at
 * L lineStride + q pixelStride) are crossed by C grid curves of E segments each; curve c,
 * segment e has three cubics at curveCoef[12 (c E + e)]: the coordinate across the lines (to
 * find where the curve crosses line L's centre), the position along the line in the input
 * and in the output.
 */
function pass(src: Float32Array, dst: Float32Array, lines: number, n: number, pixelStride: number, lineStride: number,
              curveCoef: Float64Array, C: number, E: number): void {
  const s = scratch;
  s.cross = grow(s.cross, 2 * C * lines, (m) => new Float64Array(m));
  s.lineCoef = grow(s.lineCoef, 8 * C, (m) => new Float64Array(m));
  const { cross, lineCoef: lc } = s;
  // where each grid curve crosses each line: input and output positions, interleaved
  crossLines(curveCoef, C, E, lines, cross);
  for (let L = 0; L < lines; L++) {
    const base = L * lineStride, xo = 2 * C * L;
    // the Catmull-Rom curves through the crossings, in the curve index: output x_d(k), input x_s(k)
    for (let k = 0; k < C - 1; k++) {
      crCoefficients(cross, xo + 1, 2, C - 1, k, lc, 8 * k);
      crCoefficients(cross, xo, 2, C - 1, k, lc, 8 * k + 4);
    }
    // F at every output pixel boundary b = 0..n (Newton on the segment's cubic, kept in a
    // bracket), the integral of the input step function up to F(b), and output pixel
    // b - 1 as the mean over [F(b - 1), F(b)] (either order; a point where the interval vanishes)
    let k = 0, o = 0, s = 0, s1 = 0, s2 = 0, known = 0, m2 = 2 * Math.abs(lc[2]!) + 6 * Math.abs(lc[3]!), x0 = 0, a0 = 0, a1 = 0, a2 = 0, a3 = 0;
    let d0 = lc[0]!, d1 = lc[1]!, d2 = lc[2]!, d3 = lc[3]!, e0 = lc[4]!, e1 = lc[5]!, e2 = lc[6]!, e3 = lc[7]!;
    const last = base + (n - 1) * pixelStride;
    let q = 0, i0 = 0, i1 = 0, i2 = 0, i3 = 0;
    for (let b = 0; b <= n; b++) {
      if (k < C - 2 && cross[xo + 2 * k + 3]! <= b) {
        do k++; while (k < C - 2 && cross[xo + 2 * k + 3]! <= b);
        o = 8 * k; s = 0;
        d0 = lc[o]!; d1 = lc[o + 1]!; d2 = lc[o + 2]!; d3 = lc[o + 3]!;
        e0 = lc[o + 4]!; e1 = lc[o + 5]!; e2 = lc[o + 6]!; e3 = lc[o + 7]!;
        m2 = 2 * Math.abs(d2) + 6 * Math.abs(d3); known = 0;
      }
      // solve d(s) = b on [0, 1]. The start: s(b) extrapolated from this segment's last three
      // boundaries (quadratic; fewer at a segment's start, the chord's guess for the first),
      // then Newton in a bracket. A Newton step from residual f leaves about M2 f^2 / (2 d'^2),
      // M2 = 2|d2| + 6|d3| bounding d'' on the segment: below the tolerance it is taken unchecked.
      const g0 = d0 - b, g1 = g0 + d1 + d2 + d3;
      if (g0 >= 0) { s = 0; known = 0; }
      else if (g1 <= 0) { s = 1; known = 0; }
      else {
        const s0 = s;
        s = known >= 3 ? 3 * (s - s1) + s2 : known === 2 ? 2 * s - s1 : -g0 / (g1 - g0);
        if (!(s > 0 && s < 1)) s = -g0 / (g1 - g0);
        let lo = 0, hi = 1;
        for (let it = 0; it < 60; it++) {
          const f = g0 + s * (d1 + s * (d2 + s * d3));
          if (f < 1e-9 && f > -1e-9) break;          // 1e-9 of a pixel: far below a Float32 value's step
          if (f < 0) lo = s; else hi = s;
          const inv = 1 / (d1 + s * (2 * d2 + 3 * s * d3));
          let next = s - f * inv;
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          else if (m2 * f * f * inv * inv < 2e-9) { s = next; break; }
          const step = next - s;
          s = next;
          if ((step < 1e-14 && step > -1e-14) || hi - lo < 1e-14) break;
        }
        s2 = s1; s1 = s0; known++;
      }
      const x = e0 + s * (e1 + s * (e2 + s * e3));
      // the integral of the input step function from 0 to x: whole pixels [0, q) summed in i0..i3
      // (the cursor q walks to x's pixel, either way), then the part of pixel q below x
      let c0: number, c1: number, c2: number, c3: number;
      if (x <= 0) {
        c0 = x * src[base]!; c1 = x * src[base + 1]!; c2 = x * src[base + 2]!; c3 = x * src[base + 3]!;
      } else {
        const to = x < n ? x | 0 : n;                 // 0 < x < n: x | 0 is its floor
        while (q < to) { const pk = base + q * pixelStride; i0 += src[pk]!; i1 += src[pk + 1]!; i2 += src[pk + 2]!; i3 += src[pk + 3]!; q++; }
        while (q > to) { q--; const pk = base + q * pixelStride; i0 -= src[pk]!; i1 -= src[pk + 1]!; i2 -= src[pk + 2]!; i3 -= src[pk + 3]!; }
        const pk = to < n ? base + to * pixelStride : last, f = x - to;
        c0 = i0 + f * src[pk]!; c1 = i1 + f * src[pk + 1]!; c2 = i2 + f * src[pk + 2]!; c3 = i3 + f * src[pk + 3]!;
      }
      if (b > 0) {
        const w = x - x0, d = base + (b - 1) * pixelStride;
        if (w > 1e-9 || w < -1e-9) {
          // a difference of sums can round a hair outside [0, 1]: clamp (values stay valid input)
          const inv = 1 / w;
          dst[d] = unit((c0 - a0) * inv); dst[d + 1] = unit((c1 - a1) * inv); dst[d + 2] = unit((c2 - a2) * inv); dst[d + 3] = unit((c3 - a3) * inv);
        } else {
          const at = Math.min(n - 1, Math.max(0, Math.floor(x0))), pk = base + at * pixelStride;
          dst[d] = src[pk]!; dst[d + 1] = src[pk + 1]!; dst[d + 2] = src[pk + 2]!; dst[d + 3] = src[pk + 3]!;
        }
      }
      x0 = x; a0 = c0; a1 = c1; a2 = c2; a3 = c3;
    }
  }
}

/**
 * The image warped so that content on the `from` grid ends on the `to` grid (Smythe's two
 * passes, x then y, through the auxiliary grid: x of `to`, y of `from`); written to `out`, an
 * image of the same size (it may be `image` itself). Grids as requireMeshGrid checks them.
 */
export function warpImageByMesh(image: Image2D, from: Float64Array, to: Float64Array, grid: [cols: number, rows: number],
                                out: Image2D): Image2D {
  requireImage(image, 'image');
  const [cols, rows] = requireGridSize(grid);
  const { width: W, height: H } = image;
  requireMeshGrid(from, grid, W, H, 'from');
  requireMeshGrid(to, grid, W, H, 'to');
  requireOutImage(out, W, H);
  return warpMeshRaw(image, from, to, cols, rows, out);
}

/**
 * The grid curves of the two passes, 12 numbers a segment (three cubics: across the scan lines,
 * along them in the input, along them in the output; see pass). v: the vertical curves
 * i = 0..cols of `rows` segments (across = y of from, input = x of from, output = x of to);
 * h: the horizontal curves j = 0..rows of `cols` segments (across = x of to, the auxiliary
 * grid's and to's; input = y of from, the auxiliary grid's; output = y of to).
 */
export function passCurves(from: Float64Array, to: Float64Array, cols: number, rows: number): { v: Float64Array; h: Float64Array } {
  const nx = cols + 1;
  const v = new Float64Array(12 * nx * rows);
  for (let i = 0; i <= cols; i++) {
    for (let j = 0; j < rows; j++) {
      const o = 12 * (i * rows + j), stride = 2 * nx;
      crCoefficients(from, 2 * i + 1, stride, rows, j, v, o);
      crCoefficients(from, 2 * i, stride, rows, j, v, o + 4);
      crCoefficients(to, 2 * i, stride, rows, j, v, o + 8);
    }
  }
  const h = new Float64Array(12 * (rows + 1) * cols);
  for (let j = 0; j <= rows; j++) {
    for (let i = 0; i < cols; i++) {
      const o = 12 * (j * cols + i), off = 2 * j * nx;
      crCoefficients(to, off, 2, cols, i, h, o);
      crCoefficients(from, off + 1, 2, cols, i, h, o + 4);
      crCoefficients(to, off + 1, 2, cols, i, h, o + 8);
    }
  }
  return { v, h };
}

/** warpImageByMesh without the checks (morph.ts checks once and warps twice). */
export function warpMeshRaw(image: Image2D, from: Float64Array, to: Float64Array, cols: number, rows: number, out: Image2D): Image2D {
  const { width: W, height: H } = image, nx = cols + 1;
  scratch.image = grow(scratch.image, 4 * W * H, (m) => new Float32Array(m));
  const mid = scratch.image;
  const { v, h } = passCurves(from, to, cols, rows);
  pass(image.data, mid, H, W, 4, 4 * W, v, nx, rows);
  pass(mid, out.data, W, H, 4 * W, 4, h, rows + 1, cols);
  return out;
}

/**
 * The two passes' scan-line maps as tables (what a renderer needs to do the passes itself, as
 * morphGl.ts does on the GPU): x, for each pixel row L = 0..height-1, where the cols + 1
 * vertical curves cross its centre line, 2 numbers a curve (input x, output x), 2 (cols + 1)
 * a row; y, for each pixel column of the intermediate image, where the rows + 1 horizontal
 * curves cross it (input y, output y). On each line the map from output to input is the
 * uniform Catmull-Rom curve through these pairs in the curve index, ends reflected, as
 * warpImageByMesh resamples it. Grids as requireMeshGrid checks them.
 */
export function meshPassCrossings(from: Float64Array, to: Float64Array, grid: [cols: number, rows: number], width: number, height: number): { x: Float64Array; y: Float64Array } {
  const [cols, rows] = requireGridSize(grid);
  requireMeshGrid(from, grid, width, height, 'from');
  requireMeshGrid(to, grid, width, height, 'to');
  const { v, h } = passCurves(from, to, cols, rows);
  return {
    x: crossLines(v, cols + 1, rows, height, new Float64Array(2 * (cols + 1) * height)),
    y: crossLines(h, rows + 1, cols, width, new Float64Array(2 * (rows + 1) * width)),
  };
}
