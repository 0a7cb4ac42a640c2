import { requireInteger } from '../validate';

export interface GaussLegendreRule {
  /** Abscissae on [-1, 1], ascending. */
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

export const MAX_GAUSS_ORDER = 64;

const rules = new Map<number, GaussLegendreRule>();

/**
 * The n-point Gauss-Legendre rule, exact for polynomials of degree 2n - 1 on [-1, 1]:
 * nodes are the roots of the Legendre polynomial P_n (Newton's method from Tricomi's
 * estimate cos(pi (i + 3/4) / (n + 1/2))), weights 2 / ((1 - x^2) P_n'(x)^2). Each rule
 * is computed once and kept: the chapter's "lookup tables of weights and parametric values".
 */
export function gaussLegendre(n: number): GaussLegendreRule {
  const cached = rules.get(n);
  if (cached) return cached;
  requireInteger(n, 1, MAX_GAUSS_ORDER, 'order');
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  for (let i = 0; i < Math.ceil(n / 2); i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let slope = 0;
    for (let iteration = 0; iteration < 100; iteration++) {
      // P_n(x) and P_n'(x) by the three-term recurrence
      let p0 = 1, p1 = x;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      slope = (n * (x * p1 - p0)) / (x * x - 1);
      const step = p1 / slope;
      x -= step;
      if (Math.abs(step) < 1e-17) break;
    }
    const w = 2 / ((1 - x * x) * slope * slope);
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = w;
    weights[n - 1 - i] = w;
  }
  if (n % 2 === 1) nodes[(n - 1) / 2] = 0;
  const rule = { nodes, weights };
  rules.set(n, rule);
  return rule;
}
