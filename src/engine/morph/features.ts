/**
 * Feature-based morphing (Beier and Neely, "Feature-Based Image Metamorphosis", SIGGRAPH
 * 1992; the chapter's "Morphing: feature based"). Each pair of lines, one in the target (the
 * picture being made) and one in the source, gives every target point X coordinates along
 * and across its target line,
 *   u = (X - P).(Q - P) / |Q - P|^2,   v = (X - P).perp(Q - P) / |Q - P|,   perp(x, y) = (-y, x),
 * and the point with the same coordinates about the source line,
 *   X_i = P' + u (Q' - P') + v perp(Q' - P') / |Q' - P'|.
 * Several pairs are blended by weight = (|Q - P|^p / (a + dist))^b, dist = |v| for 0 <= u <= 1,
 * else the distance from X to the nearer end point (the paper's section 3.3): the source point
 * is X + sum w_i (X_i - X) / sum w_i. a > 0 keeps the weight finite on a line (the paper's
 * "a near zero: pixels on the line go exactly where it goes"); b sets how fast influence falls
 * with distance (the paper: [0.5, 2]); p how much a longer line counts (the paper: [0, 1]).
 * The weights depend on the target lines only, so warps of two images to the same
 * (interpolated) lines share them: warpFeaturesInto does both warps and the cross-dissolve in
 * one pass over the pixels (morph.ts).
 */
import { InvalidInputError } from '../errors';
import { requireImage, requireOutImage, sampleBilinearRaw, type Image2D } from '../image';

/** A directed line from p to q in image coordinates (pixel centres at half integers). */
export interface FeatureLine {
  p: readonly [number, number];
  q: readonly [number, number];
}

/** Beier and Neely's weight parameters: weight = (length^p / (a + dist))^b. */
export interface FeatureOptions {
  a: number;
  b: number;
  p: number;
}

/** Per line in the target, stride TARGET_STRIDE: P, Q - P, 1 / |Q - P|^2, 1 / |Q - P|, |Q - P|^p, Q. */
const TARGET_STRIDE = 9;
/** Per line in a source, stride 6: P', Q' - P', perp(Q' - P') / |Q' - P'|. */
const SOURCE_STRIDE = 6;

function requirePoint(value: unknown, field: string): [number, number] {
  if (!value || typeof value !== 'object' || (value as ArrayLike<number>).length !== 2) {
    throw new InvalidInputError(field, 'must be a point [x, y]');
  }
  const p = value as ArrayLike<number>;
  for (let d = 0; d < 2; d++) {
    const v = p[d];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new InvalidInputError(field, `coordinate ${'xy'[d]} must be a finite number, got ${String(v)}`, 'not-finite', { value: String(v) });
    }
  }
  return [p[0]!, p[1]!];
}

/**
 * Throws unless `lines` is an array of FeatureLines with finite end points and a length > 0
 * (refusals name `${field}[i].p`, `${field}[i].q`, or `${field}[i]` for a zero-length line,
 * code 'zero-length'); with `count`, unless there are exactly that many.
 */
export function requireFeatureLines(lines: unknown, field: string, count?: number): ReadonlyArray<FeatureLine> {
  if (!Array.isArray(lines)) throw new InvalidInputError(field, 'must be an array of lines { p: [x, y], q: [x, y] }');
  if (count !== undefined && lines.length !== count) {
    throw new InvalidInputError(field, `must have as many lines as its partner (${count}), got ${lines.length}`, 'invalid', { needed: count, got: lines.length });
  }
  lines.forEach((line: unknown, i) => {
    if (!line || typeof line !== 'object') throw new InvalidInputError(`${field}[${i}]`, 'must be a line { p: [x, y], q: [x, y] }');
    const p = requirePoint((line as FeatureLine).p, `${field}[${i}].p`);
    const q = requirePoint((line as FeatureLine).q, `${field}[${i}].q`);
    if (p[0] === q[0] && p[1] === q[1]) throw new InvalidInputError(`${field}[${i}]`, 'must have a length > 0 (p and q are the same point)', 'zero-length');
  });
  return lines as ReadonlyArray<FeatureLine>;
}

