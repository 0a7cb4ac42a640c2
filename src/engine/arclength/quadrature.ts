import type { GaussLegendreRule } from './gaussLegendre';
import type { SegmentSpeed } from './segmentSpeed';

/** integral of |dP/dv| over [va, vb] of one segment by a Gauss-Legendre rule (see gaussLegendre). */
export function gaussSegmentLength(speed: SegmentSpeed, segment: number, va: number, vb: number, rule: GaussLegendreRule): number {
  const { nodes, weights } = rule;
  const half = (vb - va) / 2;
  const mid = (va + vb) / 2;
  let sum = 0;
  for (let i = 0; i < nodes.length; i++) sum += weights[i]! * speed(segment, mid + half * nodes[i]!);
  return sum * half;
}
