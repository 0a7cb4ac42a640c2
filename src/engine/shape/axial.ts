/**
 * The chapter's axial slices: "for each object, the user defines an axis that runs through the
 * middle of the object. At regular intervals along this axis, perpendicular slices are taken
 * ... These slices must be star shaped with respect to the point of intersection between the
 * axis and the slice. ... the user defines an orientation vector ... perpendicular to the
 * axis", and the slices are sampled "by constructing rays that emanate from the center point
 * and sample the boundary at regular intervals with respect to the orientation vector". Two
 * objects resampled with the same slice and ray counts share one tube topology.
 * The axis may be a polyline (the chapter's bent objects): slices at equal arc length, each
 * perpendicular to its segment (at a joint, to the bisector of the two segments), the
 * orientation carried from slice to slice by the least rotation between their normals
 * (parallel transport, as a rotation-minimizing frame does).
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { flattenPoints, requireInteger, type Vec3Like } from '../validate';
import { buildTriangleGrid, castOnce, crossingsInWords } from './grid';
import { formatPoint, meshScale, prepareTriangles } from './rays';

export interface AxialOptions {
  /**
   * Cast the rays through a uniform grid over the triangles (buildTriangleGrid; the default) or
   * against every triangle (false: the brute force, for comparison). The crossings are the same.
   */
  spatialIndex?: boolean;
  /** The axis: its start and end, or a polyline of 2 or more points (no two consecutive equal). */
  axis: ReadonlyArray<Vec3Like>;
  /**
   * Where ray 0 of the first slice points, made perpendicular to the axis there. Left out, the
   * chapter's "default direction": the coordinate axis (x, then y, then z on ties) least
   * along the axis's first segment.
   */
  orientation?: Vec3Like;
  /** Slices along the axis, >= 2: slice k at arc length k / (slices - 1) of the axis. */
  slices: number;
  /** Rays a slice, >= 3: ray j at angle 2 pi j / rays, right-handed about the axis's direction. */
  rays: number;
}

export const MAX_AXIAL_DIVISIONS = 1 << 16;

/**
 * The slices' points, unit normals and unit references (ray 0's direction), 3 numbers each a
 * slice, into the three arrays: slice k at arc length S k / (slices - 1) along the polyline;
 * the reference carried from slice to slice by the least rotation taking normal a to normal b,
 * R v = c v + (a x b) x v + (a x b) ((a x b) . v) / (1 + c) with c = a . b (the rotation about
 * a x b by the angle between them; Rodrigues' formula with sin = |a x b|, cos = c).
 */
