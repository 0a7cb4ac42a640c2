/**
 * The first step of recursive sheets (sheets.ts): "break each object into two meshes: a front
 * mesh and a back mesh ... by searching for the shortest paths between the topmost,
 * bottommost, leftmost, and rightmost vertices of the object and then appending these paths".
 * The loop runs top, right, bottom, left (each shortest path kept off the vertices of those
 * before it, so the loop is simple); the faces on its left are one sheet (the loop its
 * counter-clockwise boundary), the rest the other (the loop reversed). The two objects' loops
 * are matched stretch by stretch, so their extreme vertices correspond.
 */
import { InvalidInputError } from '../errors';
import type { Vec3Like } from '../validate';
import type { PolyMesh } from './polyMesh';
import { edgePathsFrom, SheetView } from './sheetPaths';
import { matchPaths } from './boundaryMatch';

/**
 * Top, right, bottom, left: the vertices furthest along up, right, -up, -right, each chosen
 * among those not chosen before (a cube's corner is topmost and leftmost at once); the first on ties.
 */
function extremes(mesh: PolyMesh, up: Vec3Like, right: Vec3Like, field: string): number[] {
  const out: number[] = [];
  for (const [axis, sign] of [[up, 1], [right, 1], [up, -1], [right, -1]] as const) {
    let best = -1, value = -Infinity;
    for (let v = 0; v < mesh.originalCount; v++) {
      const p = mesh.positions;
      const s = sign * (p[3 * v]! * axis[0]! + p[3 * v + 1]! * axis[1]! + p[3 * v + 2]! * axis[2]!);
      if (s > value && !out.includes(v)) { value = s; best = v; }
    }
    out.push(best);
  }
  if (out.includes(-1)) throw new InvalidInputError(field, 'needs at least four vertices for its topmost, rightmost, bottommost and leftmost');
  return out;
}

/** The four stretches of the loop, each a shortest path of edges kept off the loop so far and off the other corners. */
function loopStretches(mesh: PolyMesh, corners: number[], field: string): number[][] {
  const all = mesh.faces.map((_, f) => f);
  const used = new Set<number>(corners);
  const stretches: number[][] = [];
  for (let s = 0; s < 4; s++) {
    const from = corners[s]!, to = corners[(s + 1) % 4]!;
    // a view of the whole surface whose "boundary" is what the path must stop at: its end, the corners, the loop so far
    const stops = [from, to, ...[...used].filter((v) => v !== from && v !== to)];
    const found = edgePathsFrom(new SheetView(mesh, all, stops), from).find((p) => p.to === to);
    if (!found) throw new InvalidInputError(field, `no path of edges joins its extreme vertices ${from} and ${to} off the loop so far: the front and back cannot be cut`);
    for (const v of found.path) used.add(v);
    stretches.push(found.path);
  }
  return stretches;
}

/** The faces left of the loop (flood fill from the face left of its first edge, not across it) and the rest. */
function sides(mesh: PolyMesh, loop: number[]): [number[], number[]] {
  const cut = new Set<number>();
  for (let k = 0; k < loop.length; k++) {
    const u = loop[k]!, w = loop[(k + 1) % loop.length]!;
    cut.add(Math.min(u, w) * 0x4000000 + Math.max(u, w));
  }
  const inside = new Set<number>([mesh.faceLeftOf(loop[0]!, loop[1]!)]), queue = [...inside];
  while (queue.length > 0) {
    const cycle = mesh.faces[queue.pop()!]!;
    for (let k = 0; k < cycle.length; k++) {
      const u = cycle[k]!, w = cycle[(k + 1) % cycle.length]!, g = mesh.faceLeftOf(w, u);
      if (inside.has(g) || cut.has(Math.min(u, w) * 0x4000000 + Math.max(u, w))) continue;
      inside.add(g); queue.push(g);
    }
  }
  const rest = mesh.faces.map((_, f) => f).filter((f) => mesh.faces[f] && !inside.has(f));
  return [[...inside], rest];
}

/** Both objects cut front and back, matched: the two pairs of sheets. */
export function cutFrontBack(A: PolyMesh, B: PolyMesh, up: Vec3Like, right: Vec3Like): Array<{ a: SheetView; b: SheetView }> {
  const sa = loopStretches(A, extremes(A, up, right, 'a'), 'a'), sb = loopStretches(B, extremes(B, up, right, 'b'), 'b');
  const loops: number[][] = [[], []];
  for (let s = 0; s < 4; s++) {
    matchPaths(A, sa[s]!, B, sb[s]!);
    loops[0]!.push(...sa[s]!.slice(0, -1)); loops[1]!.push(...sb[s]!.slice(0, -1));
  }
  const [la, lb] = loops as [number[], number[]];
  const [frontA, backA] = sides(A, la), [frontB, backB] = sides(B, lb);
  return [
    { a: new SheetView(A, frontA, la), b: new SheetView(B, frontB, lb) },
    { a: new SheetView(A, backA, la.slice().reverse()), b: new SheetView(B, backB, lb.slice().reverse()) },
  ];
}
