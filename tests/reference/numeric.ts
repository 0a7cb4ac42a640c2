/**
 * Numerical derivative and integral for checking eases, written independently of the
 * engine (no src/engine import).
 */

/**
 * df/dt at t by central differences with one Richardson step: (4 D(h/2) - D(h)) / 3,
 * D(h) = (f(t + h) - f(t - h)) / 2h; error O(h^4) plus rounding ~ 1e-16 / h.
 */
export function derivative(f: (t: number) => number, t: number, h = 1e-3): number {
  const d = (step: number) => (f(t + step) - f(t - step)) / (2 * step);
  return (4 * d(h / 2) - d(h)) / 3;
}

// 5-point Gauss-Legendre on [-1, 1]: 0, +-sqrt(5 -+ 2 sqrt(10/7)) / 3
const R = 2 * Math.sqrt(10 / 7);
const NODES = [-Math.sqrt(5 + R) / 3, -Math.sqrt(5 - R) / 3, 0, Math.sqrt(5 - R) / 3, Math.sqrt(5 + R) / 3];
const WEIGHTS = [(322 - 13 * Math.sqrt(70)) / 900, (322 + 13 * Math.sqrt(70)) / 900, 128 / 225, (322 + 13 * Math.sqrt(70)) / 900, (322 - 13 * Math.sqrt(70)) / 900];

/**
 * integral of f over [a, b]: composite 5-point Gauss-Legendre on `panels` equal panels
 * between consecutive cuts (a, the breakpoints inside (a, b), b). Exact for piecewise
 * polynomials of degree <= 9 whose pieces end at the cuts.
 */
export function integrate(f: (t: number) => number, a: number, b: number, breakpoints: readonly number[] = [], panels = 16): number {
  const cuts = [a, ...breakpoints.filter((x) => x > a && x < b).sort((x, y) => x - y), b];
  let sum = 0;
  for (let i = 0; i + 1 < cuts.length; i++) {
    const lo = cuts[i]!, width = (cuts[i + 1]! - lo) / panels;
    for (let k = 0; k < panels; k++) {
      const mid = lo + (k + 0.5) * width, half = width / 2;
      for (let j = 0; j < 5; j++) sum += WEIGHTS[j]! * f(mid + half * NODES[j]!) * half;
    }
  }
  return sum;
}
