import { P1, P2, P3, RECORD, SOLVE, solveCubic, solveTime, TABLE_PENDING, timeSlope, U1, U2 } from './bezierSegment';

/**
 * A segment's inverse table, s(tau) for the time solve of handles off the thirds
 * (bezierSegment.ts), after its record in a track that may need one: on each of PIECES pieces
 * of tau, the quintic Hermite interpolant of s and its first two derivatives at the piece's
 * ends, with a certificate (certifyPiece) that one Halley step from it lands within half an
 * ulp of the root everywhere on the piece. Where it does, a sample is the piece, one step,
 * and nothing else (oneStepTime): no residual test on the sample's path. Written when a
 * segment first solves for time (tableTime), not when its record is: a graph editor drawing a
 * track reads records only.
 */
export const TABLE = RECORD;

/**
 * The pieces, in 128ths of tau: 1, 1, 2, 2, 4, 6 from each end, eighths between. Narrow at
 * the ends, where s(tau) bends hardest (a handle short in time puts a zero of X', a
 * singularity of s(tau), just beyond the end); cells of 128 so that the piece of a tau is
 * one lookup, PIECE_OF_CELL[128 tau].
 */
const CELLS = 128;
const BREAK_CELLS = [0, 1, 2, 4, 6, 10, 16, 24, 32, 40, 48, 56, 64, 72, 80, 88, 96, 104, 112, 118, 122, 124, 126, 127, 128];
export const PIECES = BREAK_CELLS.length - 1;
/** tau at the pieces' ends, 0 .. 1 (exported for the tests). */
export const BREAKS = Float64Array.from(BREAK_CELLS, (c) => c / CELLS);
const PIECE_OF_CELL = Uint8Array.from({ length: CELLS + 1 }, (_, c) => (c === CELLS ? PIECES - 1 : BREAK_CELLS.findIndex((b) => b > c) - 1));
/** Six coefficients a piece, of dt^0 .. dt^5 with dt = tau - its start. */
const PIECE_SIZE = 6;
/** For each cell, its piece's start and the piece's offset in the table: two loads side by side, not one after the other. */
const CELL_START = Float64Array.from(PIECE_OF_CELL, (j) => BREAKS[j]!);
const CELL_PIECE = Int32Array.from(PIECE_OF_CELL, (j) => TABLE + PIECE_SIZE * j);
export const TABLE_SIZE = PIECES * PIECE_SIZE;

/** The record's offsets oneStepTime reads, as this module's own constants (track.ts: AT_TA says why). */
const AT_SOLVE = SOLVE, AT_P1 = P1, AT_P2 = P2, AT_P3 = P3;

/** SOLVE once the table is written: this bit, and bit j for each piece j the certificate covers. */
const CERTIFIED = 2 ** 24;

/**
 * s of the segment at offset o (SOLVE not 0) for tau in [0, 1] by one Halley step from its
 * table's piece, where the piece's certificate covers it; NaN where it does not, or the table
 * is not written yet: the caller then takes tableTime.
 */
export function oneStepTime(seg: Float64Array, o: number, tau: number): number {
  const cell = (tau * CELLS) | 0;
  if (((seg[o + AT_SOLVE]! >> PIECE_OF_CELL[cell]!) & 1) === 0) return NaN;
  const s = pieceAt(seg, o + CELL_PIECE[cell]!, tau - CELL_START[cell]!);
  const p1 = seg[o + AT_P1]!, p2 = seg[o + AT_P2]!, p3 = seg[o + AT_P3]!;
  // solveCubic's step (residual in Estrin's form, X', X''/2), with no test after it
  const r = (s * p1 - tau) + s * s * (p2 + s * p3);
  const d = p1 + s * (2 * p2 + 3 * p3 * s), h = p2 + 3 * p3 * s;
  return s - (r * d) / (d * d - r * h);
}