/** Throws unless a > 0, b >= 0 and p >= 0 are finite (fields 'a', 'b', 'p'). */
export function requireFeatureOptions(options: unknown): FeatureOptions {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { a, b, p }');
  const o = options as FeatureOptions;
  for (const key of ['a', 'b', 'p'] as const) {
    const v = o[key];
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new InvalidInputError(key, `must be a finite number, got ${String(v)}`, 'not-finite', { value: String(v) });
    if (key === 'a' ? v <= 0 : v < 0) {
      throw new InvalidInputError(key, key === 'a' ? `must be > 0 (the weight is infinite on a line otherwise), got ${v}` : `must be >= 0, got ${v}`,
        'out-of-range', { min: 0, max: Infinity, value: v });
    }
  }
  return o;
}

/** The target lines' coefficients (checked lines), stride TARGET_STRIDE. */
export function packTargetLines(lines: ReadonlyArray<FeatureLine>, p: number, out = new Float64Array(lines.length * TARGET_STRIDE)): Float64Array {
  for (let i = 0; i < lines.length; i++) {
    const l = lines[i]!, o = i * TARGET_STRIDE;
    const dx = l.q[0] - l.p[0], dy = l.q[1] - l.p[1], len2 = dx * dx + dy * dy, len = Math.sqrt(len2);
    out[o] = l.p[0]; out[o + 1] = l.p[1]; out[o + 2] = dx; out[o + 3] = dy;
    out[o + 4] = 1 / len2; out[o + 5] = 1 / len; out[o + 6] = Math.pow(len, p);
    out[o + 7] = l.q[0]; out[o + 8] = l.q[1];
  }
  return out;
}

/** The source lines' coefficients (checked lines), stride SOURCE_STRIDE. */
export function packSourceLines(lines: ReadonlyArray<FeatureLine>, out = new Float64Array(lines.length * SOURCE_STRIDE)): Float64Array {
  for (let i = 0; i < lines.length; i++) {
    const l = lines[i]!, o = i * SOURCE_STRIDE;
    const dx = l.q[0] - l.p[0], dy = l.q[1] - l.p[1], len = Math.hypot(dx, dy);
    out[o] = l.p[0]; out[o + 1] = l.p[1]; out[o + 2] = dx; out[o + 3] = dy;
    out[o + 4] = -dy / len; out[o + 5] = dx / len;
  }
  return out;
}

/**
 * The whole part of b when b is a multiple of 1/2 in [0, 4], else -1. The weight
 * (lenP / (a + dist))^b is then whole powers of r times one square root, and for any other b
 * exp(b ln r) (within a few ulps of pow; r > 0 always): Math.pow costs ~100 ns a call here
 * (node 20), more than the rest of a pair, and the paper's range for b is [0.5, 2].
 */
function wholePart(b: number): number {
  return Number.isInteger(2 * b) && b <= 4 ? Math.floor(b) : -1;
}

/**
 * The core of the mapping for one target point: writes the source point for sources SA to
 * out[0..1] and, when SB is given, for sources SB to out[2..3]. No checks, no allocation.
 */
