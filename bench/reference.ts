/**
 * An arc-length reference that shares no code with the engine.
 *
 * The curve: three.js CatmullRomCurve3 is, segment by segment, one cubic in its local
 * weight v in [0, 1]. We sample three's own getPoint at v = 0, 1/3, 2/3, 1 of every segment
 * and solve the 4x4 Vandermonde system for the monomial coefficients, so the reference
 * integrand |dP/dv| is the analytic derivative of three's curve (checked against getPoint
 * at random v by `recoveryError`). The quadrature: composite Gauss-Legendre with nodes
 * computed here, on many equal panels per segment, summed with Neumaier's compensation.
 * `ourDerivativeLength` integrates the engine's curve.derivative the same way, as a
 * cross-check that both curves have the same length, not as the reference.
 */
import type { CatmullRomCurve3 } from 'three';
import { Vector3 } from 'three';
import type { Curve } from '../src/engine/index';

export interface GaussRule {
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

/** n-point Gauss-Legendre on [-1, 1]: roots of P_n by Newton from cos(pi (i + 3/4) / (n + 1/2)). */
export function legendreRule(n: number): GaussRule {
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  for (let i = 0; i < (n + 1) >> 1; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 1;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = x;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (p0 - x * p1)) / (1 - x * x);
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weights[n - 1 - i] = 2 / ((1 - x * x) * dp * dp);
  }
  if (n % 2 === 1) nodes[n >> 1] = 0;
  return { nodes, weights };
}

/** Largest error of `rule` on x^k, k = 0 .. 2n - 1, whose exact integrals are 2/(k+1) or 0. */
export function ruleSelfCheck(rule: GaussRule): number {
  const n = rule.nodes.length;
  let worst = 0;
  for (let k = 0; k < 2 * n; k++) {
    let sum = 0;
    for (let i = 0; i < n; i++) sum += rule.weights[i]! * rule.nodes[i]! ** k;
    const exact = k % 2 === 0 ? 2 / (k + 1) : 0;
    worst = Math.max(worst, Math.abs(sum - exact));
  }
  return worst;
}

/** Neumaier-compensated running sum. */
class Sum {
  private s = 0;
  private c = 0;
  add(x: number): void {
    const t = this.s + x;
    if (Math.abs(this.s) >= Math.abs(x)) this.c += this.s - t + x;
    else this.c += x - t + this.s;
    this.s = t;
  }
  get value(): number {
    return this.s + this.c;
  }
}

const V_SAMPLES = [0, 1 / 3, 2 / 3, 1];

/** Solves the 4x4 system A x = b by Gaussian elimination with partial pivoting (A, b copied). */
function solve4(a: number[][], b: number[]): number[] {
  const m = a.map((row, i) => [...row, b[i]!]);
  for (let col = 0; col < 4; col++) {
    let pivot = col;
    for (let r = col + 1; r < 4; r++) if (Math.abs(m[r]![col]!) > Math.abs(m[pivot]![col]!)) pivot = r;
    [m[col], m[pivot]] = [m[pivot]!, m[col]!];
    for (let r = col + 1; r < 4; r++) {
      const f = m[r]![col]! / m[col]![col]!;
      for (let c = col; c < 5; c++) m[r]![c]! -= f * m[col]![c]!;
    }
  }
  const x = [0, 0, 0, 0];
  for (let r = 3; r >= 0; r--) {
    let s = m[r]![4]!;
    for (let c = r + 1; c < 4; c++) s -= m[r]![c]! * x[c]!;
    x[r] = s / m[r]![r]!;
  }
  return x;
}

/** three's curve as n cubics in local v: coef[12 i + 3 k + d] is c_k of coordinate d on segment i. */
export class ReferenceCurve {
  readonly segments: number;
  readonly coef: Float64Array;

  constructor(readonly three: CatmullRomCurve3) {
    const n = three.closed ? three.points.length : three.points.length - 1;
    this.segments = n;
    this.coef = new Float64Array(n * 12);
    const vander = V_SAMPLES.map((v) => [1, v, v * v, v * v * v]);
    const p = new Vector3();
    for (let i = 0; i < n; i++) {
      const values: number[][] = [[], [], []];
      for (const v of V_SAMPLES) {
        three.getPoint((i + v) / n, p);
        values[0]!.push(p.x);
        values[1]!.push(p.y);
        values[2]!.push(p.z);
      }
      for (let d = 0; d < 3; d++) {
        const c = solve4(vander, values[d]!);
        for (let k = 0; k < 4; k++) this.coef[i * 12 + 3 * k + d] = c[k]!;
      }
    }
  }

