/**
 * The one triangle mesh shape of the engine, in three.js BufferGeometry's layout so that a
 * mesh goes to the GPU as it is: 3 numbers a vertex, 3 indices a triangle, counter-clockwise
 * seen from outside. Also the checks every function that takes a mesh or flat positions
 * makes, and vertex normals.
 */
import { InvalidInputError } from './errors';

/** 3 numbers a vertex (vertex v at 3v), 3 indices a triangle, counter-clockwise = outside. */
export interface TriangleMesh {
  positions: Float64Array;
  indices: Uint32Array;
}

/**
 * Throws unless `values` is a Float64Array whose length is a multiple of `stride` and whose
 * every number is finite; returns the number of points (length / stride). The field named
 * is `field`; the point and coordinate at fault go in the message and details.
 */
export function requireFlatPoints(values: unknown, stride: number, field: string): number {
  if (!(values instanceof Float64Array)) {
    throw new InvalidInputError(field, `must be a Float64Array of ${stride} numbers a point`);
  }
  if (values.length % stride !== 0) {
    throw new InvalidInputError(field, `must hold ${stride} numbers a point, got a length of ${values.length}`, 'invalid', { length: values.length });
  }
  // v * 0 is 0 for every finite v and NaN for NaN and both infinities, and a NaN stays in a
  // sum: one pass of multiply-adds in four independent sums (so that no add waits on the one
  // before), the culprit looked for only when there is one
  let c0 = 0, c1 = 0, c2 = 0, c3 = 0, i = 0;
  for (const end = values.length & ~3; i < end; i += 4) {
    c0 += values[i]! * 0; c1 += values[i + 1]! * 0; c2 += values[i + 2]! * 0; c3 += values[i + 3]! * 0;
  }
  for (; i < values.length; i++) c0 += values[i]! * 0;
  const check = c0 + c1 + c2 + c3;
  if (check !== 0) {
    for (let k = 0; k < values.length; k++) {
      const v = values[k]!;
      if (v * 0 !== 0) {
        const point = Math.floor(k / stride);
        throw new InvalidInputError(field, `point ${point}, coordinate ${'xyz'[k % stride]}, must be a finite number, got ${v}`,
          'not-finite', { index: point, value: String(v) });
      }
    }
  }
  return values.length / stride;
}

/** Throws unless `out` is a Float64Array of exactly `length` numbers. */
export function requireOut(out: unknown, length: number, field = 'out'): Float64Array {
  if (!(out instanceof Float64Array)) throw new InvalidInputError(field, `must be a Float64Array of ${length} numbers`);
  if (out.length !== length) {
    throw new InvalidInputError(field, `must have ${length} numbers (as many as the input), got ${out.length}`, 'invalid', { needed: length, got: out.length });
  }
  return out;
}

/**
 * Throws unless `mesh` is a TriangleMesh: positions a Float64Array of finite numbers, 3 a
 * vertex; indices a Uint32Array, 3 a triangle, each naming an existing vertex. Returns the
 * vertex count. Fields: `${field}.positions`, `${field}.indices`.
 */
export function requireMesh(mesh: TriangleMesh, field = 'mesh'): number {
  if (!mesh || typeof mesh !== 'object') throw new InvalidInputError(field, 'must be a { positions, indices } mesh');
  const count = requireFlatPoints(mesh.positions, 3, `${field}.positions`);
  const indices = mesh.indices;
  if (!(indices instanceof Uint32Array)) throw new InvalidInputError(`${field}.indices`, 'must be a Uint32Array, 3 indices a triangle');
  if (indices.length % 3 !== 0) {
    throw new InvalidInputError(`${field}.indices`, `must hold 3 indices a triangle, got a length of ${indices.length}`);
  }
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= count) {
      throw new InvalidInputError(`${field}.indices`, `index ${i} is ${indices[i]}, but the mesh has ${count} vertices`,
        'out-of-range', { index: i, min: 0, max: count - 1, value: indices[i]! });
    }
  }
  return count;
}

/**
 * Unit vertex normals, 3 numbers a vertex: at each vertex the sum of the face normals of
 * the triangles around it, each weighted by its area (the cross product of two edges, which
 * is twice the area long, summed as it is), then made unit. A vertex of no non-degenerate
 * face (or whose faces' normals cancel) gets (0, 0, 0).
 */
export function vertexNormals(mesh: TriangleMesh): Float64Array {
  const count = requireMesh(mesh);
  const p = mesh.positions, idx = mesh.indices;
  const out = new Float64Array(count * 3);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t]! * 3, b = idx[t + 1]! * 3, c = idx[t + 2]! * 3;
    const ux = p[b]! - p[a]!, uy = p[b + 1]! - p[a + 1]!, uz = p[b + 2]! - p[a + 2]!;
    const vx = p[c]! - p[a]!, vy = p[c + 1]! - p[a + 1]!, vz = p[c + 2]! - p[a + 2]!;
    // (b - a) x (c - a): along the outside normal for a counter-clockwise triangle, 2 area long
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    out[a] += nx; out[a + 1] += ny; out[a + 2] += nz;
    out[b] += nx; out[b + 1] += ny; out[b + 2] += nz;
    out[c] += nx; out[c + 1] += ny; out[c + 2] += nz;
  }
  for (let o = 0; o < out.length; o += 3) {
    const x = out[o]!, y = out[o + 1]!, z = out[o + 2]!;
    const length = Math.hypot(x, y, z);
    if (length > 0) {
      out[o] = x / length; out[o + 1] = y / length; out[o + 2] = z / length;
    } else {
      out[o] = 0; out[o + 1] = 0; out[o + 2] = 0;
    }
  }
  return out;
}
