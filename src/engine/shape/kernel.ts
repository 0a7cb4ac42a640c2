/**
 * The kernel of a closed polyhedron: the points from which the whole surface is seen, the
 * centers from which the chapter's radial mapping works. It is the intersection of the inner
 * half-spaces of the faces (Preparata and Shamos, Computational Geometry, 1985, section 7.2.4:
 * the kernel of a polygon or polyhedron is the intersection of its faces' inner half-planes
 * / half-spaces), so a point is in its interior iff it lies strictly behind every face's plane.
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { requireInteger, type Vec3Like } from '../validate';
import { meshScale } from './rays';

/** Per non-degenerate triangle 4 numbers: the outward unit normal n and n . a. Also the orientation. */
function facePlanes(mesh: TriangleMesh): Float64Array {
  const p = mesh.positions, idx = mesh.indices;
  // the signed volume sum (a . (b x c)) / 6 (the divergence theorem over the tetrahedra from the
  // origin) is positive for a closed mesh counter-clockwise outside: its sign fixes which side is in
  let volume = 0;
  const planes = new Float64Array((idx.length / 3) * 4);
  let o = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t]! * 3, b = idx[t + 1]! * 3, c = idx[t + 2]! * 3;
    const ux = p[b]! - p[a]!, uy = p[b + 1]! - p[a + 1]!, uz = p[b + 2]! - p[a + 2]!;
    const vx = p[c]! - p[a]!, vy = p[c + 1]! - p[a + 1]!, vz = p[c + 2]! - p[a + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    volume += p[a]! * nx + p[a + 1]! * ny + p[a + 2]! * nz;   // a . ((b - a) x (c - a)) = a . (b x c)
    const length = Math.hypot(nx, ny, nz);
    if (length === 0) continue;
    planes[o] = nx / length; planes[o + 1] = ny / length; planes[o + 2] = nz / length;
    planes[o + 3] = (p[a]! * nx + p[a + 1]! * ny + p[a + 2]! * nz) / length;
    o += 4;
  }
  const sign = volume < 0 ? -1 : 1;
  if (sign < 0) for (let i = 0; i < o; i++) planes[i] = -planes[i]!;
  return planes.subarray(0, o);
}

/** Largest signed distance n . x - n . a over the planes, and which plane, into result[0..1]. */
function worst(planes: Float64Array, x: number, y: number, z: number, result: Float64Array): void {
  let best = -Infinity, at = 0;
  for (let o = 0; o < planes.length; o += 4) {
    const d = planes[o]! * x + planes[o + 1]! * y + planes[o + 2]! * z - planes[o + 3]!;
    if (d > best) { best = d; at = o; }
  }
  result[0] = best; result[1] = at;
}

/**
 * The largest signed distance from `point` to the planes of the mesh's faces, positive
 * outside (the outside known from the sign of the mesh's volume, so either winding works for a
 * closed mesh): negative iff `point` is in the interior of the kernel, i.e. the mesh is
 * star-shaped from it and every ray from it crosses the surface once.
 */
export function kernelMargin(mesh: TriangleMesh, point: Vec3Like): number {
  requireMesh(mesh);
  if (!point || point.length !== 3 || ![0, 1, 2].every((i) => Number.isFinite(point[i]))) {
    throw new InvalidInputError('point', 'must be an [x, y, z] point of finite numbers');
  }
  const result = new Float64Array(2);
  worst(facePlanes(mesh), point[0]!, point[1]!, point[2]!, result);
  return result[0]!;
}

/**
 * A point in the kernel's interior, or null. Tries the volume centroid (sum over the
 * tetrahedra (o, a, b, c) of volume x (o + a + b + c) / 4, over the volume) and the vertex mean;
 * then the subgradient method (Shor 1985) on the convex f(x) = max_i (n_i . x - n_i . a_i):
 * step against the worst face's normal, steps scale / 10 / sqrt(k + 1), the best point kept,
 * until it is 1% of the mesh's size deep or `iterations` (2000) steps are taken.
 * What it guarantees: a point it returns lies behind every face's plane by at least 1e-9 of
 * the mesh's size (so, for a closed mesh, radialResample from it succeeds); null does not prove
 * the kernel empty (the search is a heuristic, not a linear program), but it is empty for
 * meshes such as a torus, and then null is what comes back.
 */
export function findKernelPoint(mesh: TriangleMesh, options: { iterations?: number } = {}): Float64Array | null {
  const count = requireMesh(mesh);
  const iterations = requireInteger(options.iterations ?? 2000, 0, 1e7, 'iterations');
  if (count === 0 || mesh.indices.length === 0) return null;
  const planes = facePlanes(mesh);
  const scale = meshScale(mesh.positions);
  const p = mesh.positions, idx = mesh.indices;
  // the vertex mean, and the volume centroid about it (tetrahedra from the mean: less cancellation)
  let mx = 0, my = 0, mz = 0;
  for (let i = 0; i < p.length; i += 3) { mx += p[i]!; my += p[i + 1]!; mz += p[i + 2]!; }
  mx /= count; my /= count; mz /= count;
  let volume = 0, gx = 0, gy = 0, gz = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t]! * 3, b = idx[t + 1]! * 3, c = idx[t + 2]! * 3;
    const ax = p[a]! - mx, ay = p[a + 1]! - my, az = p[a + 2]! - mz;
    const bx = p[b]! - mx, by = p[b + 1]! - my, bz = p[b + 2]! - mz;
    const cx = p[c]! - mx, cy = p[c + 1]! - my, cz = p[c + 2]! - mz;
    const v = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);   // 6 x volume
    volume += v; gx += v * (ax + bx + cx); gy += v * (ay + by + cy); gz += v * (az + bz + cz);
  }
  const tolerance = -1e-9 * scale;
  const result = new Float64Array(2);
  let bx = mx, by = my, bz = mz;
  worst(planes, mx, my, mz, result);
  let best = result[0]!;
  if (volume !== 0) {
    // centroid = mean + (sum v (a + b + c) / 4) / (sum v)
    const cx = mx + gx / (4 * volume), cy = my + gy / (4 * volume), cz = mz + gz / (4 * volume);
    worst(planes, cx, cy, cz, result);
    if (result[0]! < best) { best = result[0]!; bx = cx; by = cy; bz = cz; }
  }
  // searched until 1% of the size deep (a center well inside, rays far from grazing) or out of steps
  const deep = -1e-2 * scale;
  let x = bx, y = by, z = bz;
  for (let k = 0; k < iterations && best >= deep; k++) {
    worst(planes, x, y, z, result);
    if (result[0]! < best) { best = result[0]!; bx = x; by = y; bz = z; }
    const o = result[1]!, step = scale / 10 / Math.sqrt(k + 1);
    x -= step * planes[o]!; y -= step * planes[o + 1]!; z -= step * planes[o + 2]!;
  }
  return best < tolerance ? new Float64Array([bx, by, bz]) : null;
}
