/**
 * The chapter's boundary matching for recursive sheets: "compute the normalized distances of
 * each vertex along the boundary as measured from the first vertex of the boundary. For the
 * boundary with fewer vertices, new vertices can be added one at a time by searching for the
 * largest gap in normalized distances for successive vertices in the boundary" (DESIGN.md's
 * matchBoundaryCounts), and the same applied to two paths with matching ends.
 */
import { InvalidInputError } from '../errors';
import type { PolyMesh } from './polyMesh';

/**
 * The chapter's boundary matching: normalized distances along two closed boundaries (0 first,
 * increasing, below 1; the gap after the last runs to 1); the one with fewer gets a point at the
 * middle of its largest gap (ties: the first), one at a time, until both have as many. New
 * arrays, in argument order.
 */
export function matchBoundaryCounts(a: ArrayLike<number>, b: ArrayLike<number>): [Float64Array, Float64Array] {
  const check = (d: ArrayLike<number>, field: string): number[] => {
    if (!d || typeof d.length !== 'number' || d.length === 0) throw new InvalidInputError(field, 'must be a non-empty list of normalized distances', 'too-few-points', { needed: 1, got: 0 });
    if (d[0] !== 0) throw new InvalidInputError(field, `must start at 0 (the boundary's first vertex), got ${String(d[0])}`);
    for (let i = 1; i < d.length; i++) {
      if (!(d[i]! > d[i - 1]!) || !(d[i]! < 1)) throw new InvalidInputError(field, `distance ${i} must lie after distance ${i - 1} (${d[i - 1]}) and below 1, got ${String(d[i])}`, 'invalid', { index: i });
    }
    return Array.from(d);
  };
  const x = check(a, 'a'), y = check(b, 'b');
  const fewer = x.length < y.length ? x : y, target = Math.max(x.length, y.length);
  while (fewer.length < target) {
    let best = 0, gap = -1;
    for (let i = 0; i < fewer.length; i++) {
      const g = (i + 1 < fewer.length ? fewer[i + 1]! : 1) - fewer[i]!;
      if (g > gap) { gap = g; best = i; }
    }
    fewer.splice(best + 1, 0, fewer[best]! + gap / 2);
  }
  return [Float64Array.from(x), Float64Array.from(y)];
}

/** Normalized arc lengths of a path's vertices but the last (0 first), for matchBoundaryCounts. */
function pathDistances(mesh: PolyMesh, path: number[]): number[] {
  const out = [0];
  let s = 0;
  for (let k = 1; k < path.length; k++) { s += mesh.distance(path[k - 1]!, path[k]!); out.push(s); }
  out.pop();
  return out.map((x) => x / s);
}

/**
 * Matches the counts of two paths with the same ends (the k-th vertex of one to the k-th of
 * the other): points at the new normalized distances matchBoundaryCounts gives, inserted on the
 * edges of the path with fewer. The paths are changed in place.
 */
export function matchPaths(ma: PolyMesh, pa: number[], mb: PolyMesh, pb: number[]): void {
  if (pa.length === pb.length) return;
  const [da, db] = matchBoundaryCounts(pathDistances(ma, pa), pathDistances(mb, pb));
  const [mesh, path, want] = pa.length < pb.length ? [ma, pa, da] : [mb, pb, db];
  const have = pathDistances(mesh, path);
  // walk both lists: every wanted distance not among the path's is a new point, on the edge it falls in
  let total = 0;
  for (let k = 1; k < path.length; k++) total += mesh.distance(path[k - 1]!, path[k]!);
  let k = 0;   // the path's edge from path[k] to path[k + 1] holds the next new point
  let start = 0;   // arc length at path[k]
  for (let i = 0, j = 0; i < want.length; i++) {
    if (j < have.length && want[i] === have[j]) { j++; continue; }
    const s = want[i]! * total;
    let length = mesh.distance(path[k]!, path[k + 1]!);
    while (start + length < s && k + 2 < path.length) { start += length; k++; length = mesh.distance(path[k]!, path[k + 1]!); }
    const v = mesh.insertOnEdge(path[k]!, path[k + 1]!, Math.min(1, Math.max(0, (s - start) / length)));
    path.splice(k + 1, 0, v);
    start = s; k++;
  }
}
