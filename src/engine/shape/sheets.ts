/**
 * Recursive sheets, the chapter's answer to the sphere merge's "plethora of new edges": "each
 * object is reduced to 2D polygonal meshes. Meshes from each object are matched by associating
 * the boundary vertices and adding new ones when necessary. The meshes are then similarly split
 * and the procedure is recursively applied until everything has been reduced to triangles."
 *
 * 1. Each object is cut into a front and a back mesh along "the shortest paths between the
 *    topmost, bottommost, leftmost, and rightmost vertices", appended into one loop (each path
 *    kept off the vertices of the ones before it); the two loops' four stretches are matched by
 *    matchBoundaryCounts, so that the extreme vertices correspond.
 * 2. A pair of matched sheets (disks whose boundaries have as many vertices, the k-th of one
 *    associated with the k-th of the other): "one mesh is chosen for division, and a path of
 *    edges is found across it", between two boundary vertices "across the boundary from each
 *    other"; "then a path across the mesh it is associated with must be established between
 *    corresponding vertices. This may require creating new vertices and new edges." Here the
 *    candidates come from both sheets (candidatesThrough): paths of existing edges (a single face
 *    offers chords across itself instead), each with its partner, the other sheet's path of
 *    existing edges between the corresponding vertices where there is one, else a crossing path
 *    through new edges and vertices (sheetPaths.ts). The most even splits of the boundary come
 *    first; among them the pair of paths whose inner vertex counts differ least (each vertex the
 *    matching adds is a new one). The paths' counts are matched (matchPaths: matchBoundaryCounts
 *    on their normalized lengths), and both sheets split in two along them.
 * 3. Once both sheets of a pair are single faces (convex polygons with matched corners), both
 *    get one triangulation: ears cut where the triangle has area in both, else a fan from a new
 *    vertex at the center of what is left.
 * Every new vertex lies on an edge or a face of its own mesh, so on its surface; every original
 * vertex stays (A's as vertices 0 .. nA - 1).
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { requireProgress, type ProgressCallback, type Vec3Like } from '../validate';
import { PolyMesh } from './polyMesh';
import { crossingPath, edgePathsFrom, SheetView } from './sheetPaths';
import { meshAdjacency } from './sphere';
import { cutFrontBack } from './sheetCut';
import { matchPaths } from './boundaryMatch';

export interface SheetsOptions {
  /** What "top" means: the vertex furthest along it is the topmost; default +z. */
  up?: Vec3Like;
  /** What "right" means; default +x. */
  right?: Vec3Like;
  /**
   * How far the recursion is: pairs reduced to single faces (leaves done) of those and the
   * leaves the pairs still to divide will give at least (the more faces of each pair's two
   * sheets: a path across a sheet may cut a face in two, so the total can grow as it goes).
   */
  onProgress?: ProgressCallback;
}

export interface SheetsMerge {
  /** A and B cut alike: the same `indices` object. A's vertices first, as they were. */
  readonly a: TriangleMesh;
  readonly b: TriangleMesh;
  /** Vertices added to A and to B (the merged count less each original's). */
  readonly addedToA: number;
  readonly addedToB: number;
  /** Vertices that are neither A's nor B's own (on an edge or face of both): the new ones proper, as the sphere merge's crossings. */
  readonly created: number;
}

interface SheetPair { a: SheetView; b: SheetView }

/** The faces of `view` on each side of the path (a boundary-to-boundary cut), by flood fill from the boundary edges after its ends. */
function splitAlong(view: SheetView, path: number[]): [SheetView, SheetView] {
  const mesh = view.mesh, loop = view.boundary, L = loop.length;
  const cut = new Set<number>();
  for (let k = 1; k < path.length; k++) cut.add(Math.min(path[k - 1]!, path[k]!) * 0x4000000 + Math.max(path[k - 1]!, path[k]!));
  const i = view.position.get(path[0]!)!, j = view.position.get(path[path.length - 1]!)!;
  const fill = (seed: number): Set<number> => {
    const found = new Set<number>([seed]), queue = [seed];
    while (queue.length > 0) {
      const cycle = mesh.faces[queue.pop()!]!;
      for (let k = 0; k < cycle.length; k++) {
        const u = cycle[k]!, w = cycle[(k + 1) % cycle.length]!, g = mesh.faceLeftOf(w, u);
        if (!view.faces.has(g) || found.has(g) || cut.has(Math.min(u, w) * 0x4000000 + Math.max(u, w))) continue;
        found.add(g); queue.push(g);
      }
    }
    return found;
  };
  const first = fill(mesh.faceLeftOf(loop[i]!, loop[(i + 1) % L]!)), second = fill(mesh.faceLeftOf(loop[j]!, loop[(j + 1) % L]!));
  if (first.size + second.size !== view.faces.size || [...first].some((f) => second.has(f))) {
    throw new Error('recursive sheets: a path did not cut its sheet in two');
  }
  const inner = path.slice(1, path.length - 1);
  const arc = (from: number, to: number): number[] => { const out: number[] = []; for (let k = from; ; k = (k + 1) % L) { out.push(loop[k]!); if (k === to) break; } return out; };
  return [new SheetView(mesh, first, [...arc(i, j), ...inner.slice().reverse()]), new SheetView(mesh, second, [...arc(j, i), ...inner])];
}

