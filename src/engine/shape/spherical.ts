/**
 * Kent, Carlson and Parent's sphere merge (SIGGRAPH 1992; the chapter's "Object
 * Interpolation"): "map both objects onto a common surface, such as a unit sphere ... a union
 * of their vertex-edge topologies can be constructed and then inversely mapped back onto each
 * original object". Each object goes onto the sphere by central projection from a point of its
 * kernel (star-shaped objects), or by sphere positions given for its vertices (any embedding:
 * sphericalEmbedding's relaxation for genus-0 objects that are not star-shaped). The union is
 * overlaySpheres'; every vertex then maps back onto both surfaces through the triangle or edge
 * of each mesh it lies on, so both results are the original surfaces, cut finer alike.
 *
 * Degeneracies (directions the two share, a vertex on the other's arc, arcs along one great
 * circle: a cube and a sphere cut along its directions, a mesh merged with itself) are
 * perturbed, not resolved exactly: when the union meets a sign within NEAR_ZERO of zero, B's
 * sphere is turned by a small rotation (k 1e-6 radians about the k-th of fixed generic axes)
 * and the union starts again. The rotation is part of B's map to the sphere only, so every
 * vertex still lies on its own surface exactly; directions that coincided become ~1e-6 apart
 * (thin triangles there, but no crack, flip or crash).
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { formatPoint } from './rays';
import { overlaySpheres, type SphereTriangulation } from './overlay';
import {
  centralDirections, DegenerateOnSphere, meshAdjacency, orient, requireSphereEmbedding,
} from './sphere';
import { requireProgress, type ProgressCallback, type Vec3Like } from '../validate';

export interface SphericalOptions {
  /** A point in A's kernel: A goes onto the sphere by central projection from it (or give sphereA). */
  centerA?: Vec3Like;
  centerB?: Vec3Like;
  /** A's vertices on the unit sphere, 3 numbers each, embedding it (sphericalEmbedding); instead of centerA. */
  sphereA?: Float64Array;
  sphereB?: Float64Array;
  /** How far the union is: A's triangles the walk has reached of all of them (again from 0 when a perturbation starts it over). */
  onProgress?: ProgressCallback;
}

export interface SphericalMerge {
  /** A and B cut alike: the same `indices` object, positions on A's and on B's surface. */
  readonly a: TriangleMesh;
  readonly b: TriangleMesh;
  /** The union on the unit sphere (A's map; B's turned by the perturbation, if any), 3 numbers a vertex. */
  readonly sphere: Float64Array;
  /** Vertices 0 .. aVertices - 1 are A's own, then B's (bVertices), then `crossings` new ones. */
  readonly aVertices: number;
  readonly bVertices: number;
  readonly crossings: number;
  /** How many times the union was perturbed and started again (0 for inputs in general position). */
  readonly perturbations: number;
}

/** Perturbations tried before giving up. */
const MAX_PERTURBATIONS = 6;
/** Generic rotation axes (no symmetry of a cube, octahedron or UV sphere), one a perturbation. */
const AXES = [[0.3183, 0.5772, 0.7519], [-0.6180, 0.2718, 0.7373], [0.4142, -0.7071, 0.5735],
  [0.8862, 0.1416, -0.4414], [-0.2236, -0.9115, 0.3452], [0.5403, 0.6931, -0.4772]];
const ANGLE = 1e-6;

interface OnSphere extends SphereTriangulation {
  readonly positions: Float64Array;
  /** Per vertex the scale from its direction to its position, |p - center| (1 for given sphere positions). */
  readonly radii: Float64Array;
}

function requireVec3(value: Vec3Like, field: string): [number, number, number] {
  if (!value || value.length !== 3 || ![0, 1, 2].every((d) => Number.isFinite(value[d]))) {
    throw new InvalidInputError(field, 'must be an [x, y, z] point of finite numbers');
  }
  return [value[0]!, value[1]!, value[2]!];
}