export function sourcePointsRaw(x: number, y: number, T: Float64Array, SA: Float64Array, SB: Float64Array | null,
                                n: number, a: number, b: number, out: Float64Array, whole = wholePart(b)): void {
  let wsum = 0, ax = 0, ay = 0, bx = 0, by = 0;
  const half = whole >= 0 && b !== whole;
  for (let i = 0, o = 0, s = 0; i < n; i++, o += TARGET_STRIDE, s += SOURCE_STRIDE) {
    const ex = x - T[o]!, ey = y - T[o + 1]!, dx = T[o + 2]!, dy = T[o + 3]!;
    const u = (ex * dx + ey * dy) * T[o + 4]!;
    const v = (ey * dx - ex * dy) * T[o + 5]!;          // (X - P).(-dy, dx) / |d|
    let dist: number;
    if (u < 0) dist = Math.sqrt(ex * ex + ey * ey);
    else if (u > 1) { const fx = x - T[o + 7]!, fy = y - T[o + 8]!; dist = Math.sqrt(fx * fx + fy * fy); }
    else dist = v < 0 ? -v : v;
    // (lenP / (a + dist))^b, wholePart's comment; by hand here: this loop is the morph's cost
    const r = T[o + 6]! / (a + dist);
    let w: number;
    if (whole < 0) w = Math.exp(b * Math.log(r));
    else {
      w = half ? Math.sqrt(r) : 1;
      for (let k = 0; k < whole; k++) w *= r;
    }
    wsum += w;
    // X_i - X, weighted
    ax += w * (SA[s]! + u * SA[s + 2]! + v * SA[s + 4]! - x);
    ay += w * (SA[s + 1]! + u * SA[s + 3]! + v * SA[s + 5]! - y);
    if (SB !== null) {
      bx += w * (SB[s]! + u * SB[s + 2]! + v * SB[s + 4]! - x);
      by += w * (SB[s + 1]! + u * SB[s + 3]! + v * SB[s + 5]! - y);
    }
  }
  const inv = wsum > 0 ? 1 / wsum : 0;                 // no lines: the identity
  out[0] = x + ax * inv; out[1] = y + ay * inv;
  if (SB !== null) { out[2] = x + bx * inv; out[3] = y + by * inv; }
}

/**
 * Beier and Neely's mapping: the point of the source that the target point (x, y) comes
 * from, for corresponding `target` and `source` lines (as many of each, none of zero length),
 * written to out[0..1] (a Float64Array of >= 2) and returned. No lines: (x, y) itself.
 */
export function featureSourcePoint(x: number, y: number, target: ReadonlyArray<FeatureLine>, source: ReadonlyArray<FeatureLine>,
                                   options: FeatureOptions, out: Float64Array = new Float64Array(2)): Float64Array {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new InvalidInputError('x', `must be a finite number, got ${String(x)}`, 'not-finite', { value: String(x) });
  if (typeof y !== 'number' || !Number.isFinite(y)) throw new InvalidInputError('y', `must be a finite number, got ${String(y)}`, 'not-finite', { value: String(y) });
  requireFeatureLines(target, 'target');
  requireFeatureLines(source, 'source', target.length);
  const { a, b, p } = requireFeatureOptions(options);
  if (!(out instanceof Float64Array) || out.length < 2) throw new InvalidInputError('out', 'must be a Float64Array of at least 2 numbers');
  sourcePointsRaw(x, y, packTargetLines(target, p), packSourceLines(source), null, target.length, a, b, out);
  return out;
}

/**
 * The one pass over the pixels both warps share: every pixel centre X of `out` gets
 * (1 - t) A(X_A) + t B(X_B), X_A and X_B the source points for SA and SB (bilinear, clamped
 * at the border); with B null, A(X_A). Images and out of one size; checked by the callers.
 * A row at a time, line by line across the row (sourcePointsRaw's sums, the loops swapped):
 * along a row u and v are linear in x, u = u_0 + i du, v = v_0 + i dv, and so is each
 * coordinate of X_i - X (c_0 + i c_1, set up once a row and line); the line's numbers stay in
 * registers, the sums wait in five row buffers (module scratch), and the two samples and the
 * blend are one loop over the row (dissolveRow).
 */