export function axialFrames(axis: Float64Array, orientation: Vec3Like, slices: number,
  points: Float64Array, normals: Float64Array, references: Float64Array): void {
  const n = axis.length / 3;
  const cumulative = new Float64Array(n);
  for (let i = 1; i < n; i++) {
    const d = Math.hypot(axis[3 * i]! - axis[3 * i - 3]!, axis[3 * i + 1]! - axis[3 * i - 2]!, axis[3 * i + 2]! - axis[3 * i - 1]!);
    if (d === 0) throw new InvalidInputError('axis', `points ${i - 1} and ${i} coincide (a segment of zero length)`, 'zero-length');
    cumulative[i] = cumulative[i - 1]! + d;
  }
  const total = cumulative[n - 1]!;
  const tangent = (segment: number, out: Float64Array, o: number) => {
    const a = 3 * segment, length = cumulative[segment + 1]! - cumulative[segment]!;
    out[o] = (axis[a + 3]! - axis[a]!) / length; out[o + 1] = (axis[a + 4]! - axis[a + 1]!) / length; out[o + 2] = (axis[a + 5]! - axis[a + 2]!) / length;
  };
  let segment = 0;
  for (let k = 0; k < slices; k++) {
    const s = (total * k) / (slices - 1);
    while (segment < n - 2 && cumulative[segment + 1]! < s) segment++;
    const s0 = cumulative[segment]!, s1 = cumulative[segment + 1]!;
    const f = Math.min(1, Math.max(0, (s - s0) / (s1 - s0)));
    const a = 3 * segment, o = 3 * k;
    for (let d = 0; d < 3; d++) points[o + d] = axis[a + d]! + f * (axis[a + 3 + d]! - axis[a + d]!);
    tangent(segment, normals, o);
    // a slice at a joint (to 1e-12 of the axis's length) is perpendicular to the bisector of both segments
    const eps = 1e-12 * total;
    const joint = segment < n - 2 && Math.abs(s - s1) <= eps ? segment + 1 : segment > 0 && Math.abs(s - s0) <= eps ? segment : -1;
    if (joint > 0) {
      tangent(joint - 1, normals, o);
      const x = normals[o]!, y = normals[o + 1]!, z = normals[o + 2]!;
      tangent(joint, normals, o);
      const bx = normals[o]! + x, by = normals[o + 1]! + y, bz = normals[o + 2]! + z;
      const l = Math.hypot(bx, by, bz);
      if (l < 1e-9) throw new InvalidInputError('axis', `turns back on itself at point ${joint}`);
      normals[o] = bx / l; normals[o + 1] = by / l; normals[o + 2] = bz / l;
    }
    const nx = normals[o]!, ny = normals[o + 1]!, nz = normals[o + 2]!;
    let rx: number, ry: number, rz: number;
    if (k === 0) {
      rx = orientation[0]!; ry = orientation[1]!; rz = orientation[2]!;
    } else {
      // carry the previous reference by the least rotation from the previous normal to this one
      const ax = normals[o - 3]!, ay = normals[o - 2]!, az = normals[o - 1]!;
      const vx = references[o - 3]!, vy = references[o - 2]!, vz = references[o - 1]!;
      const c = ax * nx + ay * ny + az * nz;
      if (c <= -1 + 1e-12) throw new InvalidInputError('axis', `turns back on itself between slices ${k - 1} and ${k}`);
      const wx = ay * nz - az * ny, wy = az * nx - ax * nz, wz = ax * ny - ay * nx;   // a x b
      const wv = (wx * vx + wy * vy + wz * vz) / (1 + c);
      rx = c * vx + (wy * vz - wz * vy) + wx * wv;
      ry = c * vy + (wz * vx - wx * vz) + wy * wv;
      rz = c * vz + (wx * vy - wy * vx) + wz * wv;
    }
    // made perpendicular to the normal (Gram-Schmidt) and unit: exact for slice 0, a rounding repair after
    const along = rx * nx + ry * ny + rz * nz;
    rx -= along * nx; ry -= along * ny; rz -= along * nz;
    const l = Math.hypot(rx, ry, rz);
    if (k === 0 && l <= 1e-9 * Math.hypot(orientation[0]!, orientation[1]!, orientation[2]!)) {
      throw new InvalidInputError('orientation', 'must not be parallel to the axis (nothing is left of it perpendicular to the axis)');
    }
    references[o] = rx / l; references[o + 1] = ry / l; references[o + 2] = rz / l;
  }
}

/**
 * The surface sampled slice by slice: vertex k rays + j where ray j of slice k leaves it,
 * triangles joining neighbouring slices (k rays + j, k rays + j + 1, (k + 1) rays + j + 1) and
 * (k rays + j, (k + 1) rays + j + 1, (k + 1) rays + j): a tube, no caps, counter-clockwise seen
 * from outside when the rays turn right-handed about the axis's direction. Ray j of slice k
 * points along cos(a) r + sin(a) (n x r), a = 2 pi j / rays, n the slice's normal, r its
 * reference (axialFrames). Refused (field 'axis') where a ray does not cross the surface
 * exactly once: the slice is not star-shaped from its axis point (or the point is outside the
 * object); the message names the slice and the ray.
 */
