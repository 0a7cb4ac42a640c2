import type { ArcLengthMethod } from './methods';

/**
 * The (u, s) table every arc-length method builds: the curve's [from, to] range cut into
 * leaves, each lying inside one segment, with the distance travelled at every leaf
 * boundary. How distance varies inside a leaf depends on the method: linearly for the
 * chord-summing methods (the chapter's table lookup), by quadrature for the Gauss ones.
 */
export interface LengthTable {
  readonly method: ArcLengthMethod;
  readonly segmentCount: number;
  readonly leafCount: number;
  /** Segment of each leaf. */
  readonly segment: Int32Array;
  /** Local v at the start and end of each leaf. */
  readonly v0: Float64Array;
  readonly v1: Float64Array;
  /** Distance from `from` at each leaf boundary: leafCount + 1 numbers, s[0] = 0. */
  readonly s: Float64Array;
  readonly interior: 'linear' | 'quadrature';
  /** Points of the Gauss rule used inside a leaf, when `interior` is 'quadrature'. */
  readonly order: number;
}

/** Collects leaves in order; arrays grow by doubling. */
export class LengthTableBuilder {
  private segment = new Int32Array(64);
  private v0 = new Float64Array(64);
  private v1 = new Float64Array(64);
  private s = new Float64Array(65);
  private size = 0;
  /** Kahan's compensation: the low bits the running sum lost, so 1e5 leaves add up to 1 ulp, not 1e5. */
  private lost = 0;

  add(segment: number, v0: number, v1: number, length: number): void {
    if (this.size === this.segment.length) this.grow();
    const k = this.size++;
    this.segment[k] = segment;
    this.v0[k] = v0;
    this.v1[k] = v1;
    const term = length - this.lost;
    const sum = this.s[k]! + term;
    this.lost = sum - this.s[k]! - term;
    this.s[k + 1] = sum;
  }

  /** Leaves added so far. */
  get count(): number {
    return this.size;
  }

  get total(): number {
    return this.s[this.size]!;
  }

  build(method: ArcLengthMethod, segmentCount: number, interior: 'linear' | 'quadrature', order = 0): LengthTable {
    const k = this.size;
    return {
      method, segmentCount, interior, order, leafCount: k,
      segment: this.segment.slice(0, k), v0: this.v0.slice(0, k), v1: this.v1.slice(0, k), s: this.s.slice(0, k + 1),
    };
  }

  private grow(): void {
    const size = this.segment.length * 2;
    const segment = new Int32Array(size); segment.set(this.segment); this.segment = segment;
    const v0 = new Float64Array(size); v0.set(this.v0); this.v0 = v0;
    const v1 = new Float64Array(size); v1.set(this.v1); this.v1 = v1;
    const s = new Float64Array(size + 1); s.set(this.s); this.s = s;
  }
}

/**
 * Calls `piece(segment, va, vb, share)` for each part of [from, to] (global u) that lies
 * in one segment, in order; `share` is the part's fraction of the whole range.
 */
export function forEachPiece(
  segmentCount: number, from: number, to: number,
  piece: (segment: number, va: number, vb: number, share: number) => void,
): void {
  const n = segmentCount;
  const first = Math.min(n - 1, Math.floor(from * n));
  const last = to >= 1 ? n - 1 : Math.min(n - 1, Math.floor(to * n));
  const width = to - from;
  for (let i = first; i <= last; i++) {
    const va = i === first ? from * n - i : 0;
    const vb = i === last ? to * n - i : 1;
    if (vb > va || (width === 0 && i === first)) piece(i, va, Math.max(va, vb), width > 0 ? (vb - va) / n / width : 1);
  }
}
