/**
 * Meshes and small vector steps the deform tests share: closed-form meshes (a strip of
 * triangles, a grid, a tube, a tetrahedron) and seeded random ones for the properties.
 */
import fc from 'fast-check';
import type { TriangleMesh } from '../../../src/engine/index';

export function mesh(positions: ArrayLike<number>, indices: ArrayLike<number>): TriangleMesh {
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) };
}

/**
 * A strip of triangles (j, j+1, j+2), vertices 0 .. count-1 along x, zig-zagging in y:
 * its edges are (j, j+1) and (j, j+2), so vertex j is ceil(j / 2) edges from vertex 0.
 */
export function strip(count: number): TriangleMesh {
  const p: number[] = [], idx: number[] = [];
  for (let j = 0; j < count; j++) p.push(j / 2, j % 2, 0);
  for (let j = 0; j + 2 < count; j++) idx.push(j, j + 1, j + 2);
  return mesh(p, idx);
}

/** An nx by ny grid of unit squares in the xy-plane, two triangles each, counter-clockwise seen from +z. */
export function gridMesh(nx: number, ny: number): TriangleMesh {
  const p: number[] = [], idx: number[] = [];
  for (let j = 0; j <= ny; j++) for (let i = 0; i <= nx; i++) p.push(i, j, 0);
  const at = (i: number, j: number) => j * (nx + 1) + i;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) idx.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  }
  return mesh(p, idx);
}

/** A tube of `rings` rings of `around` vertices, radius r, z from 0 to length, outward-facing triangles. */
export function tube(rings: number, around: number, r = 1, length = 4): TriangleMesh {
  const p = new Float64Array(rings * around * 3);
  const idx: number[] = [];
  for (let k = 0; k < rings; k++) {
    for (let j = 0; j < around; j++) {
      const a = (2 * Math.PI * j) / around, o = 3 * (k * around + j);
      p[o] = r * Math.cos(a); p[o + 1] = r * Math.sin(a); p[o + 2] = (length * k) / (rings - 1);
      if (k + 1 < rings) {
        const v = k * around + j, w = k * around + ((j + 1) % around);
        idx.push(v, w, w + around, v, w + around, v + around);
      }
    }
  }
  return { positions: p, indices: Uint32Array.from(idx) };
}

/** A tetrahedron, its four faces counter-clockwise seen from outside. */
export function tetrahedron(): TriangleMesh {
  return mesh([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
}

/** Random meshes of 2 to `maxVertices` vertices in [-5, 5]^3 and up to 3 triangles a vertex (may be disconnected). */
export function randomMesh(maxVertices = 16): fc.Arbitrary<TriangleMesh> {
  return fc.integer({ min: 3, max: maxVertices }).chain((count) => {
    const vertex = fc.integer({ min: 0, max: count - 1 });
    const triangle = fc.tuple(vertex, vertex, vertex).filter(([a, b, c]) => a !== b && b !== c && a !== c);
    const coordinate = fc.double({ min: -5, max: 5, noNaN: true });
    return fc.record({
      positions: fc.array(coordinate, { minLength: 3 * count, maxLength: 3 * count }),
      triangles: fc.array(triangle, { minLength: 0, maxLength: 3 * count }),
    }).map(({ positions, triangles }) => mesh(positions, triangles.flat()));
  });
}

export const dot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;

/**
 * A double spread evenly over [min, max] (fast-check's fc.double leans hard towards 0 and
 * tiny magnitudes, which would leave most bends unbent and most turns straight), with the
 * ends themselves now and then.
 */
export function uniform(min: number, max: number): fc.Arbitrary<number> {
  const steps = 1 << 30;
  return fc.oneof(
    { weight: 20, arbitrary: fc.integer({ min: 0, max: steps }).map((k) => min + ((max - min) * k) / steps) },
    { weight: 1, arbitrary: fc.constantFrom(min, max) },
  );
}
