/**
 * Procedural meshes for the shape tests, made here (the engine has no generators of its own,
 * and the document layer's are off limits to engine tests): all closed and counter-clockwise
 * seen from outside.
 */
import type { TriangleMesh } from '../../../src/engine/index';

/**
 * A closed surface r(direction) direction + center over a latitude-longitude grid: rings
 * k = 1..rings at polar angle pi k / (rings + 1), longitude j at 2 pi j / segments, the poles
 * first (+z) and last (-z). Star-shaped from `center` whenever r > 0 (every triangle seen from
 * the center covers its own spherical triangle of directions, and those tile the sphere).
 */
export function radialMesh(radius: (x: number, y: number, z: number) => number, rings: number, segments: number,
  center: [number, number, number] = [0, 0, 0]): TriangleMesh {
  const dirs: number[][] = [[0, 0, 1]];
  for (let k = 1; k <= rings; k++) {
    const theta = (Math.PI * k) / (rings + 1);
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      dirs.push([Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)]);
    }
  }
  dirs.push([0, 0, -1]);
  const positions = new Float64Array(dirs.length * 3);
  dirs.forEach(([x, y, z], i) => {
    const r = radius(x!, y!, z!);
    positions[3 * i] = center[0] + r * x!; positions[3 * i + 1] = center[1] + r * y!; positions[3 * i + 2] = center[2] + r * z!;
  });
  const tris: number[] = [];
  const at = (k: number, j: number) => 1 + (k - 1) * segments + (j % segments);
  const south = dirs.length - 1;
  for (let j = 0; j < segments; j++) tris.push(0, at(1, j), at(1, j + 1));
  for (let k = 1; k < rings; k++) {
    for (let j = 0; j < segments; j++) tris.push(at(k, j), at(k + 1, j), at(k + 1, j + 1), at(k, j), at(k + 1, j + 1), at(k, j + 1));
  }
  for (let j = 0; j < segments; j++) tris.push(at(rings, j), south, at(rings, j + 1));
  return { positions, indices: Uint32Array.from(tris) };
}

/** The cube [-h, h]^3 + center, two triangles a face, counter-clockwise outside. */
export function cube(h = 1, center: [number, number, number] = [0, 0, 0]): TriangleMesh {
  const positions = new Float64Array(24);
  for (let i = 0; i < 8; i++) {
    positions[3 * i] = center[0] + (i & 1 ? h : -h);
    positions[3 * i + 1] = center[1] + (i & 2 ? h : -h);
    positions[3 * i + 2] = center[2] + (i & 4 ? h : -h);
  }
  // vertex i = x bit 1, y bit 2, z bit 4; each face's quad counter-clockwise seen from outside
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const tris: number[] = [];
  for (const [a, b, c, d] of quads) tris.push(a!, b!, c!, a!, c!, d!);
  return { positions, indices: Uint32Array.from(tris) };
}

/** A torus about z: major radius R, minor r, n around z, m around the tube. Its kernel is empty. */
export function torus(R: number, r: number, n: number, m: number): TriangleMesh {
  const positions = new Float64Array(n * m * 3);
  for (let i = 0; i < n; i++) {
    const u = (2 * Math.PI * i) / n;
    for (let j = 0; j < m; j++) {
      const v = (2 * Math.PI * j) / m;
      const o = 3 * (i * m + j);
      positions[o] = (R + r * Math.cos(v)) * Math.cos(u);
      positions[o + 1] = (R + r * Math.cos(v)) * Math.sin(u);
      positions[o + 2] = r * Math.sin(v);
    }
  }
  const tris: number[] = [];
  const at = (i: number, j: number) => (i % n) * m + (j % m);
  for (let i = 0; i < n; i++) for (let j = 0; j < m; j++) {
    tris.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  }
  return { positions, indices: Uint32Array.from(tris) };
}

/** 6 x the signed volume (sum a . (b x c)): positive for a closed mesh counter-clockwise outside. */
export function signedVolume6(mesh: TriangleMesh): number {
  const p = mesh.positions, idx = mesh.indices;
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t]! * 3, b = idx[t + 1]! * 3, c = idx[t + 2]! * 3;
    v += p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) + p[a + 1]! * (p[b + 2]! * p[c]! - p[b]! * p[c + 2]!)
      + p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!);
  }
  return v;
}