/** The sheet after its faces changed (chords): the same boundary, its live faces. */
function refreshed(view: SheetView, split: Map<number, [number, number]>): SheetView {
  const faces: number[] = [];
  const add = (f: number): void => { const c = split.get(f); if (c) { add(c[0]); add(c[1]); } else faces.push(f); };
  for (const f of view.faces) add(f);
  return new SheetView(view.mesh, faces, view.boundary);
}

/**
 * The path of `view` between two of its boundary vertices found by crossingPath, made real:
 * midpoints inserted, chords cut (recorded in `split`); its vertices, or null when there is none.
 */
function realizeCrossing(view: SheetView, from: number, to: number, split: Map<number, [number, number]>): number[] | null {
  const steps = crossingPath(view, from, to);
  if (!steps) return null;
  const mesh = view.mesh;
  const path = steps.map((s) => (s.vertex >= 0 ? s.vertex : mesh.insertOnEdge(s.u, s.w, 0.5)));
  // the live face, among those a chord of this path split face f into, that holds both ends of the next chord
  const leaf = (f: number, p: number, q: number): number => {
    const c = split.get(f);
    if (!c) return f;
    return containsBoth(mesh, c[0], p, q, split) ? leaf(c[0], p, q) : leaf(c[1], p, q);
  };
  for (let k = 1; k < steps.length; k++) {
    if (steps[k]!.face < 0) continue;
    const f = leaf(steps[k]!.face, path[k - 1]!, path[k]!);
    split.set(f, mesh.splitFace(f, path[k - 1]!, path[k]!));
  }
  return path;
}

/** Whether some live face descended from f holds both p and q. */
function containsBoth(mesh: PolyMesh, f: number, p: number, q: number, split: Map<number, [number, number]>): boolean {
  const c = split.get(f);
  if (!c) return mesh.faces[f]!.includes(p) && mesh.faces[f]!.includes(q);
  return containsBoth(mesh, c[0], p, q, split) || containsBoth(mesh, c[1], p, q, split);
}

interface Candidate {
  x: SheetView; y: SheetView; path: number[]; partner: number[] | null; balance: number; mismatch: number; length: number;
  /** For a sheet of one face: the path is a new chord across it (this face), else -1. */
  chord: number;
}

/**
 * Candidates for dividing through x, into out: x's paths of existing edges from up to four
 * boundary vertices spread round it (or, x a single face, chords across it from four of its
 * vertices, each leaving two faces of three corners), each with its partner in y, y's path of
 * existing edges between the corresponding vertices (null where there is none).
 */
function candidatesThrough(x: SheetView, y: SheetView, out: Candidate[]): void {
  const L = x.boundary.length;
  const single = x.faces.size === 1 ? [...x.faces][0]! : -1;
  const sides = single >= 0 ? x.mesh.sides(single) : null;
  const starts = new Set<number>();
  for (let s = 0; s < 4; s++) {
    // from a quarter of the way round, the next boundary vertex that can start a path (with an inner edge, or any of a single face)
    for (let k = 0; k < L; k++) {
      const v = x.boundary[(Math.floor((s * L) / 4) + k) % L]!;
      if (sides || x.neighbours(v).length > 0) { starts.add(v); break; }
    }
  }
  for (const from of starts) {
    const i = x.position.get(from)!;
    const partners = new Map<number, number[]>();
    for (const c of edgePathsFrom(y, y.boundary[i]!)) partners.set(y.position.get(c.to)!, c.path);
    const push = (path: number[], length: number, chord: number) => {
      const j = x.position.get(path[path.length - 1]!)!, gap = Math.abs(i - j), partner = partners.get(j) ?? null;
      out.push({ x, y, path, partner, balance: Math.min(gap, L - gap), mismatch: partner ? Math.abs(partner.length - path.length) : L, length, chord });
    };
    if (sides) {
      // one face: a new chord to every vertex of it that shares no side with this one (so the chord cuts it in two convex faces)
      const cycle = x.mesh.faces[single]!, a = cycle.indexOf(from);
      for (let b = 0; b < cycle.length; b++) {
        const ai = [sides[2 * a]!, sides[2 * a + 1]!];
        if (!ai.includes(sides[2 * b]!) && !ai.includes(sides[2 * b + 1]!) && x.mesh.canSplit(single, from, cycle[b]!)) {
          push([from, cycle[b]!], x.mesh.distance(from, cycle[b]!), single);
        }
      }
    } else {
      for (const c of edgePathsFrom(x, from)) push(c.path, c.length, -1);
    }
  }
}

