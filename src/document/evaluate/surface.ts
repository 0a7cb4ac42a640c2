import {
  createMeshAdjacency, downhillPath, surfacePath, vertexNormals,
  type InvalidInputError, type MeshAdjacency, type TriangleMesh,
} from '../../engine/index';
import type { MeshSource, Vec3 } from '../schema/index';
import { baseMesh } from './mesh';
import { memoize } from './memo';

/**
 * A mesh as the path tools walk it: the mesh at rest (its stack is not applied: the surface
 * the paths run on is the one made or imported), its face adjacency and vertex normals, built
 * once per source so each path is linear in the faces it crosses.
 */
export interface Surface {
  readonly mesh: TriangleMesh;
  readonly adjacency: MeshAdjacency;
  readonly normals: Float64Array;
}

export const surfaceOf = memoize((source: MeshSource): Surface => {
  const mesh = baseMesh(source);
  return { mesh, adjacency: createMeshAdjacency(mesh), normals: vertexNormals(mesh) };
});

/** A path found on a surface: across between two vertices, or downhill from a dropped point. */
export type SurfacePathResult =
  | { readonly kind: 'across'; readonly from: number; readonly to: number; readonly points: Float64Array; readonly lengthM: number }
  | { readonly kind: 'downhill'; readonly start: Vec3; readonly points: Float64Array; readonly lengthM: number };

/** The length of a polyline of flat xyz points, in the points' units. */
export function polylineLength(points: ArrayLike<number>): number {
  let length = 0;
  for (let i = 3; i < points.length; i += 3) length += Math.hypot(points[i]! - points[i - 3]!, points[i + 1]! - points[i - 2]!, points[i + 2]! - points[i - 1]!);
  return length;
}

/** The engine's refusal in the animator's words, or a plain error rethrown. */
function reason(error: unknown): string {
  if ((error as InvalidInputError)?.name === 'InvalidInputError') return (error as Error).message;
  throw error;
}

/**
 * The engine's surfacePath from vertex `from` to vertex `to` (the plane through both, normal
 * to their averaged vertex normals, walked face to face), or why there is none, in words.
 */
export function pathAcross(surface: Surface, from: number, to: number): SurfacePathResult | { refusal: string } {
  if (from === to) return { refusal: `pick a second vertex: the path needs two different ones (both clicks were vertex ${from})` };
  try {
    const points = surfacePath(surface.mesh, from, to, { adjacency: surface.adjacency, normals: surface.normals });
    return { kind: 'across', from, to, points, lengthM: polylineLength(points) };
  } catch (error) {
    return { refusal: `No path across from vertex ${from} to vertex ${to}: ${reason(error)}` };
  }
}

/**
 * The engine's downhillPath from `start` on face `face` (the chapter's -((n x up) x n), up +y,
 * followed across faces to a minimum, a level face or the edge), or why there is none.
 */
export function downhillFrom(surface: Surface, start: Vec3, face?: number): SurfacePathResult | { refusal: string } {
  try {
    const points = downhillPath(surface.mesh, start, { adjacency: surface.adjacency, face });
    if (points.length < 6) return { refusal: 'The ball does not roll from there: it was dropped at a hollow or on level ground. Drop it higher up a slope.' };
    return { kind: 'downhill', start, points, lengthM: polylineLength(points) };
  } catch (error) {
    return { refusal: `The ball cannot be dropped there: ${reason(error)}` };
  }
}

/**
 * The faces bucketed in a uniform grid of cubes (each face in every cube its bounding box
 * meets), the cube's side twice the mean face's bounding-box size, once per surface: a point
 * on or near the surface finds its nearest face among a few dozen.
 */
interface FaceGrid {
  readonly cellM: number;
  readonly cells: Map<number, number[]>;
}

/** A cube's key: 17 bits an axis (cubes -65 536 to 65 535: a mesh's extent is far fewer of its mean face), 51 bits in all, exact in a double. */
const cellKey = (i: number, j: number, k: number): number => ((i + 65536) * 131072 + (j + 65536)) * 131072 + (k + 65536);

const faceGrid = memoize((surface: Surface): FaceGrid => {
  const { positions: p, indices } = surface.mesh;
  const faces = indices.length / 3;
  const boxes = new Float64Array(6 * faces);
  let size = 0;
  for (let f = 0; f < faces; f++) {
    for (let c = 0; c < 3; c++) {
      const a = p[3 * indices[3 * f]! + c]!, b = p[3 * indices[3 * f + 1]! + c]!, d = p[3 * indices[3 * f + 2]! + c]!;
      boxes[6 * f + c] = Math.min(a, b, d);
      boxes[6 * f + 3 + c] = Math.max(a, b, d);
      size += (boxes[6 * f + 3 + c]! - boxes[6 * f + c]!) / (3 * faces);
    }
  }
  const cellM = Math.max(2 * size, 1e-9);
  const cells = new Map<number, number[]>();
  for (let f = 0; f < faces; f++) {
    const lo = [0, 1, 2].map((c) => Math.floor(boxes[6 * f + c]! / cellM)), hi = [0, 1, 2].map((c) => Math.floor(boxes[6 * f + 3 + c]! / cellM));
    for (let i = lo[0]!; i <= hi[0]!; i++) {
      for (let j = lo[1]!; j <= hi[1]!; j++) {
        for (let k = lo[2]!; k <= hi[2]!; k++) {
          const key = cellKey(i, j, k);
          const list = cells.get(key);
          if (list) list.push(f); else cells.set(key, [f]);
        }
      }
    }
  }
  return { cellM, cells };
});

