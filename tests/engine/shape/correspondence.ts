/**
 * Checks shared by the tests of the correspondences that give two meshes one topology (the
 * sphere merge, recursive sheets), written from the definitions and not from the engine's code:
 * a closed 2-manifold of Euler characteristic 2, every vertex on its own original surface,
 * every original vertex kept, the same area as the original.
 */
import { expect } from 'vitest';
import type { TriangleMesh } from '../../../src/engine/index';
import { distanceToSurface, isClosedOriented } from './meshes';

type V3 = [number, number, number];

/** The size the tolerances are taken against: the bounding box's diagonal. */
export function diagonal(mesh: TriangleMesh): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3]!, mesh.positions[i]!); hi[i % 3] = Math.max(hi[i % 3]!, mesh.positions[i]!);
  }
  return Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
}

/** V - E + F over the vertices the triangles use (E counted once per undirected edge). */
export function eulerCharacteristic(indices: Uint32Array): number {
  const edges = new Set<string>(), vertices = new Set<number>();
  for (let t = 0; t < indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const u = indices[t + k]!, w = indices[t + ((k + 1) % 3)]!;
      vertices.add(u);
      edges.add(u < w ? `${u},${w}` : `${w},${u}`);
    }
  }
  return vertices.size - edges.size + indices.length / 3;
}

/** The sum of the triangles' areas, |(b - a) x (c - a)| / 2. */
export function surfaceArea(mesh: TriangleMesh): number {
  const p = mesh.positions, idx = mesh.indices;
  let area = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = 3 * idx[t]!, b = 3 * idx[t + 1]!, c = 3 * idx[t + 2]!;
    const u = [p[b]! - p[a]!, p[b + 1]! - p[a + 1]!, p[b + 2]! - p[a + 2]!], v = [p[c]! - p[a]!, p[c + 1]! - p[a + 1]!, p[c + 2]! - p[a + 2]!];
    area += Math.hypot(u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!) / 2;
  }
  return area;
}

/** Triangles whose central projection from `center` is not counter-clockwise on the sphere (det of the directions <= 0). */
export function flippedSeenFrom(mesh: TriangleMesh, center: V3): number {
  const p = mesh.positions, idx = mesh.indices;
  const dir = (v: number): V3 => {
    const x = p[3 * v]! - center[0], y = p[3 * v + 1]! - center[1], z = p[3 * v + 2]! - center[2], l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l];
  };
  let flipped = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = dir(idx[t]!), b = dir(idx[t + 1]!), c = dir(idx[t + 2]!);
    const det = a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    if (!(det > 0)) flipped++;
  }
  return flipped;
}

/**
 * The common-topology contract: one index buffer, as many positions in both, a closed,
 * consistently oriented 2-manifold with Euler characteristic 2 and no vertex left unused,
 * every vertex on its own original surface (to 1e-9 of its size), every original vertex among
 * the vertices (exactly), and the same area as each original (1e-9 relative).
 */
export function expectCommonTopology(originalA: TriangleMesh, originalB: TriangleMesh, a: TriangleMesh, b: TriangleMesh): void {
  expect(b.indices).toBe(a.indices);
  expect(b.positions.length).toBe(a.positions.length);
  const n = a.positions.length / 3;
  expect(isClosedOriented(a.indices)).toBe(true);
  expect(eulerCharacteristic(a.indices)).toBe(2);
  expect(new Set(a.indices).size).toBe(n);
  for (const [original, result] of [[originalA, a], [originalB, b]] as const) {
    const size = diagonal(original);
    let worst = 0;
    for (let v = 0; v < n; v++) {
      worst = Math.max(worst, distanceToSurface(original, result.positions[3 * v]!, result.positions[3 * v + 1]!, result.positions[3 * v + 2]!));
    }
    expect(worst / size).toBeLessThan(1e-9);
    const kept = new Set<string>();
    for (let v = 0; v < n; v++) kept.add(`${result.positions[3 * v]},${result.positions[3 * v + 1]},${result.positions[3 * v + 2]}`);
    for (let v = 0; v < original.positions.length / 3; v++) {
      expect(kept.has(`${original.positions[3 * v]},${original.positions[3 * v + 1]},${original.positions[3 * v + 2]}`)).toBe(true);
    }
    expect(Math.abs(surfaceArea(result) - surfaceArea(original)) / surfaceArea(original)).toBeLessThan(1e-9);
  }
}