/**
 * Divides the pair ("one mesh is chosen for division, and a path of edges is found across
 * it"): candidates through either sheet (candidatesThrough), the partner a crossing path (new
 * edges and vertices) where there is no path of existing edges. Tried in this order: an even
 * split first (at least half the most even one's), then the fewest vertices to add (inner
 * vertex counts of the two paths closest: every vertex matchPaths adds is new), then the most
 * even, then the shortest. The halves of a and of b, or null.
 */
function divide(a: SheetView, b: SheetView): [SheetView, SheetView, SheetView, SheetView] | null {
  const candidates: Candidate[] = [];
  candidatesThrough(a, b, candidates);
  candidatesThrough(b, a, candidates);
  const even = Math.max(0, ...candidates.map((c) => c.balance)) / 2;
  candidates.sort((p, q) => Number(q.balance >= even) - Number(p.balance >= even) || p.mismatch - q.mismatch || q.balance - p.balance || p.length - q.length);
  for (const c of candidates.slice(0, 24)) {
    const { x, y } = c;
    const i = x.position.get(c.path[0]!)!, j = x.position.get(c.path[c.path.length - 1]!)!;
    const split = new Map<number, [number, number]>();
    const py = c.partner ? c.partner.slice() : realizeCrossing(y, y.boundary[i]!, y.boundary[j]!, split);
    if (!py) continue;
    const px = c.path.slice();
    const splitX = new Map<number, [number, number]>();
    if (c.chord >= 0) splitX.set(c.chord, x.mesh.splitFace(c.chord, px[0]!, px[1]!));
    matchPaths(x.mesh, px, y.mesh, py);
    const [x1, x2] = splitAlong(refreshed(x, splitX), px), [y1, y2] = splitAlong(refreshed(y, split), py);
    return x === a ? [x1, x2, y1, y2] : [y1, y2, x1, x2];
  }
  return null;
}

/** Both single faces: one triangulation for both, as pairs of A and B vertices into `out`. */
function triangulateBoth(a: SheetView, b: SheetView, out: number[]): void {
  const ma = a.mesh, mb = b.mesh;
  const la = a.boundary.slice(), lb = b.boundary.slice();
  const emit = (p: number, q: number, r: number): void => { out.push(la[p]!, lb[p]!, la[q]!, lb[q]!, la[r]!, lb[r]!); };
  const proper = (p: number, q: number, r: number) => !ma.thin(la[p]!, la[q]!, la[r]!) && !mb.thin(lb[p]!, lb[q]!, lb[r]!);
  const live = la.map((_, k) => k);
  // ears, while few: an ear is proper in both and leaves a polygon with three corners in both
  const corners = (m: PolyMesh, l: number[], list: number[]) => m.corners(list.map((k) => l[k]!));
  while (live.length > 3 && live.length <= 12) {
    let ear = -1;
    for (let i = 0; i < live.length && ear < 0; i++) {
      const p = live[(i + live.length - 1) % live.length]!, q = live[i]!, r = live[(i + 1) % live.length]!;
      if (!proper(p, q, r)) continue;
      const rest = live.filter((_, k) => k !== i);
      if (corners(ma, la, rest) >= 3 && corners(mb, lb, rest) >= 3) ear = i;
    }
    if (ear < 0) break;
    emit(live[(ear + live.length - 1) % live.length]!, live[ear]!, live[(ear + 1) % live.length]!);
    live.splice(ear, 1);
  }
  if (live.length === 3 && proper(live[0]!, live[1]!, live[2]!)) { emit(live[0]!, live[1]!, live[2]!); return; }
  // a fan from a new vertex at the center of what is left (convex with three corners in both: the center is inside)
  const ca = ma.insertAtCenterOf(live.map((k) => la[k]!)), cb = mb.insertAtCenterOf(live.map((k) => lb[k]!));
  for (let i = 0; i < live.length; i++) {
    out.push(ca, cb, la[live[i]!]!, lb[live[i]!]!, la[live[(i + 1) % live.length]!]!, lb[live[(i + 1) % live.length]!]!);
  }
}