/** One mesh onto the sphere: checked closed and oriented, then projected (or its given positions checked). */
function toSphere(mesh: TriangleMesh, center: Vec3Like | undefined, given: Float64Array | undefined, name: 'A' | 'B'): OnSphere {
  const field = name.toLowerCase();
  const n = requireMesh(mesh, field);
  if ((center === undefined) === (given === undefined)) {
    throw new InvalidInputError(`center${name}`, `give center${name} (central projection from a kernel point) or sphere${name} (sphere positions), one of them`);
  }
  const adjacency = meshAdjacency(mesh.indices, field);
  const radii = new Float64Array(n);
  let directions: Float64Array;
  if (center !== undefined) {
    const c = requireVec3(center, `center${name}`);
    directions = centralDirections(mesh.positions, c, radii, `center${name}`);
    requireSphereEmbedding(directions, mesh.indices, `center${name}`, `the mesh is not star-shaped from ${formatPoint(c[0], c[1], c[2])}`);
  } else {
    const sphereField = `sphere${name}`;
    if (!(given instanceof Float64Array) || given.length !== 3 * n) throw new InvalidInputError(sphereField, `must be a Float64Array of ${3 * n} numbers (3 a vertex)`);
    directions = centralDirections(given, [0, 0, 0], radii, sphereField);
    radii.fill(1);
    requireSphereEmbedding(directions, mesh.indices, sphereField, 'the sphere positions do not embed the mesh');
  }
  return { directions, indices: mesh.indices, adjacency, positions: mesh.positions, radii };
}

/** `directions` turned by angle about the unit axis (Rodrigues: v cos + (k x v) sin + k (k . v)(1 - cos)), into a new array. */
function rotate(directions: Float64Array, axis: ReadonlyArray<number>, angle: number): Float64Array {
  const l = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  const kx = axis[0]! / l, ky = axis[1]! / l, kz = axis[2]! / l, c = Math.cos(angle), s = Math.sin(angle);
  const out = new Float64Array(directions.length);
  for (let i = 0; i < directions.length; i += 3) {
    const x = directions[i]!, y = directions[i + 1]!, z = directions[i + 2]!;
    const kv = (kx * x + ky * y + kz * z) * (1 - c);
    const vx = x * c + (ky * z - kz * y) * s + kx * kv, vy = y * c + (kz * x - kx * z) * s + ky * kv, vz = z * c + (kx * y - ky * x) * s + kz * kv;
    const m = Math.hypot(vx, vy, vz);
    out[i] = vx / m; out[i + 1] = vy / m; out[i + 2] = vz / m;
  }
  return out;
}

/**
 * The point of m's triangle t that direction (x at index i of `points`) maps to, into out at o:
 * x = sum nu_k u_k (Cramer's rule, nu_k = det with u_k replaced by x, over det(u0, u1, u2));
 * p = sum lambda_k p_k with lambda_k ~ nu_k / r_k. With p_k = c + r_k u_k that is where the ray
 * c + tau x meets the triangle's plane (central projection, inverted); with r = 1 the map
 * from the sphere to the chord triangle u0 u1 u2, then affinely onto p0 p1 p2. Either way a
 * convex combination of the triangle's corners: on the surface.
 */
function mapIntoTriangle(m: OnSphere, t: number, points: Float64Array, i: number, out: Float64Array, o: number): void {
  const i0 = m.indices[3 * t]!, i1 = m.indices[3 * t + 1]!, i2 = m.indices[3 * t + 2]!, d = m.directions;
  const n0 = Math.max(0, orient(points, i, d, i1, d, i2)) / m.radii[i0]!;
  const n1 = Math.max(0, orient(d, i0, points, i, d, i2)) / m.radii[i1]!;
  const n2 = Math.max(0, orient(d, i0, d, i1, points, i)) / m.radii[i2]!;
  const sum = n0 + n1 + n2, p = m.positions;
  for (let k = 0; k < 3; k++) out[o + k] = (n0 * p[3 * i0 + k]! + n1 * p[3 * i1 + k]! + n2 * p[3 * i2 + k]!) / sum;
}