/**
 * The nearest point of the surface to `point`: its face, its barycentric coordinates there
 * and its distance (Ericson, Real-Time Collision Detection, 5.1.5: the point's nearest point
 * on each triangle, by Voronoi regions). The faces are searched in shells of grid cubes round
 * the point's (faceGrid), outwards until no nearer face can lie further out; a point far off
 * the mesh falls back to every face.
 */
export function nearestOnSurface(surface: Surface, point: ArrayLike<number>): { face: number; barycentric: Float64Array; distanceM: number } {
  const { positions: p, indices } = surface.mesh;
  const x = point[0]!, y = point[1]!, z = point[2]!;
  const { cellM, cells } = faceGrid(surface);
  let best = Infinity, face = 0;
  const bary = new Float64Array(3), barycentric = new Float64Array(3);
  const tryFace = (f: number) => {
    const d = closestOnTriangle(p, indices[3 * f]!, indices[3 * f + 1]!, indices[3 * f + 2]!, x, y, z, bary);
    if (d < best) { best = d; face = f; barycentric.set(bary); }
  };
  const ci = Math.floor(x / cellM), cj = Math.floor(y / cellM), ck = Math.floor(z / cellM);
  // shell r holds the cubes at Chebyshev distance r: every point of a cube further out is at least r cubes away
  for (let r = 0; r <= 8 && !(best <= ((r - 1) * cellM) ** 2); r++) {
    for (let i = ci - r; i <= ci + r; i++) {
      for (let j = cj - r; j <= cj + r; j++) {
        for (let k = ck - r; k <= ck + r; k++) {
          if (Math.max(Math.abs(i - ci), Math.abs(j - cj), Math.abs(k - ck)) !== r) continue;
          for (const f of cells.get(cellKey(i, j, k)) ?? []) tryFace(f);
        }
      }
    }
  }
  if (!(best <= (8 * cellM) ** 2)) for (let f = 0; f < indices.length / 3; f++) tryFace(f);
  return { face, barycentric, distanceM: Math.sqrt(best) };
}

/**
 * The surface normal at `point` (on or near the mesh): at its nearest point on the surface
 * (nearestOnSurface), the vertex normals of that face blended by the barycentric coordinates
 * there, made unit length (Phong's normal interpolation, so the normal turns smoothly from
 * face to face as the shading does).
 */
export function surfaceNormalAt(surface: Surface, point: ArrayLike<number>, out = new Float64Array(3)): Float64Array {
  const { indices } = surface.mesh;
  const n = surface.normals;
  const { face, barycentric } = nearestOnSurface(surface, point);
  out.fill(0);
  for (let k = 0; k < 3; k++) {
    const v = indices[3 * face + k]!;
    for (let c = 0; c < 3; c++) out[c]! += barycentric[k]! * n[3 * v + c]!;
  }
  const length = Math.hypot(out[0]!, out[1]!, out[2]!);
  if (length > 0) for (let c = 0; c < 3; c++) out[c]! /= length;
  return out;
}

/** The squared distance from (x, y, z) to triangle (a, b, c) of positions `p`; its nearest point's barycentrics into `bary`. */
function closestOnTriangle(p: ArrayLike<number>, a: number, b: number, c: number, x: number, y: number, z: number, bary: Float64Array): number {
  const ax = p[3 * a]!, ay = p[3 * a + 1]!, az = p[3 * a + 2]!;
  const abx = p[3 * b]! - ax, aby = p[3 * b + 1]! - ay, abz = p[3 * b + 2]! - az;
  const acx = p[3 * c]! - ax, acy = p[3 * c + 1]! - ay, acz = p[3 * c + 2]! - az;
  const apx = x - ax, apy = y - ay, apz = z - az;
  const d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
  let v: number, w: number;
  if (d1 <= 0 && d2 <= 0) { v = 0; w = 0; } else {
    const bpx = x - p[3 * b]!, bpy = y - p[3 * b + 1]!, bpz = z - p[3 * b + 2]!;
    const d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
    const cpx = x - p[3 * c]!, cpy = y - p[3 * c + 1]!, cpz = z - p[3 * c + 2]!;
    const d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
    const vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) { v = 1; w = 0; }
    else if (d6 >= 0 && d5 <= d6) { v = 0; w = 1; }
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) { v = d1 / (d1 - d3); w = 0; }
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) { v = 0; w = d2 / (d2 - d6); }
    else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) { w = (d4 - d3) / (d4 - d3 + (d5 - d6)); v = 1 - w; }
    else { const denom = 1 / (va + vb + vc); v = vb * denom; w = vc * denom; }
  }
  bary[0] = 1 - v - w; bary[1] = v; bary[2] = w;
  const qx = ax + v * abx + w * acx - x, qy = ay + v * aby + w * acy - y, qz = az + v * abz + w * acz - z;
  return qx * qx + qy * qy + qz * qz;
}