function requireGenusZero(mesh: TriangleMesh, field: string): void {
  const n = requireMesh(mesh, field);
  const { edgeCount } = meshAdjacency(mesh.indices, field);
  const chi = n - edgeCount + mesh.indices.length / 3;
  if (chi !== 2) throw new InvalidInputError(field, `must be one closed surface of genus 0 with every vertex in a triangle: V - E + F = ${chi}, not 2`, 'invalid', { chi });
}

/**
 * Both meshes (closed, counter-clockwise outside, genus 0) given one topology by recursive
 * sheets (module comment). Refused (field 'a' / 'b'): a mesh that is not closed, oriented and
 * genus 0; one whose four extreme vertices are not distinct or cannot be joined into a loop;
 * a pair the recursion finds no path for.
 */
export function mergeBySheets(meshA: TriangleMesh, meshB: TriangleMesh, options: SheetsOptions = {}): SheetsMerge {
  requireGenusZero(meshA, 'a');
  requireGenusZero(meshB, 'b');
  const A = new PolyMesh(meshA.positions, meshA.indices), B = new PolyMesh(meshB.positions, meshB.indices);

  const onProgress = requireProgress(options.onProgress);
  const stack: SheetPair[] = cutFrontBack(A, B, options.up ?? [0, 0, 1], options.right ?? [1, 0, 0]);
  const pairs: number[] = [];
  let work = 0, leaves = 0, waiting = 0;
  // a pair of |a| and |b| faces ends as max(|a|, |b|) leaves or more (each leaf one face of each)
  const leavesOf = (pair: SheetPair) => Math.max(pair.a.faces.size, pair.b.faces.size);
  for (const pair of stack) waiting += leavesOf(pair);
  const limit = 8 * (meshA.indices.length + meshB.indices.length) + 64;
  while (stack.length > 0) {
    const { a, b } = stack.pop()!;
    if (++work > limit) throw new InvalidInputError('b', 'recursive sheets did not reduce the meshes to triangles (the pairs keep dividing)');
    waiting -= Math.max(a.faces.size, b.faces.size);
    if (a.faces.size === 1 && b.faces.size === 1) {
      triangulateBoth(a, b, pairs);
      leaves++;
      if (onProgress && (leaves & 63) === 0) onProgress(leaves, leaves + waiting);
      continue;
    }
    const halves = divide(a, b);
    if (!halves) throw new InvalidInputError('b', `recursive sheets found no pair of paths across two matched sheets (${a.faces.size} and ${b.faces.size} faces)`);
    stack.push({ a: halves[0], b: halves[2] }, { a: halves[1], b: halves[3] });
    waiting += leavesOf(stack[stack.length - 1]!) + leavesOf(stack[stack.length - 2]!);
  }
  onProgress?.(leaves, leaves);
  return assemble(A, B, pairs);
}

/** The merged meshes from the triangles as (A vertex, B vertex) pairs: A's originals keep their numbers. */
function assemble(A: PolyMesh, B: PolyMesh, pairs: number[]): SheetsMerge {
  const ids = new Map<number, number>(), partner = new Map<number, number>(), partnerB = new Map<number, number>();
  const nA = A.originalCount, nB = B.originalCount;
  let next = nA, created = 0;
  const indices = new Uint32Array(pairs.length / 2);
  for (let k = 0; k < pairs.length; k += 2) {
    const va = pairs[k]!, vb = pairs[k + 1]!, key = va * 0x4000000 + vb;
    let id = ids.get(key);
    if (id === undefined) {
      if (partner.has(va) || partnerB.has(vb)) throw new Error('recursive sheets: a vertex matched to two of the other mesh');
      partner.set(va, vb); partnerB.set(vb, va);
      id = va < nA ? va : next++;
      if (va >= nA && vb >= nB) created++;
      ids.set(key, id);
    }
    indices[k / 2] = id;
  }
  const pa = new Float64Array(3 * next), pb = new Float64Array(3 * next);
  for (const [key, id] of ids) {
    const va = Math.floor(key / 0x4000000), vb = key - va * 0x4000000;
    for (let d = 0; d < 3; d++) { pa[3 * id + d] = A.positions[3 * va + d]!; pb[3 * id + d] = B.positions[3 * vb + d]!; }
  }
  return { a: { positions: pa, indices }, b: { positions: pb, indices }, addedToA: next - nA, addedToB: next - nB, created };
}

/** The contract's form: [A, B] cut alike by recursive sheets, one index buffer (mergeBySheets). */
export function sheetsCorrespondence(a: TriangleMesh, b: TriangleMesh, options: SheetsOptions = {}): [TriangleMesh, TriangleMesh] {
  const m = mergeBySheets(a, b, options);
  return [m.a, m.b];
}
