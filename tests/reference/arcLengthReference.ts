/**
 * An independent high-precision arc-length reference for the engine's tests.
 *
 * Nothing here imports src/engine: the integrand is a plain function u -> |dP/du|, written
 * from a curve's control points (bezierSpeed, polylineLength) or handed in by the test, and
 * the quadrature is written from scratch:
 *
 *  - referenceIntegral: globally adaptive Gauss-Kronrod G7/K15 (the QUADPACK qk15 pair,
 *    Piessens et al. 1983). Every panel is integrated by the 15-point Kronrod rule; the
 *    difference from the embedded 7-point Gauss rule bounds the panel's error (very
 *    pessimistically: K15 is exact to degree 22, G7 only to degree 13). The panel with
 *    the largest estimate is halved until the sum of estimates is below the tolerance.
 *    Panels start at every breakpoint (segment joins, where the speed may only be C0),
 *    and the total is added with Neumaier's compensated sum.
 *  - arcLengthReference: the integrand's features placed on panel edges before that
 *    rule runs. A rule's own error estimate cannot see a feature that lies between its
 *    outermost node and the panel's end (a cusp 2e-4 from the end of a 1/16 panel gave
 *    K15 = G7 to 1e-17 and a value 2e-7 wrong), so the local minima of the speed (where a
 *    near-cusp or a cusp is) are found on a grid, refined by golden section, and each gets
 *    a graded mesh of breakpoints m +- 2^-j, j = 3..44, so that every scale around it has
 *    panels of its own size.
 *  - rombergIntegral: Romberg (trapezoid + Richardson extrapolation) on 2^k panels, a
 *    second, unrelated rule used to cross-check the first one in its own test.
 *
 * Accurate to about 1e-15 relative on every shape the tests use (see
 * tests/reference/arcLengthReference.test.ts, which checks it against closed forms).
 */

export type Speed = (u: number) => number;

export interface ReferenceResult {
  /** The integral. */
  readonly value: number;
  /** Sum of the panels' |K15 - G7|: an upper bound on the error, far above the true error. */
  readonly errorBound: number;
  /** Panels used. */
  readonly panels: number;
}

// Kronrod abscissae on [0, 1) of the 15-point rule (the odd ones, 1, 3, 5, are the 7-point Gauss nodes),
// and their weights, from QUADPACK's qk15.
const XGK = [
  0.991455371120812639206854697526329,
  0.949107912342758524526189684047851,
  0.864864423359769072789712788640926,
  0.741531185599394439863864773280788,
  0.586087235467691130294144845693013,
  0.405845151377397166906606412076961,
  0.207784955007898467600689403773245,
  0.0,
];
const WGK = [
  0.022935322010529224963732008058970,
  0.063092092629978553290700663189204,
  0.104790010322250183839876322541518,
  0.140653259715525918745189590510238,
  0.169004726639267902826583426598550,
  0.190350578064785409913256402421014,
  0.204432940075298892414161999234649,
  0.209482141084727828012999174891714,
];
/** Gauss weights for the nodes XGK[1], XGK[3], XGK[5], XGK[7]. */
const WG = [
  0.129484966168869693270611432679082,
  0.279705391489276667901467771423780,
  0.381830050505118944950369775488975,
  0.417959183673469387755102040816327,
];

/** The Kronrod nodes and weights on [-1, 1], for the reference's own self-test. */
export const KRONROD_15 = { nodes: XGK, kronrodWeights: WGK, gaussWeights: WG } as const;

interface Panel { a: number; b: number; value: number; error: number }

function kronrodPanel(f: Speed, a: number, b: number): Panel {
  const half = (b - a) / 2;
  const mid = (a + b) / 2;
  const fc = f(mid);
  let kronrod = WGK[7]! * fc;
  let gauss = WG[3]! * fc;
  for (let j = 0; j < 7; j++) {
    const dx = half * XGK[j]!;
    const pair = f(mid - dx) + f(mid + dx);
    kronrod += WGK[j]! * pair;
    if (j % 2 === 1) gauss += WG[(j - 1) / 2]! * pair;
  }
  return { a, b, value: kronrod * half, error: Math.abs((kronrod - gauss) * half) };
}

