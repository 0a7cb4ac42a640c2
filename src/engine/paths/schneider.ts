/**
 * Schneider's fit of digitized points by piecewise cubic Bezier curves ("An Algorithm for
 * Automatically Fitting Digitized Curves", Graphics Gems, 1990): over a run of samples,
 * chord-length parameters u_i, end tangents estimated from the samples, the two handle
 * lengths by least squares; if the worst |Q(u_i) - P_i| is within the tolerance the cubic is
 * kept, if it is within 4x some Newton-Raphson steps move each u_i to the nearest point of Q
 * and the fit is redone, else the run is split at its worst sample with the tangent there
 * shared by both halves (so the joins are G1). The worst |Q(u_i) - P_i| bounds the distance
 * from each sample to the curve from above.
 */

/** Run [first, last] of flat samples `p` fitted into `out` (control points B1, B2, B3 of each cubic; B0 pushed by the caller). */
export function fitBezierRuns(p: Float64Array, tolerance: number, out: number[], keys: number[], hints: Float64Array): void {
  const n = p.length / 3;
  const left = tangentFrom(p, 0, 1, n), right = tangentFrom(p, n - 1, -1, n);
  out.push(p[0]!, p[1]!, p[2]!);
  keys.push(0);
  fitCubic(p, 0, n - 1, left, right, tolerance * tolerance, out, keys, hints);
}

/** Unit vector from sample i towards the first sample that differs from it, stepping by `step`; (0, 0, 0) if none does. */
function tangentFrom(p: Float64Array, i: number, step: number, n: number): [number, number, number] {
  for (let j = i + step; j >= 0 && j < n; j += step) {
    const x = p[3 * j]! - p[3 * i]!, y = p[3 * j + 1]! - p[3 * i + 1]!, z = p[3 * j + 2]! - p[3 * i + 2]!;
    const l = Math.hypot(x, y, z);
    if (l > 0) return [x / l, y / l, z / l];
  }
  return [0, 0, 0];
}

function centerTangent(p: Float64Array, i: number, n: number): [number, number, number] {
  const x = p[3 * (i - 1)]! - p[3 * (i + 1)]!, y = p[3 * (i - 1) + 1]! - p[3 * (i + 1) + 1]!, z = p[3 * (i - 1) + 2]! - p[3 * (i + 1) + 2]!;
  const l = Math.hypot(x, y, z);
  if (l > 0) return [x / l, y / l, z / l];
  return tangentFrom(p, i, -1, n);
}

function fitCubic(p: Float64Array, first: number, last: number, t1: number[], t2: number[], tol2: number,
  out: number[], keys: number[], hints: Float64Array): void {
  const bez = new Float64Array(12);
  if (last - first === 1) {
    const d = dist(p, first, last) / 3;
    setEnds(bez, p, first, last, t1, t2, d, d);
    emit(bez, last, out, keys);
    return;
  }
  let u = chordParameters(p, first, last);
  generate(p, first, last, u, t1, t2, bez);
  let [error, split] = maxError(p, first, last, bez, u);
  if (error <= tol2) { keepHints(hints, first, u); emit(bez, last, out, keys); return; }
  if (error <= 4 * tol2) {
    for (let k = 0; k < 20; k++) {
      u = reparameterize(p, first, u, bez);
      generate(p, first, last, u, t1, t2, bez);
      [error, split] = maxError(p, first, last, bez, u);
      if (error <= tol2) { keepHints(hints, first, u); emit(bez, last, out, keys); return; }
    }
  }
  const center = centerTangent(p, split, p.length / 3);
  fitCubic(p, first, split, t1, center, tol2, out, keys, hints);
  fitCubic(p, split, last, [-center[0], -center[1], -center[2]], t2, tol2, out, keys, hints);
}

function keepHints(hints: Float64Array, first: number, u: Float64Array): void {
  for (let i = 0; i < u.length; i++) hints[first + i] = u[i]!;
}

function emit(bez: Float64Array, last: number, out: number[], keys: number[]): void {
  for (let k = 3; k < 12; k++) out.push(bez[k]!);
  keys.push(last);
}

function dist(p: Float64Array, a: number, b: number): number {
  return Math.hypot(p[3 * b]! - p[3 * a]!, p[3 * b + 1]! - p[3 * a + 1]!, p[3 * b + 2]! - p[3 * a + 2]!);
}

function setEnds(bez: Float64Array, p: Float64Array, first: number, last: number, t1: number[], t2: number[], a1: number, a2: number): void {
  for (let d = 0; d < 3; d++) {
    bez[d] = p[3 * first + d]!;
    bez[3 + d] = p[3 * first + d]! + a1 * t1[d]!;
    bez[6 + d] = p[3 * last + d]! + a2 * t2[d]!;
    bez[9 + d] = p[3 * last + d]!;
  }
}