/** s of the segment at offset o (SOLVE not 0) for tau: solveCubic from the table's start, the table written first if it is not yet. */
export function tableTime(seg: Float64Array, o: number, tau: number): number {
  if (seg[o + SOLVE] === TABLE_PENDING) writeInverseTable(seg, o);
  return solveCubic(tau, seg[o + P1]!, seg[o + P2]!, seg[o + P3]!, tableStart(seg, o, tau));
}

/** s of the segment at offset o for tau in [0, 1]: tau itself where the handles sit at a third, else tableTime. */
export function segmentParameter(seg: Float64Array, o: number, tau: number): number {
  return seg[o + SOLVE] === 0 ? tau : tableTime(seg, o, tau);
}

/** The table's start for tau (written table): its piece at tau, kept within [0, 1] where solveCubic brackets the root. */
export function tableStart(seg: Float64Array, o: number, tau: number): number {
  const cell = (tau * CELLS) | 0;
  return Math.min(1, Math.max(0, pieceAt(seg, o + CELL_PIECE[cell]!, tau - CELL_START[cell]!)));
}

/** Whether piece j of the written table of the segment at offset o is certified (the tests read it). */
export function pieceCertified(seg: Float64Array, o: number, j: number): boolean {
  return ((seg[o + SOLVE]! >> j) & 1) === 1;
}

/** The piece at t at dt, Estrin's form: three products side by side, then two. */
function pieceAt(seg: Float64Array, t: number, dt: number): number {
  const dt2 = dt * dt;
  return (seg[t]! + dt * seg[t + 1]!) + dt2 * ((seg[t + 2]! + dt * seg[t + 3]!) + dt2 * (seg[t + 4]! + dt * seg[t + 5]!));
}

/** s, ds/dtau, d2s/dtau2 at the breaks, and a piece's quintic in w = dt / width, while a table is written. */
const NODES = new Float64Array(3 * (PIECES + 1));
const QUINTIC = new Float64Array(6);

/**
 * Fills segment o's table: at each break tau_j, s_j (solved from tau_j at construction),
 * ds/dtau = 1 / X' and d2s/dtau2 = -X'' / X'^3 (the inverse function's derivatives); on each
 * piece the quintic Hermite interpolant of those six numbers (error of order width^6: on
 * handles 0.1 to 0.5 of their interval long, 1e-10 typically, against 1e-7 for cubic pieces on
 * sixteenths), stored in dt; then each piece's certificate into SOLVE. Where the derivatives
 * are not finite (X' = 0 at a handle of dt 0) or would overshoot, the piece is the secant:
 * a poor start, which certifies nothing and leaves the solve to solveCubic's bracket.
 */
function writeInverseTable(seg: Float64Array, o: number): void {
  const u1 = seg[o + U1]!, u2 = seg[o + U2]!, p1 = seg[o + P1]!, p2 = seg[o + P2]!, p3 = seg[o + P3]!;
  for (let j = 0; j <= PIECES; j++) {
    const s = solveTime(BREAKS[j]!, u1, u2), d = timeSlope(s, u1, u2);
    NODES[3 * j] = s;
    NODES[3 * j + 1] = 1 / d;
    NODES[3 * j + 2] = -(2 * p2 + 6 * p3 * s) / (d * d * d);
  }
  let mask = 0;
  for (let j = 0, t = o + TABLE; j < PIECES; j++, t += PIECE_SIZE) {
    const width = BREAKS[j + 1]! - BREAKS[j]!;
    const s0 = NODES[3 * j]!, s1 = NODES[3 * j + 3]!, ds = s1 - s0;
    let m0 = NODES[3 * j + 1]! * width, m1 = NODES[3 * j + 4]! * width;
    let c0 = NODES[3 * j + 2]! * width * width, c1 = NODES[3 * j + 5]! * width * width;
    if (!(Number.isFinite(m0) && Number.isFinite(m1) && Number.isFinite(c0) && Number.isFinite(c1) && m0 <= 4 * ds && m1 <= 4 * ds)) {
      m0 = m1 = ds;
      c0 = c1 = 0;
    }
    // quintic Hermite on w in [0, 1]: s0 + m0 w + c0/2 w^2 + a3 w^3 + a4 w^4 + a5 w^5, where
    // e0, e1, e2 are what the first three terms miss of s1, m1, c1 at w = 1
    const e0 = ds - m0 - 0.5 * c0, e1 = m1 - m0 - c0, e2 = c1 - c0;
    QUINTIC[0] = s0;
    QUINTIC[1] = m0;
    QUINTIC[2] = 0.5 * c0;
    QUINTIC[3] = 10 * e0 - 4 * e1 + 0.5 * e2;
    QUINTIC[4] = -15 * e0 + 7 * e1 - e2;
    QUINTIC[5] = 6 * e0 - 3 * e1 + 0.5 * e2;
    for (let k = 0, scale = 1; k < PIECE_SIZE; k++, scale /= width) seg[t + k] = QUINTIC[k]! * scale;
    if (certifyPiece(QUINTIC, BREAKS[j]!, width, s0, s1, p1, p2, p3)) mask |= 1 << j;
  }
  seg[o + SOLVE] = CERTIFIED + mask;
}