/** Neumaier's compensated sum. */
function compensatedSum(values: readonly number[]): number {
  let sum = 0, compensation = 0;
  for (const x of values) {
    const t = sum + x;
    compensation += Math.abs(sum) >= Math.abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + compensation;
}

export interface ReferenceOptions {
  /** Relative tolerance on the sum of the panels' error bounds; default 1e-15. */
  relativeTolerance?: number;
  /** Points in (a, b) where the integrand may be non-smooth (segment joins). */
  breakpoints?: readonly number[];
  /** Panels the interval is cut into before adapting (between breakpoints); default 8. */
  initialPanels?: number;
  maxPanels?: number;
}

/** integral of f over [a, b] by globally adaptive Gauss-Kronrod G7/K15. */
export function referenceIntegral(f: Speed, a: number, b: number, options: ReferenceOptions = {}): ReferenceResult {
  if (!(b >= a)) throw new Error(`reference: need a <= b, got ${a}, ${b}`);
  if (a === b) return { value: 0, errorBound: 0, panels: 0 };
  const relativeTolerance = options.relativeTolerance ?? 1e-15;
  const initial = options.initialPanels ?? 8;
  const maxPanels = options.maxPanels ?? 20000;
  const cuts = [a, ...(options.breakpoints ?? []).filter((x) => x > a && x < b).sort((x, y) => x - y), b];
  const panels: Panel[] = [];
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = cuts[i]!, hi = cuts[i + 1]!;
    for (let k = 0; k < initial; k++) {
      panels.push(kronrodPanel(f, lo + ((hi - lo) * k) / initial, k === initial - 1 ? hi : lo + ((hi - lo) * (k + 1)) / initial));
    }
  }
  for (;;) {
    const value = compensatedSum(panels.map((p) => p.value));
    const errorBound = panels.reduce((sum, p) => sum + p.error, 0);
    // below ~1e-17 of the total, the K15 sums themselves are rounding noise
    if (errorBound <= relativeTolerance * Math.abs(value) || panels.length >= maxPanels) {
      return { value, errorBound, panels: panels.length };
    }
    // halve every panel whose bound is above the mean share of the tolerance (a batch
    // version of "halve the worst panel", so the loop runs a few dozen times, not thousands)
    const share = (relativeTolerance * Math.abs(value)) / panels.length;
    const next: Panel[] = [];
    let split = false;
    for (const p of panels) {
      const m = (p.a + p.b) / 2;
      if (p.error > share && m > p.a && m < p.b) {
        next.push(kronrodPanel(f, p.a, m), kronrodPanel(f, m, p.b));
        split = true;
      } else {
        next.push(p);
      }
    }
    if (!split) return { value, errorBound, panels: panels.length };
    panels.length = 0;
    panels.push(...next);
  }
}

/**
 * Romberg integration: trapezoid sums on 2^k panels (k up to `levels`) extrapolated by
 * Richardson's h^2, h^4, ... table. Costs 2^levels + 1 evaluations per call.
 */
export function rombergIntegral(f: Speed, a: number, b: number, levels = 16): number {
  const table: number[][] = [];
  let h = b - a;
  let trapezoid = (h * (f(a) + f(b))) / 2;
  table.push([trapezoid]);
  for (let k = 1; k <= levels; k++) {
    const count = 1 << (k - 1);
    let midpoints = 0;
    for (let j = 0; j < count; j++) midpoints += f(a + (j + 0.5) * h);
    trapezoid = trapezoid / 2 + (h / 2) * midpoints;
    h /= 2;
    const row = [trapezoid];
    let power = 1;
    for (let m = 1; m <= k; m++) {
      power *= 4;
      row.push(row[m - 1]! + (row[m - 1]! - table[k - 1]![m - 1]!) / (power - 1));
    }
    table.push(row);
  }
  const last = table[levels]!;
  return last[last.length - 1]!;
}

// ---------------------------------------------------------------------------------------
// Integrands written from control points, independently of the engine's curve code.

export type Point3 = readonly [number, number, number];

/**
 * |dP/du| of a piecewise cubic Bezier with 3n + 1 control points, segment i on
 * u in [i/n, (i+1)/n]: the hodograph P'(v) = 3[(1-v)^2 (B1-B0) + 2v(1-v) (B2-B1) + v^2 (B3-B2)],
 * times n for global u.
 */
export function bezierSpeed(points: readonly Point3[]): Speed {
  const n = (points.length - 1) / 3;
  if (!Number.isInteger(n) || n < 1) throw new Error('bezierSpeed: need 3n + 1 points');
  return (u) => {
    const i = u >= 1 ? n - 1 : Math.floor(u * n);
    const v = u * n - i;
    const b0 = points[3 * i]!, b1 = points[3 * i + 1]!, b2 = points[3 * i + 2]!, b3 = points[3 * i + 3]!;
    const w0 = (1 - v) * (1 - v), w1 = 2 * v * (1 - v), w2 = v * v;
    let sum = 0;
    for (let d = 0; d < 3; d++) {
      const x = 3 * n * (w0 * (b1[d]! - b0[d]!) + w1 * (b2[d]! - b1[d]!) + w2 * (b3[d]! - b2[d]!));
      sum += x * x;
    }
    return Math.sqrt(sum);
  };
}