function chordParameters(p: Float64Array, first: number, last: number): Float64Array {
  const u = new Float64Array(last - first + 1);
  for (let i = first + 1; i <= last; i++) u[i - first] = u[i - first - 1]! + dist(p, i - 1, i);
  const total = u[u.length - 1]!;
  for (let i = 1; i < u.length; i++) u[i] = total > 0 ? u[i]! / total : i / (u.length - 1);
  return u;
}

/**
 * The handle lengths a1, a2 minimising sum |Q(u_i) - P_i|^2 with B1 = P_first + a1 t1 and
 * B2 = P_last + a2 t2 (Schneider's 2 x 2 normal equations); where they come out degenerate
 * (below 1e-6 of the chord, or singular), his fallback of a third of the chord each.
 */
function generate(p: Float64Array, first: number, last: number, u: Float64Array, t1: number[], t2: number[], bez: Float64Array): void {
  let c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
  for (let i = 0; i < u.length; i++) {
    const v = u[i]!, w = 1 - v;
    const b0 = w * w * w, b1 = 3 * v * w * w, b2 = 3 * v * v * w, b3 = v * v * v;
    let a0a0 = 0, a0a1 = 0, a1a1 = 0, a0t = 0, a1t = 0;
    for (let d = 0; d < 3; d++) {
      const a0 = t1[d]! * b1, a1 = t2[d]! * b2;
      const tmp = p[3 * (first + i) + d]! - (p[3 * first + d]! * (b0 + b1) + p[3 * last + d]! * (b2 + b3));
      a0a0 += a0 * a0; a0a1 += a0 * a1; a1a1 += a1 * a1; a0t += a0 * tmp; a1t += a1 * tmp;
    }
    c00 += a0a0; c01 += a0a1; c11 += a1a1; x0 += a0t; x1 += a1t;
  }
  const det = c00 * c11 - c01 * c01;
  let a1 = det !== 0 ? (x0 * c11 - x1 * c01) / det : 0;
  let a2 = det !== 0 ? (c00 * x1 - c01 * x0) / det : 0;
  const chord = dist(p, first, last), floor = 1e-6 * chord;
  if (!(a1 >= floor) || !(a2 >= floor) || !Number.isFinite(a1) || !Number.isFinite(a2)) a1 = a2 = chord / 3;
  setEnds(bez, p, first, last, t1, t2, a1, a2);
}

function bezierAt(bez: Float64Array, v: number, d: number): number {
  const w = 1 - v;
  return w * w * w * bez[d]! + 3 * v * w * w * bez[3 + d]! + 3 * v * v * w * bez[6 + d]! + v * v * v * bez[9 + d]!;
}

/** The worst squared |Q(u_i) - P_i| over the run's inner samples, and where. */
function maxError(p: Float64Array, first: number, last: number, bez: Float64Array, u: Float64Array): [number, number] {
  let worst = 0, split = (first + last) >> 1;
  for (let i = first + 1; i < last; i++) {
    const v = u[i - first]!;
    let e = 0;
    for (let d = 0; d < 3; d++) { const r = bezierAt(bez, v, d) - p[3 * i + d]!; e += r * r; }
    if (e >= worst) { worst = e; split = i; }
  }
  return [worst, split];
}

/** One Newton-Raphson step of each u_i towards the root of (Q(u) - P_i) . Q'(u), kept in [0, 1]. */
function reparameterize(p: Float64Array, first: number, u: Float64Array, bez: Float64Array): Float64Array {
  const next = new Float64Array(u.length);
  for (let i = 0; i < u.length; i++) {
    const v = u[i]!, w = 1 - v;
    let num = 0, den = 0;
    for (let d = 0; d < 3; d++) {
      const b0 = bez[d]!, b1 = bez[3 + d]!, b2 = bez[6 + d]!, b3 = bez[9 + d]!;
      const q = bezierAt(bez, v, d) - p[3 * (first + i) + d]!;
      const q1 = 3 * (w * w * (b1 - b0) + 2 * v * w * (b2 - b1) + v * v * (b3 - b2));
      const q2 = 6 * (w * (b2 - 2 * b1 + b0) + v * (b3 - 2 * b2 + b1));
      num += q * q1; den += q1 * q1 + q * q2;
    }
    const step = den !== 0 ? v - num / den : v;
    next[i] = Number.isFinite(step) ? Math.min(1, Math.max(0, step)) : v;
  }
  return next;
}
