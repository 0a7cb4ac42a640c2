/**
 * The chapter's radial mapping: "if the two objects are both star-shaped polyhedra, then
 * polar coordinates can be used to induce a 2D mapping between the two shapes. The object
 * surfaces are sampled by a regular distribution of rays emanating from a central point in
 * the kernel of the object." Every object resampled with the same options gets the same UV
 * sphere's topology, so two of them interpolate vertex by vertex (interpolateVertices).
 * Also a kernel point finder: the kernel of a closed polyhedron is the intersection of the
 * inner half-spaces of its faces (a point sees the whole surface from inside iff it lies
 * behind every face's plane).
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { requireInteger, type Vec3Like } from '../validate';
import { buildTriangleGrid, castOnce, crossingsInWords } from './grid';
import { formatPoint, meshScale, prepareTriangles } from './rays';

export interface RadialOptions {
  /**
   * Cast the rays through a uniform grid over the triangles (buildTriangleGrid; the default) or
   * against every triangle (false: the brute force, for comparison). The crossings are the same.
   */
  spatialIndex?: boolean;
  /** Rings between the poles, L >= 1. */
  latitudes: number;
  /** Rays a ring, M >= 3. */
  longitudes: number;
}

/** Largest ring or ray count taken (4096 x 4096 rays is already 16 M vertices). */
export const MAX_RADIAL_DIVISIONS = 4096;

function requireCenter(center: Vec3Like, field: string): [number, number, number] {
  if (!center || center.length !== 3) throw new InvalidInputError(field, 'must be an [x, y, z] point');
  const x = center[0]!, y = center[1]!, z = center[2]!;
  if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
    throw new InvalidInputError(field, `must have finite coordinates, got ${String(x)}, ${String(y)}, ${String(z)}`, 'not-finite');
  }
  return [x, y, z];
}

/**
 * The UV sphere's triangles for L rings of M (index 0 the +z pole, 1 + (k-1) M + j ring k
 * longitude j, 1 + L M the -z pole), counter-clockwise seen from outside: longitude grows
 * to the right seen from outside with +z up, so a band's quad (upper a, b; lower c, d, left
 * to right) is a c d and a d b; the caps are (pole, j, j+1) at the top and (j, pole, j+1) below.
 */
export function uvSphereIndices(latitudes: number, longitudes: number): Uint32Array {
  const L = latitudes, M = longitudes, south = 1 + L * M;
  const out = new Uint32Array(3 * (2 * M + 2 * M * (L - 1)));
  let o = 0;
  for (let j = 0; j < M; j++) {
    const j1 = (j + 1) % M;
    out[o++] = 0; out[o++] = 1 + j; out[o++] = 1 + j1;
  }
  for (let k = 1; k < L; k++) {
    const upper = 1 + (k - 1) * M, lower = 1 + k * M;
    for (let j = 0; j < M; j++) {
      const j1 = (j + 1) % M;
      const a = upper + j, b = upper + j1, c = lower + j, d = lower + j1;
      out[o++] = a; out[o++] = c; out[o++] = d;
      out[o++] = a; out[o++] = d; out[o++] = b;
    }
  }
  const last = 1 + (L - 1) * M;
  for (let j = 0; j < M; j++) {
    const j1 = (j + 1) % M;
    out[o++] = last + j; out[o++] = south; out[o++] = last + j1;
  }
  return out;
}

/**
 * Ray r's unit direction into out[o..o+2]: the poles (0, 0, +-1); ring k = 1..L at polar angle
 * theta = pi k / (L + 1), longitude j at azimuth phi = 2 pi j / M from +x:
 * (sin theta cos phi, sin theta sin phi, cos theta).
 */
export function uvSphereDirection(latitudes: number, longitudes: number, ray: number, out: Float64Array, o = 0): Float64Array {
  const L = latitudes, M = longitudes;
  if (ray === 0 || ray === 1 + L * M) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = ray === 0 ? 1 : -1;
    return out;
  }
  const k = Math.floor((ray - 1) / M) + 1, j = (ray - 1) % M;
  const theta = (Math.PI * k) / (L + 1), phi = (2 * Math.PI * j) / M;
  const s = Math.sin(theta);
  out[o] = s * Math.cos(phi); out[o + 1] = s * Math.sin(phi); out[o + 2] = Math.cos(theta);
  return out;
}

function rayName(L: number, M: number, ray: number): string {
  if (ray === 0) return 'ray 0 (the +z pole)';
  if (ray === 1 + L * M) return `ray ${ray} (the -z pole)`;
  return `ray ${ray} (latitude ${Math.floor((ray - 1) / M) + 1}, longitude ${(ray - 1) % M})`;
}

/**
 * The surface sampled by rays from `center` in the UV sphere's directions (uvSphereDirection),
 * vertex r where ray r crosses the surface; triangles uvSphereIndices (the same for every mesh
 * resampled with the same options). Refused (field 'center') where a ray does not cross the
 * surface exactly once, naming the first such ray: the mesh is not star-shaped from `center`
 * (or `center` is outside, or the mesh has a hole there). Hits on a shared edge or vertex, at
 * one distance to 1e-9 of the mesh's size, are one crossing. Rays through a uniform grid of the triangles
 * (or, spatialIndex false, against every one).
 */
export function radialResample(mesh: TriangleMesh, center: Vec3Like, options: RadialOptions): TriangleMesh {
  requireMesh(mesh);
  const [cx, cy, cz] = requireCenter(center, 'center');
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { latitudes, longitudes }');
  const L = requireInteger(options.latitudes, 1, MAX_RADIAL_DIVISIONS, 'latitudes');
  const M = requireInteger(options.longitudes, 3, MAX_RADIAL_DIVISIONS, 'longitudes');
  const triangles = prepareTriangles(mesh.positions, mesh.indices);
  const scale = meshScale(mesh.positions);
  const grid = options.spatialIndex === false ? null : buildTriangleGrid(triangles);
  const rays = 2 + L * M;
  const positions = new Float64Array(3 * rays);
  const hits = new Float64Array(16);
  const direction = new Float64Array(3);
  for (let r = 0; r < rays; r++) {
    uvSphereDirection(L, M, r, direction);
    const dx = direction[0]!, dy = direction[1]!, dz = direction[2]!;
    const count = castOnce(grid, triangles, cx, cy, cz, dx, dy, dz, scale, hits);
    if (count !== 1) {
      const where = crossingsInWords(count, hits);
      throw new InvalidInputError('center',
        `the mesh is not star-shaped from ${formatPoint(cx, cy, cz)}: ${rayName(L, M, r)}, direction ${formatPoint(dx, dy, dz)}, ${where}`,
        'invalid', { ray: r, crossings: count });
    }
    const t = hits[0]!;
    positions[3 * r] = cx + t * dx; positions[3 * r + 1] = cy + t * dy; positions[3 * r + 2] = cz + t * dz;
  }
  return { positions, indices: uvSphereIndices(L, M) };
}