export function axialResample(mesh: TriangleMesh, options: AxialOptions): TriangleMesh {
  requireMesh(mesh);
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { axis, orientation, slices, rays }');
  const axis = flattenPoints(options.axis, 2, 'axis');
  const orientation = options.orientation === undefined ? defaultOrientation(axis) : flattenPoints([options.orientation], 1, 'orientation');
  const slices = requireInteger(options.slices, 2, MAX_AXIAL_DIVISIONS, 'slices');
  const rays = requireInteger(options.rays, 3, MAX_AXIAL_DIVISIONS, 'rays');
  const points = new Float64Array(3 * slices), normals = new Float64Array(3 * slices), references = new Float64Array(3 * slices);
  axialFrames(axis, orientation, slices, points, normals, references);
  const triangles = prepareTriangles(mesh.positions, mesh.indices);
  const scale = meshScale(mesh.positions);
  const grid = options.spatialIndex === false ? null : buildTriangleGrid(triangles);
  const positions = new Float64Array(3 * slices * rays);
  const hits = new Float64Array(16);
  // cos and sin of the ray angles, once
  const cos = new Float64Array(rays), sin = new Float64Array(rays);
  for (let j = 0; j < rays; j++) { cos[j] = Math.cos((2 * Math.PI * j) / rays); sin[j] = Math.sin((2 * Math.PI * j) / rays); }
  for (let k = 0; k < slices; k++) {
    const o = 3 * k;
    const px = points[o]!, py = points[o + 1]!, pz = points[o + 2]!;
    const nx = normals[o]!, ny = normals[o + 1]!, nz = normals[o + 2]!;
    const rx = references[o]!, ry = references[o + 1]!, rz = references[o + 2]!;
    const sx = ny * rz - nz * ry, sy = nz * rx - nx * rz, sz = nx * ry - ny * rx;   // n x r: r turned a quarter about n
    for (let j = 0; j < rays; j++) {
      const dx = cos[j]! * rx + sin[j]! * sx, dy = cos[j]! * ry + sin[j]! * sy, dz = cos[j]! * rz + sin[j]! * sz;
      const count = castOnce(grid, triangles, px, py, pz, dx, dy, dz, scale, hits);
      if (count !== 1) {
        const where = crossingsInWords(count, hits);
        throw new InvalidInputError('axis',
          `slice ${k} (at ${formatPoint(px, py, pz)}) is not star-shaped from its axis point: ray ${j} (angle ${Number(((360 * j) / rays).toPrecision(6))} degrees), direction ${formatPoint(dx, dy, dz)}, ${where}`,
          'invalid', { slice: k, ray: j, crossings: count });
      }
      const t = hits[0]!, v = 3 * (k * rays + j);
      positions[v] = px + t * dx; positions[v + 1] = py + t * dy; positions[v + 2] = pz + t * dz;
    }
  }
  return { positions, indices: tubeIndices(slices, rays) };
}

/** The coordinate axis least along the first segment (its smallest |component|, the first on ties). */
function defaultOrientation(axis: Float64Array): Float64Array {
  const x = Math.abs(axis[3]! - axis[0]!), y = Math.abs(axis[4]! - axis[1]!), z = Math.abs(axis[5]! - axis[2]!);
  return new Float64Array(x <= y && x <= z ? [1, 0, 0] : y <= z ? [0, 1, 0] : [0, 0, 1]);
}

/** The tube's triangles of axialResample: 2 (slices - 1) rays of them. */
export function tubeIndices(slices: number, rays: number): Uint32Array {
  const out = new Uint32Array(6 * (slices - 1) * rays);
  let o = 0;
  for (let k = 0; k + 1 < slices; k++) {
    for (let j = 0; j < rays; j++) {
      const j1 = (j + 1) % rays;
      const a = k * rays + j, b = k * rays + j1, c = (k + 1) * rays + j, d = (k + 1) * rays + j1;
      out[o++] = a; out[o++] = b; out[o++] = d;
      out[o++] = a; out[o++] = d; out[o++] = c;
    }
  }
  return out;
}