/** How far from the root a start may lie for certifyPiece's bounds on X', X'' to hold. */
const REACH = 2 ** -20;
/** Half an ulp of numbers in [1/2, 1): the certified step's error, relative to s. */
const HALF_ULP = 2 ** -54;
const EPS = Number.EPSILON;
const SQUARE = new Float64Array(11), CUBE = new Float64Array(16), RESIDUAL = new Float64Array(16);

/**
 * Whether one Halley step from the piece p(w) = sum q_k w^k, w = (tau - tauA) / width on [0, 1],
 * lands within half an ulp of the root s(tau) at every tau of the piece (sA = s(tauA) >= 0,
 * sB = s(tauA + width)). A bound, not a sample: the residual R(w) = X(p(w)) - tau is a
 * polynomial (degree 15), bounded over [0, 1] by its Bernstein coefficients, plus its
 * coefficients' rounding; the start's error is then |e| <= |R| / min X' (mean value theorem,
 * X' over the reach of the piece); and Halley's step on the cubic has the exact error
 * e' = e^3 (a^2 - b - a b e) / (1 - a q), a = X''/(2 X'), b = p3 / X' at the start,
 * q = r / X' (from the Taylor expansion of the residual there). The runtime's rounding of
 * the piece is added to |e|. On the first piece (sA = 0) the test is relative: R(0) = 0, so
 * |e| <= w max|R / w| / min X' while s >= width w / max X'.
 */