export function warpFeaturesInto(A: Image2D, SA: Float64Array, B: Image2D | null, SB: Float64Array | null, T: Float64Array,
                                 n: number, a: number, b: number, t: number, out: Image2D): Image2D {
  const w = out.width, h = out.height, dst = out.data;
  const both = B !== null && SB !== null;
  const whole = wholePart(b), half = whole >= 0 && b !== whole;
  const rows = rowScratch(w), { ws, ax, ay, bx, by } = rows;
  for (let j = 0; j < h; j++) {
    const y = j + 0.5;
    ws.fill(0, 0, w); ax.fill(0, 0, w); ay.fill(0, 0, w); bx.fill(0, 0, w); by.fill(0, 0, w);
    for (let l = 0, o = 0, q = 0; l < n; l++, o += TARGET_STRIDE, q += SOURCE_STRIDE) {
      const px = T[o]!, dx = T[o + 2]!, dy = T[o + 3]!, inv2 = T[o + 4]!, inv1 = T[o + 5]!, lenP = T[o + 6]!, qx = T[o + 7]!;
      const ey = y - T[o + 1]!, fy = y - T[o + 8]!, ey2 = ey * ey, fy2 = fy * fy;
      const e0 = 0.5 - px, u0 = (e0 * dx + ey * dy) * inv2, du = dx * inv2, v0 = (ey * dx - e0 * dy) * inv1, dv = -dy * inv1;
      // X_i - X = S' + u (S'q - S'p) + v n' - X is linear along the row too: c0 + i c1 for each coordinate
      const sadx = SA[q + 2]!, sady = SA[q + 3]!, sanx = SA[q + 4]!, sany = SA[q + 5]!;
      const ax0 = SA[q]! + u0 * sadx + v0 * sanx - 0.5, ax1 = du * sadx + dv * sanx - 1;
      const ay0 = SA[q + 1]! + u0 * sady + v0 * sany - y, ay1 = du * sady + dv * sany;
      let bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
      if (both) {
        const sbdx = SB[q + 2]!, sbdy = SB[q + 3]!, sbnx = SB[q + 4]!, sbny = SB[q + 5]!;
        bx0 = SB[q]! + u0 * sbdx + v0 * sbnx - 0.5; bx1 = du * sbdx + dv * sbnx - 1;
        by0 = SB[q + 1]! + u0 * sbdy + v0 * sbny - y; by1 = du * sbdy + dv * sbny;
      }
      for (let i = 0; i < w; i++) {
        const u = u0 + i * du;
        let dist: number;
        if (u < 0) { const ex = i + e0; dist = Math.sqrt(ex * ex + ey2); }
        else if (u > 1) { const fx = i + 0.5 - qx; dist = Math.sqrt(fx * fx + fy2); }
        else { const v = v0 + i * dv; dist = v < 0 ? -v : v; }
        const r = lenP / (a + dist);
        let wt: number;
        if (whole === 1) wt = half ? r * Math.sqrt(r) : r;
        else if (whole === 2) wt = half ? r * r * Math.sqrt(r) : r * r;
        else if (whole < 0) wt = Math.exp(b * Math.log(r));
        else {
          wt = half ? Math.sqrt(r) : 1;
          for (let k = 0; k < whole; k++) wt *= r;
        }
        ws[i] += wt;
        ax[i] += wt * (ax0 + i * ax1);
        ay[i] += wt * (ay0 + i * ay1);
        if (both) {
          bx[i] += wt * (bx0 + i * bx1);
          by[i] += wt * (by0 + i * by1);
        }
      }
    }
    const row = 4 * j * w;
    if (both) dissolveRow(A, B, rows, w, y, t, dst, row);
    else {
      for (let i = 0; i < w; i++) {
        const sum = ws[i]!, inv = sum > 0 ? 1 / sum : 0;         // no lines: the identity
        sampleBilinearRaw(A.data, A.width, A.height, i + 0.5 + ax[i]! * inv, y + ay[i]! * inv, dst, row + 4 * i);
      }
    }
  }
  return out;
}

interface RowSums { ws: Float64Array; ax: Float64Array; ay: Float64Array; bx: Float64Array; by: Float64Array }
let rowSums: RowSums = { ws: new Float64Array(0), ax: new Float64Array(0), ay: new Float64Array(0), bx: new Float64Array(0), by: new Float64Array(0) };