/**
 * The point of m's edge from vertex u to w at chord parameter s (direction ~ (1 - s) u + s w),
 * into out at o: lambda = s r_u / ((1 - s) r_w + s r_u) along p_u -> p_w (the same inversion).
 */
function mapOntoEdge(m: OnSphere, u: number, w: number, s: number, out: Float64Array, o: number): void {
  const ru = m.radii[u]!, rw = m.radii[w]!, p = m.positions;
  const l = (s * ru) / ((1 - s) * rw + s * ru);
  for (let k = 0; k < 3; k++) out[o + k] = p[3 * u + k]! + l * (p[3 * w + k]! - p[3 * u + k]!);
}

/**
 * Both meshes (closed, counter-clockwise outside, genus 0) given one topology by the sphere
 * merge, with what the merge made. Refused: a mesh that is not closed and consistently
 * oriented (field 'a' / 'b'); one not star-shaped from its center, i.e. a triangle seen edge-on
 * or from behind, or the sphere covered more than once (field 'centerA' / 'centerB'); sphere
 * positions that do not embed the mesh (field 'sphereA' / 'sphereB'); both or neither of a
 * center and sphere positions for a mesh.
 */
export function mergeOnSphere(meshA: TriangleMesh, meshB: TriangleMesh, options: SphericalOptions): SphericalMerge {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { centerA or sphereA, centerB or sphereB }');
  const a = toSphere(meshA, options.centerA, options.sphereA, 'A');
  const b = toSphere(meshB, options.centerB, options.sphereB, 'B');
  const onProgress = requireProgress(options.onProgress);
  for (let k = 0; k <= MAX_PERTURBATIONS; k++) {
    const turned: OnSphere = k === 0 ? b : { ...b, directions: rotate(b.directions, AXES[k - 1]!, k * ANGLE) };
    let overlay;
    try {
      overlay = overlaySpheres(a, turned, onProgress);
    } catch (e) {
      if (e instanceof DegenerateOnSphere) continue;
      throw e;
    }
    const nA = a.directions.length / 3, nB = b.directions.length / 3, count = overlay.vertexCount;
    const pa = new Float64Array(3 * count), pb = new Float64Array(3 * count);
    pa.set(a.positions);
    pb.set(b.positions, 3 * nA);
    for (let v = 0; v < nA; v++) mapIntoTriangle(turned, overlay.aInB[v]!, a.directions, v, pb, 3 * v);
    for (let v = 0; v < nB; v++) mapIntoTriangle(a, overlay.bInA[v]!, turned.directions, v, pa, 3 * (nA + v));
    for (let c = 0; c < overlay.crossingCount; c++) {
      const o = 3 * (nA + nB + c);
      mapOntoEdge(a, overlay.aFrom[c]!, overlay.aTo[c]!, overlay.aAt[c]!, pa, o);
      mapOntoEdge(turned, overlay.bFrom[c]!, overlay.bTo[c]!, overlay.bAt[c]!, pb, o);
    }
    return {
      a: { positions: pa, indices: overlay.indices }, b: { positions: pb, indices: overlay.indices }, sphere: overlay.sphere,
      aVertices: nA, bVertices: nB, crossings: overlay.crossingCount, perturbations: k,
    };
  }
  throw new InvalidInputError('b', `the two meshes stay degenerate on the sphere after ${MAX_PERTURBATIONS} perturbations (directions within 1e-12 of one great circle); move a center slightly`);
}

/**
 * The contract's form (DESIGN.md): [A, B] cut alike by the sphere merge, sharing one index
 * buffer; vertex i of A is vertex i of both, vertex j of B is vertex nA + j, the crossings
 * follow. See mergeOnSphere for the refusals.
 */
export function sphericalCorrespondence(a: TriangleMesh, b: TriangleMesh, options: SphericalOptions): [TriangleMesh, TriangleMesh] {
  const merged = mergeOnSphere(a, b, options);
  return [merged.a, merged.b];
}