export function certifyPiece(q: ArrayLike<number>, tauA: number, width: number, sA: number, sB: number,
  p1: number, p2: number, p3: number): boolean {
  for (let n = 0; n < 11; n++) {
    let sum = 0;
    for (let k = Math.max(0, n - 5); k <= Math.min(5, n); k++) sum += q[k]! * q[n - k]!;
    SQUARE[n] = sum;
  }
  for (let n = 0; n < 16; n++) {
    let sum = 0;
    for (let k = Math.max(0, n - 5); k <= Math.min(10, n); k++) sum += SQUARE[k]! * q[n - k]!;
    CUBE[n] = sum;
  }
  let size = tauA + width, startSize = 0;
  for (let k = 0; k < 16; k++) {
    const linear = k < 6 ? p1 * q[k]! : 0, square = k < 11 ? p2 * SQUARE[k]! : 0, cube = p3 * CUBE[k]!;
    RESIDUAL[k] = linear + square + cube;
    size += Math.abs(linear) + Math.abs(square) + Math.abs(cube);
    if (k < 6) startSize += Math.abs(q[k]!);
  }
  RESIDUAL[0]! -= tauA;
  RESIDUAL[1]! -= width;
  // each coefficient: a few dozen roundings of terms no larger than size
  const rounding = 64 * EPS * size;
  const lo = sA - REACH, hi = sB + REACH;
  const dMin = slopeRange(p1, p2, p3, lo, hi, -1), dMax = slopeRange(p1, p2, p3, lo, hi, 1);
  if (!(dMin > 0)) return false;
  const a = Math.max(Math.abs(p2 + 3 * p3 * lo), Math.abs(p2 + 3 * p3 * hi)) / dMin, b = Math.abs(p3) / dMin;
  if (sA > 0) {
    // the runtime's dt = tau - tauA rounds by eps tau, which moves the start by eps / X'
    const error = (bernsteinBound(RESIDUAL, 0) + rounding) / dMin + 8 * EPS * startSize + 2 * EPS / dMin;
    return error <= REACH && halleyFactor(error, a, b) * error ** 3 <= HALF_ULP * sA;
  }
  // first piece, relative to s: the start's rounding is at most 8 eps w sum |q_k| (q_0 = 0)
  const relative = ((bernsteinBound(RESIDUAL, 1) + rounding) / dMin + 8 * EPS * startSize) * dMax / width;
  const error = relative * sB;
  return error <= REACH && halleyFactor(error, a, b) * relative ** 3 * sB * sB <= HALF_ULP;
}

/** |e'| / |e|^3 bound for Halley's step with |e| <= error, |a| <= a, |b| <= b (certifyPiece); Infinity where the bound fails. */
function halleyFactor(error: number, a: number, b: number): number {
  const denominator = 1 - a * error * (1 + a * error + b * error * error);
  return denominator >= 0.5 ? (a * a + b + a * b * error) / denominator : Infinity;
}

/** The min (sign -1) or max (sign 1) of X'(s) = p1 + 2 p2 s + 3 p3 s^2 over [lo, hi]: at an end, or at the vertex inside. */
function slopeRange(p1: number, p2: number, p3: number, lo: number, hi: number, sign: number): number {
  let best = Math.max(sign * timeSlopeOf(p1, p2, p3, lo), sign * timeSlopeOf(p1, p2, p3, hi));
  const vertex = -p2 / (3 * p3);
  // p3 = 0: vertex infinite or NaN, outside
  if (vertex > lo && vertex < hi) best = Math.max(best, sign * timeSlopeOf(p1, p2, p3, vertex));
  return sign * best;
}

function timeSlopeOf(p1: number, p2: number, p3: number, s: number): number {
  return p1 + s * (2 * p2 + 3 * p3 * s);
}

/**
 * max |b_i| over the Bernstein coefficients of sum_{k >= from} c[k] w^(k - from) on [0, 1]
 * (degree 15 - from): b_i = sum_{k <= i} C(i, k) / C(n, k) c_k, and the polynomial lies in
 * their hull.
 */
function bernsteinBound(c: Float64Array, from: number): number {
  const n = 15 - from, factors = from === 0 ? TO_BERNSTEIN_15 : TO_BERNSTEIN_14;
  let bound = 0;
  for (let i = 0; i <= n; i++) {
    let b = 0;
    for (let k = 0; k <= i; k++) b += factors[16 * i + k]! * c[k + from]!;
    bound = Math.max(bound, Math.abs(b));
  }
  return bound;
}

/** C(i, k) / C(n, k) at 16 i + k, k <= i <= n: the monomial-to-Bernstein factors of degree n. */
function toBernstein(n: number): Float64Array {
  const factors = new Float64Array(256);
  for (let i = 0; i <= n; i++) {
    let ratio = 1;
    for (let k = 0; k <= i; k++) {
      factors[16 * i + k] = ratio;
      ratio *= (i - k) / (n - k);
    }
  }
  return factors;
}
const TO_BERNSTEIN_15 = toBernstein(15), TO_BERNSTEIN_14 = toBernstein(14);