/** The five row buffers of warpFeaturesInto (module scratch, grown to the widest row met). */
function rowScratch(w: number): RowSums {
  if (rowSums.ws.length < w) {
    rowSums = { ws: new Float64Array(w), ax: new Float64Array(w), ay: new Float64Array(w), bx: new Float64Array(w), by: new Float64Array(w) };
  }
  return rowSums;
}

/**
 * One row of the morph: dst pixel i = (1 - t) A(X_A) + t B(X_B), both sampled bilinearly
 * (sampleBilinearRaw's arithmetic, written out here so the two samples and the blend share
 * one pass and no scratch pixel).
 */
function dissolveRow(A: Image2D, B: Image2D, rows: RowSums, w: number, y: number, t: number, dst: Float32Array, row: number): void {
  const { ws, ax, ay, bx, by } = rows, s = 1 - t, W = A.width, H = A.height, da = A.data, db = B.data;
  const maxX = W - 1, maxY = H - 1;
  for (let i = 0; i < w; i++) {
    const sum = ws[i]!, inv = sum > 0 ? 1 / sum : 0, x = i + 0.5;   // no lines: the identity
    let fx = x + ax[i]! * inv - 0.5, fy = y + ay[i]! * inv - 0.5;
    fx = fx > 0 ? (fx < maxX ? fx : maxX) : 0; fy = fy > 0 ? (fy < maxY ? fy : maxY) : 0;
    let gx = x + bx[i]! * inv - 0.5, gy = y + by[i]! * inv - 0.5;
    gx = gx > 0 ? (gx < maxX ? gx : maxX) : 0; gy = gy > 0 ? (gy < maxY ? gy : maxY) : 0;
    // fx, fy >= 0: | 0 is the floor
    const ia = fx | 0, ja = fy | 0, ib = gx | 0, jb = gy | 0;
    const tax = fx - ia, tay = fy - ja, tbx = gx - ib, tby = gy - jb;
    const a00 = 4 * (ja * W + ia), a10 = ia < maxX ? a00 + 4 : a00, a01 = ja < maxY ? a00 + 4 * W : a00, a11 = a01 + (a10 - a00);
    const b00 = 4 * (jb * W + ib), b10 = ib < maxX ? b00 + 4 : b00, b01 = jb < maxY ? b00 + 4 * W : b00, b11 = b01 + (b10 - b00);
    const wa00 = s * (1 - tax) * (1 - tay), wa10 = s * tax * (1 - tay), wa01 = s * (1 - tax) * tay, wa11 = s * tax * tay;
    const wb00 = t * (1 - tbx) * (1 - tby), wb10 = t * tbx * (1 - tby), wb01 = t * (1 - tbx) * tby, wb11 = t * tbx * tby;
    const k = row + 4 * i;
    for (let c = 0; c < 4; c++) {
      dst[k + c] = wa00 * da[a00 + c]! + wa10 * da[a10 + c]! + wa01 * da[a01 + c]! + wa11 * da[a11 + c]!
        + wb00 * db[b00 + c]! + wb10 * db[b10 + c]! + wb01 * db[b01 + c]! + wb11 * db[b11 + c]!;
    }
  }
}

/**
 * The image warped so that what lies along each `source` line ends along its `target`
 * line: every output pixel centre X samples the image (bilinear, clamped at the border) at
 * featureSourcePoint(X, target, source). `out` is an image of the same size (not `image`).
 */
export function warpImageByFeatures(image: Image2D, source: ReadonlyArray<FeatureLine>, target: ReadonlyArray<FeatureLine>,
                                    options: FeatureOptions, out: Image2D): Image2D {
  requireImage(image, 'image');
  requireFeatureLines(source, 'source');
  requireFeatureLines(target, 'target', source.length);
  const { a, b, p } = requireFeatureOptions(options);
  requireOutImage(out, image.width, image.height);
  if (out.data === image.data) throw new InvalidInputError('out', 'must not be the input image (every pixel reads from anywhere in it)');
  return warpFeaturesInto(image, packSourceLines(source), null, null, packTargetLines(target, p), target.length, a, b, 0, out);
}