  /** Global u in [0, 1] -> segment and local v (three's own convention at the joins). */
  locate(u: number): { segment: number; v: number } {
    const n = this.segments;
    const segment = u >= 1 ? n - 1 : Math.floor(u * n);
    return { segment, v: u * n - segment };
  }

  pointLocal(segment: number, v: number, out: Float64Array): Float64Array {
    const c = this.coef, o = segment * 12;
    for (let d = 0; d < 3; d++) out[d] = c[o + d]! + v * (c[o + 3 + d]! + v * (c[o + 6 + d]! + v * c[o + 9 + d]!));
    return out;
  }

  /** |dP/dv| on `segment` at local v. */
  speed(segment: number, v: number): number {
    const c = this.coef, o = segment * 12;
    const x = c[o + 3]! + v * (2 * c[o + 6]! + 3 * v * c[o + 9]!);
    const y = c[o + 4]! + v * (2 * c[o + 7]! + 3 * v * c[o + 10]!);
    const z = c[o + 5]! + v * (2 * c[o + 8]! + 3 * v * c[o + 11]!);
    return Math.sqrt(x * x + y * y + z * z);
  }

  /** dP/du at global u (= n dP/dv). */
  derivative(u: number, out: Float64Array): Float64Array {
    const { segment, v } = this.locate(u);
    const c = this.coef, o = segment * 12, n = this.segments;
    for (let d = 0; d < 3; d++) out[d] = n * (c[o + 3 + d]! + v * (2 * c[o + 6 + d]! + 3 * v * c[o + 9 + d]!));
    return out;
  }

  /** Largest distance between the recovered cubics and three's getPoint at `count` seeded v per segment. */
  recoveryError(random: () => number, count: number): number {
    const p = new Vector3();
    const q = new Float64Array(3);
    let worst = 0;
    for (let i = 0; i < this.segments; i++) {
      for (let k = 0; k < count; k++) {
        const v = random();
        this.three.getPoint((i + v) / this.segments, p);
        const { segment, v: local } = this.locate((i + v) / this.segments);
        this.pointLocal(segment, local, q);
        worst = Math.max(worst, Math.hypot(q[0]! - p.x, q[1]! - p.y, q[2]! - p.z));
      }
    }
    return worst;
  }

  /**
   * Arc length between global u = a and u = b (a <= b): split at segment joins, each piece
   * cut into ceil(width * panelsPerUnitV) equal panels, `rule` on each.
   */
  length(a: number, b: number, rule: GaussRule, panelsPerUnitV: number): number {
    const n = this.segments;
    const sum = new Sum();
    const first = Math.min(n - 1, Math.floor(a * n));
    const last = b >= 1 ? n - 1 : Math.min(n - 1, Math.floor(b * n));
    for (let i = first; i <= last; i++) {
      const va = i === first ? a * n - i : 0;
      const vb = i === last ? b * n - i : 1;
      if (!(vb > va)) continue;
      const panels = Math.max(1, Math.ceil((vb - va) * panelsPerUnitV));
      const h = (vb - va) / panels;
      for (let k = 0; k < panels; k++) {
        const lo = va + k * h;
        const mid = lo + h / 2, half = h / 2;
        let s = 0;
        for (let j = 0; j < rule.nodes.length; j++) s += rule.weights[j]! * this.speed(i, mid + half * rule.nodes[j]!);
        sum.add(s * half);
      }
    }
    return sum.value;
  }
}

/** Composite Gauss-Legendre length of the engine's curve from |curve.derivative(u)|, u in [0, 1]. */
export function ourDerivativeLength(curve: Curve, rule: GaussRule, panelsPerSegment: number): number {
  const n = curve.segmentCount;
  const d = new Float64Array(3);
  const sum = new Sum();
  const panels = n * panelsPerSegment;
  const h = 1 / panels;
  for (let k = 0; k < panels; k++) {
    const mid = (k + 0.5) * h, half = h / 2;
    let s = 0;
    for (let j = 0; j < rule.nodes.length; j++) {
      curve.derivative(mid + half * rule.nodes[j]!, d);
      s += rule.weights[j]! * Math.hypot(d[0]!, d[1]!, d[2]!);
    }
    sum.add(s * half);
  }
  return sum.value;
}