/** The point of a piecewise cubic Bezier at global u, by de Casteljau. */
export function bezierPoint(points: readonly Point3[], u: number): [number, number, number] {
  const n = (points.length - 1) / 3;
  const i = u >= 1 ? n - 1 : Math.floor(u * n);
  const v = u * n - i;
  const out: [number, number, number] = [0, 0, 0];
  for (let d = 0; d < 3; d++) {
    let q = [points[3 * i]![d]!, points[3 * i + 1]![d]!, points[3 * i + 2]![d]!, points[3 * i + 3]![d]!];
    while (q.length > 1) q = q.slice(1).map((x, k) => (1 - v) * q[k]! + v * x);
    out[d] = q[0]!;
  }
  return out;
}

/** Segment joins of an n-segment curve, u = i/n for 0 < i < n. */
export function segmentJoins(segmentCount: number): number[] {
  return Array.from({ length: segmentCount - 1 }, (_, i) => (i + 1) / segmentCount);
}

/**
 * Local minima of `f` on [a, b] (the ends included when f rises away from them): a grid of
 * `grid` points, then golden-section search between the neighbours of each grid minimum.
 */
export function localMinima(f: Speed, a: number, b: number, grid = 1024): number[] {
  const xs = Array.from({ length: grid + 1 }, (_, i) => (i === grid ? b : a + ((b - a) * i) / grid));
  const ys = xs.map(f);
  const minima: number[] = [];
  for (let i = 0; i <= grid; i++) {
    const y = ys[i]!;
    const isMinimum = i === 0 ? y < ys[1]! : i === grid ? y < ys[grid - 1]! : y <= ys[i - 1]! && y < ys[i + 1]!;
    if (!isMinimum) continue;
    if (i === 0 || i === grid) {
      minima.push(xs[i]!);
      continue;
    }
    let lo = xs[i - 1]!, hi = xs[i + 1]!;
    const ratio = (Math.sqrt(5) - 1) / 2;
    let x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    let f1 = f(x1), f2 = f(x2);
    for (let k = 0; k < 200 && hi - lo > 1e-15; k++) {
      if (f1 <= f2) {
        hi = x2; x2 = x1; f2 = f1; x1 = hi - ratio * (hi - lo); f1 = f(x1);
      } else {
        lo = x1; x1 = x2; f1 = f2; x2 = lo + ratio * (hi - lo); f2 = f(x2);
      }
    }
    minima.push((lo + hi) / 2);
  }
  return minima;
}

/** Breakpoints m +- 2^-j for j = 3..44 around each point, and the points themselves. */
export function gradedBreakpoints(points: readonly number[]): number[] {
  const out: number[] = [];
  for (const m of points) {
    out.push(m);
    for (let j = 3; j <= 44; j++) out.push(m - 2 ** -j, m + 2 ** -j);
  }
  return out;
}

/**
 * The reference arc length of a curve with speed |dP/du| = `speed` on u in [0, 1], as a
 * function of [from, to]: joins are breakpoints, and the speed's minima on each piece
 * between joins get graded breakpoints (see the header). The features are found once.
 */
export function arcLengthReference(speed: Speed, joins: readonly number[] = [], options: ReferenceOptions = {}): (from?: number, to?: number) => number {
  const cuts = [0, ...joins, 1];
  const minima: number[] = [];
  for (let i = 0; i + 1 < cuts.length; i++) minima.push(...localMinima(speed, cuts[i]!, cuts[i + 1]!));
  const breakpoints = [...joins, ...gradedBreakpoints(minima)];
  return (from = 0, to = 1) => referenceIntegral(speed, from, to, { ...options, breakpoints }).value;
}

/** Arc length of a piecewise cubic Bezier over [from, to] (global u). */
export function bezierArcLength(points: readonly Point3[], from = 0, to = 1, options: ReferenceOptions = {}): number {
  const n = (points.length - 1) / 3;
  return arcLengthReference(bezierSpeed(points), segmentJoins(n), options)(from, to);
}

/** Closed-form length of a polyline: the sum of its segments' lengths. */
export function polylineLength(points: readonly Point3[]): number {
  const pieces: number[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i]!, b = points[i + 1]!;
    pieces.push(Math.sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2 + (b[2] - a[2]) ** 2));
  }
  return compensatedSum(pieces);
}