/** Every directed edge once and its reverse once: closed, consistently oriented, manifold. */
export function isClosedOriented(indices: Uint32Array): boolean {
  const edges = new Map<string, number>();
  for (let t = 0; t < indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const key = `${indices[t + e]}>${indices[t + ((e + 1) % 3)]}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  for (const [key, n] of edges) {
    const [a, b] = key.split('>');
    if (n !== 1 || edges.get(`${b}>${a}`) !== 1) return false;
  }
  return true;
}

/**
 * The distance from p to the nearest triangle's plane among the triangles whose barycentric
 * coordinates of p's projection lie in [-1e-9, 1 + 1e-9] (Infinity when none): 0 to rounding
 * for a point on the surface.
 */
export function distanceToSurface(mesh: TriangleMesh, px: number, py: number, pz: number): number {
  const p = mesh.positions, idx = mesh.indices;
  let best = Infinity;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t]! * 3, b = idx[t + 1]! * 3, c = idx[t + 2]! * 3;
    const u = [p[b]! - p[a]!, p[b + 1]! - p[a + 1]!, p[b + 2]! - p[a + 2]!];
    const v = [p[c]! - p[a]!, p[c + 1]! - p[a + 1]!, p[c + 2]! - p[a + 2]!];
    const w = [px - p[a]!, py - p[a + 1]!, pz - p[a + 2]!];
    const dot = (x: number[], y: number[]) => x[0]! * y[0]! + x[1]! * y[1]! + x[2]! * y[2]!;
    const uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
    const den = uu * vv - uv * uv;
    if (den === 0) continue;
    const s = (vv * wu - uv * wv) / den, r = (uu * wv - uv * wu) / den;
    if (s < -1e-9 || r < -1e-9 || s + r > 1 + 1e-9) continue;
    const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
    best = Math.min(best, Math.abs(dot(w, n)) / Math.sqrt(dot(n, n)));
  }
  return best;
}

type V3 = [number, number, number];
const add = (a: V3, b: V3, s = 1): V3 => [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];

/**
 * A surface of revolution about the line origin + s axis (axis unit, `reference` a unit
 * vector perpendicular to it): ring i at height heights[i], radius radii[i], n points at
 * angles 2 pi j / n from `reference`, right-handed about `axis`; no caps unless `caps` (a fan
 * to a point on the axis at each end). Counter-clockwise seen from outside.
 */
export function lathe(heights: number[], radii: number[], n: number, options: { origin?: V3; axis?: V3; reference?: V3; caps?: boolean } = {}): TriangleMesh {
  const origin = options.origin ?? [0, 0, 0], axis = options.axis ?? [0, 0, 1], reference = options.reference ?? [1, 0, 0];
  const side: V3 = [axis[1] * reference[2] - axis[2] * reference[1], axis[2] * reference[0] - axis[0] * reference[2], axis[0] * reference[1] - axis[1] * reference[0]];
  const points: V3[] = [];
  heights.forEach((h, i) => {
    for (let j = 0; j < n; j++) {
      const a = (2 * Math.PI * j) / n;
      points.push(add(add(add(origin, axis, h), reference, radii[i]! * Math.cos(a)), side, radii[i]! * Math.sin(a)));
    }
  });
  const tris: number[] = [];
  for (let i = 0; i + 1 < heights.length; i++) for (let j = 0; j < n; j++) {
    const a = i * n + j, b = i * n + ((j + 1) % n), c = a + n, d = b + n;
    tris.push(a, b, d, a, d, c);
  }
  if (options.caps) {
    const bottom = points.length, top = bottom + 1, last = (heights.length - 1) * n;
    points.push(add(origin, axis, heights[0]!), add(origin, axis, heights[heights.length - 1]!));
    for (let j = 0; j < n; j++) {
      const j1 = (j + 1) % n;
      tris.push(bottom, j1, j, top, last + j, last + j1);
    }
  }
  return { positions: Float64Array.from(points.flat()), indices: Uint32Array.from(tris) };
}

/**
 * A tube of radius rho bent at a right angle: along z from (0, 0, -1) to (0, 0, 4), then
 * along x to (5, 0, 4), mitred at the joint (the ring there in the plane x + z = 4), n sides,
 * capped. Ring point at angle phi: (rho cos phi, rho sin phi, z) on the first arm,
 * (x, rho sin phi, 4 - rho cos phi) on the second.
 */
export function bentTube(rho: number, n: number): TriangleMesh {
  const rings: V3[][] = [[], [], []];
  for (let j = 0; j < n; j++) {
    const c = rho * Math.cos((2 * Math.PI * j) / n), s = rho * Math.sin((2 * Math.PI * j) / n);
    rings[0]!.push([c, s, -1]);
    rings[1]!.push([c, s, 4 - c]);
    rings[2]!.push([5, s, 4 - c]);
  }
  const points = rings.flat();
  const tris: number[] = [];
  for (let i = 0; i < 2; i++) for (let j = 0; j < n; j++) {
    const a = i * n + j, b = i * n + ((j + 1) % n), c = a + n, d = b + n;
    tris.push(a, b, d, a, d, c);
  }
  points.push([0, 0, -1], [5, 0, 4]);
  for (let j = 0; j < n; j++) tris.push(3 * n, (j + 1) % n, j, 3 * n + 1, 2 * n + j, 2 * n + ((j + 1) % n));
  return { positions: Float64Array.from(points.flat()), indices: Uint32Array.from(tris) };
}

/**
 * An open prism along z (0 to h) over a C-shaped outline: the outer arc of radius 1 and the
 * inner of radius 0.5 from 30 to 330 degrees, joined at the opening. Not star-shaped from any
 * point of the z axis (the origin is in its opening).
 */
export function cPrism(h: number, arcPoints: number): TriangleMesh {
  const outline: Array<[number, number]> = [];
  const angle = (i: number) => ((30 + (300 * i) / (arcPoints - 1)) * Math.PI) / 180;
  for (let i = 0; i < arcPoints; i++) outline.push([Math.cos(angle(i)), Math.sin(angle(i))]);
  for (let i = arcPoints - 1; i >= 0; i--) outline.push([0.5 * Math.cos(angle(i)), 0.5 * Math.sin(angle(i))]);
  const n = outline.length;
  const points = [...outline.map(([x, y]) => [x, y, 0]), ...outline.map(([x, y]) => [x, y, h])];
  const tris: number[] = [];
  for (let j = 0; j < n; j++) {
    const a = j, b = (j + 1) % n;
    tris.push(a, b, b + n, a, b + n, a + n);
  }
  return { positions: Float64Array.from(points.flat()), indices: Uint32Array.from(tris) };
}

/**
 * A cube's surface cut n x n a face, every point pushed out to radius r from the center: a
 * sphere-like mesh whose directions include the cube's corners and whose edges lie along the
 * great circles of the cube's edges and face diagonals (degenerate against cube()).
 */
export function cubeSphere(n: number, r = 1): TriangleMesh {
  const index = new Map<string, number>();
  const points: V3[] = [];
  const at = (p: V3): number => {
    const key = p.join(',');
    let i = index.get(key);
    if (i === undefined) { i = points.length; index.set(key, i); points.push(p); }
    return i;
  };
  const tris: number[] = [];
  for (let a = 0; a < 3; a++) for (const s of [1, -1]) {
    const b = (a + 1) % 3, c = (a + 2) % 3;
    const point = (u: number, v: number): number => {
      const p: V3 = [0, 0, 0];
      p[a] = s * n; p[b] = u; p[c] = v;
      return at(p);
    };
    for (let u = -n; u < n; u += 2) for (let v = -n; v < n; v += 2) {
      const p00 = point(u, v), p10 = point(u + 2, v), p11 = point(u + 2, v + 2), p01 = point(u, v + 2);
      if (s > 0) tris.push(p00, p10, p11, p00, p11, p01);
      else tris.push(p00, p11, p10, p00, p01, p11);
    }
  }
  const positions = new Float64Array(3 * points.length);
  points.forEach((p, i) => {
    const l = Math.hypot(...p);
    for (let d = 0; d < 3; d++) positions[3 * i + d] = (r * p[d]!) / l;
  });
  return { positions, indices: Uint32Array.from(tris) };
}

/** The octahedron with corners at +-r on the axes, counter-clockwise outside. */
export function octahedron(r = 1): TriangleMesh {
  const positions = Float64Array.from([r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r, 0, 0, 0, r, 0, 0, -r]);
  const tris: number[] = [];
  for (const x of [0, 1]) for (const y of [2, 3]) for (const z of [4, 5]) {
    // corners x, y, z of one octant: (+x, +y, +z) runs counter-clockwise outside, and each sign flipped reverses it
    const sx = x === 0 ? 1 : -1, sy = y === 2 ? 1 : -1, sz = z === 4 ? 1 : -1;
    if (sx * sy * sz > 0) tris.push(x, y, z); else tris.push(x, z, y);
  }
  return { positions, indices: Uint32Array.from(tris) };
}

/** A copy of `mesh` turned by `angle` about the unit `axis` through `about` (Rodrigues' formula). */
export function rotated(mesh: TriangleMesh, axis: V3, angle: number, about: V3 = [0, 0, 0]): TriangleMesh {
  const l = Math.hypot(...axis), k = axis.map((x) => x / l) as V3, c = Math.cos(angle), s = Math.sin(angle);
  const positions = new Float64Array(mesh.positions.length);
  for (let i = 0; i < positions.length; i += 3) {
    const v: V3 = [mesh.positions[i]! - about[0], mesh.positions[i + 1]! - about[1], mesh.positions[i + 2]! - about[2]];
    const kv = (k[0] * v[0] + k[1] * v[1] + k[2] * v[2]) * (1 - c);
    const kx: V3 = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
    for (let d = 0; d < 3; d++) positions[i + d] = about[d]! + v[d]! * c + kx[d]! * s + k[d]! * kv;
  }
  return { positions, indices: mesh.indices.slice() };
}

/** The regular tetrahedron with corners r (1, 1, 1) / sqrt 3 and its sign flips of two coordinates, counter-clockwise outside. */
export function tetrahedron(r = 1): TriangleMesh {
  const k = r / Math.sqrt(3);
  const positions = Float64Array.from([k, k, k, k, -k, -k, -k, k, -k, -k, -k, k]);
  return { positions, indices: Uint32Array.from([0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2]) };
}

/**
 * A mug without a handle, genus 0 and not star-shaped: a thick-walled cup turned about z
 * (outer radius R, height H, wall w, bottom b), its profile from the outer bottom's center
 * out, up the outside, across the rim, down the inside to the inner bottom's center, `steps`
 * points a stretch of the profile, n around. The two profile ends on the axis are poles.
 */
export function mug(n: number, steps: number, { R = 1, H = 2, w = 0.25, b = 0.3 } = {}): TriangleMesh {
  const profile: Array<[number, number]> = [];
  const stretch = (r0: number, z0: number, r1: number, z1: number) => {
    for (let i = 1; i <= steps; i++) profile.push([r0 + ((r1 - r0) * i) / steps, z0 + ((z1 - z0) * i) / steps]);
  };
  stretch(0, 0, R, 0); stretch(R, 0, R, H); stretch(R, H, R - w, H); stretch(R - w, H, R - w, b);
  stretch(R - w, b, 0, b);
  profile.pop();   // the inner bottom's center is the second pole
  const positions: number[] = [0, 0, 0];
  for (const [r, z] of profile) for (let j = 0; j < n; j++) positions.push(r * Math.cos((2 * Math.PI * j) / n), r * Math.sin((2 * Math.PI * j) / n), z);
  positions.push(0, 0, b);
  const rings = profile.length, last = 1 + rings * n, at = (k: number, j: number) => 1 + k * n + (j % n);
  const tris: number[] = [];
  // the profile runs outward along the bottom, so the outer bottom's fan faces -z: (pole, j + 1, j)
  for (let j = 0; j < n; j++) tris.push(0, at(0, j + 1), at(0, j));
  for (let k = 0; k + 1 < rings; k++) for (let j = 0; j < n; j++) tris.push(at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k, j), at(k + 1, j + 1), at(k + 1, j));
  for (let j = 0; j < n; j++) tris.push(last, at(rings - 1, j), at(rings - 1, j + 1));
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(tris) };
}
