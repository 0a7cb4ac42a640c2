import { findKernelPoint, type TriangleMesh } from '../../engine/index';
import { lathe, steps } from './lathe';
import { sampleMesh } from './samples';

/**
 * Sample objects for 3D shape interpolation (the issue's #/shape workspace), made in code:
 * one or more for each of the chapter's correspondence methods. All are closed, genus 0 and
 * counter-clockwise outside, standing on the ground (y = 0) about the y axis like the mesh
 * samples (samples.ts), `detail` 1..6 multiplying the resolution:
 *
 * - sphere, cube (the mesh samples' sphere and box), blob: star-shaped, for radial resampling
 *   and the sphere merge by central projection from `center` (a point of the kernel);
 * - vase and bent tube: cylinder-like, for axial slices along `axis` (a polyline inside);
 * - mug: a thick-walled cup without a handle, genus 0 but not star-shaped (no center sees
 *   inside the cup and the outer wall at once), for the sphere merge by relaxation;
 * - face: the mesh samples' head with blend-shape targets of the same topology (a smile,
 *   raised brows, an open jaw), for blendShapes.
 * No document schema names them: they are meshes to load, not a project's mesh source.
 */
export const SHAPE_SAMPLES = ['sphere', 'cube', 'blob', 'vase', 'bent-tube', 'mug', 'face'] as const;
export type ShapeSample = (typeof SHAPE_SAMPLES)[number];

export const SHAPE_SAMPLE_LABELS: Record<ShapeSample, string> = {
  sphere: 'Sphere (star-shaped)',
  cube: 'Cube (star-shaped)',
  blob: 'Blob (star-shaped, lumpy)',
  vase: 'Vase (cylinder-like, for axial slices)',
  'bent-tube': 'Bent tube (cylinder-like along a bent axis)',
  mug: 'Mug (genus 0, not star-shaped)',
  face: 'Face (with blend-shape targets)',
};

export interface ShapeSampleObject {
  readonly mesh: TriangleMesh;
  /** A point of the kernel (every triangle seen from it): for radialResample and central projection; absent when there is none. */
  readonly center?: [number, number, number];
  /** A polyline through the inside, for axialResample (its slices star-shaped about it). */
  readonly axis?: Array<[number, number, number]>;
  /** Blend-shape targets: positions of the same vertices, by name. */
  readonly targets?: ReadonlyArray<{ readonly name: string; readonly positions: Float64Array }>;
}

/** The sample `name` at `detail` (1..6). */
export function shapeSample(name: ShapeSample, detail: number): ShapeSampleObject {
  const d = Math.max(1, Math.min(6, Math.round(detail)));
  switch (name) {
    case 'sphere': return { mesh: sampleMesh('sphere', d), center: [0, 1, 0] };
    case 'cube': return { mesh: sampleMesh('box', d), center: [0, 1, 0] };
    case 'blob': return blob(d);
    case 'vase': return { mesh: vase(d), axis: [[0, 0.05, 0], [0, 2.95, 0]] };
    case 'bent-tube': return bentTube(d);
    case 'mug': return { mesh: mug(d) };
    case 'face': return face(d);
  }
}

/**
 * A unit sphere pushed along its radius by smooth lobes (radius 0.75 to 1.35), stood on the
 * ground: star-shaped from its center (each vertex moved along its own direction from it).
 */
function blob(d: number): ShapeSampleObject {
  const mesh = lathe(steps(-Math.PI / 2, Math.PI / 2, 12 * d).map((a) => [Math.abs(a) === Math.PI / 2 ? 0 : Math.cos(a), Math.sin(a)] as [number, number]), 24 * d);
  const p = mesh.positions;
  let minY = Infinity;
  for (let i = 0; i < p.length; i += 3) {
    const x = p[i]!, y = p[i + 1]!, z = p[i + 2]!;
    const r = 1 + 0.2 * Math.sin(3 * x + 1) * Math.cos(2 * z) + 0.12 * y * y - 0.1 * Math.cos(4 * y + x);
    p[i] = r * x; p[i + 1] = r * y; p[i + 2] = r * z;
    minY = Math.min(minY, p[i + 1]!);
  }
  for (let i = 1; i < p.length; i += 3) p[i] -= minY;
  return { mesh, center: [0, -minY, 0] };
}

/** A closed vase 3 units tall: radius 0.55 + 0.3 sin(...) swelling to a belly and a neck, a flared lip, flat bottom and top. */
function vase(d: number): TriangleMesh {
  const profile: Array<[number, number]> = [[0, 0]];
  for (const y of steps(0, 3, 24 * d)) profile.push([0.55 + 0.3 * Math.sin(1.9 * y + 0.2) + 0.12 * Math.max(0, y - 2.5) ** 2 * 8, y]);
  profile.push([0, 3]);
  return lathe(profile, 24 * d);
}

/**
 * A tube of radius 0.35 whose axis rises 1 unit along +y, turns a quarter circle of radius
 * 1.2 toward +x, and runs 1 unit along +x; capped at both ends. Rings are perpendicular to
 * the axis (the arc's normal in the x-y plane and +z), 8 d + 4 d + 8 d of them apart, 24 d around.
 */
function bentTube(d: number): ShapeSampleObject {
  const rho = 0.35, R = 1.2, centers: Array<[number, number, number]> = [], normals: Array<[number, number]> = [];
  for (const y of steps(0, 1, 8 * d).slice(0, -1)) { centers.push([0, y, 0]); normals.push([1, 0]); }
  for (const s of steps(0, Math.PI / 2, 12 * d)) { centers.push([R * (1 - Math.cos(s)), 1 + R * Math.sin(s), 0]); normals.push([Math.cos(s), -Math.sin(s)]); }
  for (const x of steps(R, R + 0.95, 8 * d).slice(1)) { centers.push([x, 1 + R, 0]); normals.push([0, -1]); }
  const around = 24 * d, positions: number[] = [], indices: number[] = [];
  centers.forEach(([cx, cy, cz], k) => {
    const [nx, ny] = normals[k]!;
    for (let j = 0; j < around; j++) {
      const a = (2 * Math.PI * j) / around;
      positions.push(cx + rho * Math.cos(a) * nx, cy + rho * Math.cos(a) * ny, cz + rho * Math.sin(a));
    }
  });
  const rings = centers.length, at = (k: number, j: number) => k * around + (j % around);
  // ring j runs from the normal toward +z, right-handed about N x z = (ny, -nx, 0), against the axis's direction
  // (-ny, nx, 0): seen from outside, (k, j), (k + 1, j), (k + 1, j + 1) turns counter-clockwise (a positive volume)
  for (let k = 0; k + 1 < rings; k++) for (let j = 0; j < around; j++) indices.push(at(k, j), at(k + 1, j), at(k + 1, j + 1), at(k, j), at(k + 1, j + 1), at(k, j + 1));
  const first = positions.length / 3, last = first + 1;
  positions.push(...centers[0]!, ...centers[rings - 1]!);
  for (let j = 0; j < around; j++) indices.push(first, at(0, j), at(0, j + 1), last, at(rings - 1, j + 1), at(rings - 1, j));
  return {
    mesh: { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) },
    axis: [[0, 0.1, 0], [0, 1, 0], [R * (1 - Math.SQRT1_2), 1 + R * Math.SQRT1_2, 0], [R, 1 + R, 0], [R + 0.9, 1 + R, 0]],
  };
}

/** A cup 1.6 units tall of outer radius 0.8, wall 0.14, bottom 0.2 thick, no handle; its profile from the outer bottom's center round the rim to the inner bottom's. */
function mug(d: number): TriangleMesh {
  const R = 0.8, H = 1.6, w = 0.14, b = 0.2, profile: Array<[number, number]> = [[0, 0]];
  const along = (r0: number, y0: number, r1: number, y1: number, n: number) => {
    for (const s of steps(0, 1, n).slice(1)) profile.push([r0 + (r1 - r0) * s, y0 + (y1 - y0) * s]);
  };
  along(0, 0, R, 0, 4 * d); along(R, 0, R, H, 12 * d); along(R, H, R - w, H, 2 * d); along(R - w, H, R - w, b, 12 * d); along(R - w, b, 0, b, 4 * d);
  profile[profile.length - 1] = [0, b];
  return lathe(profile, 24 * d);
}

/** A smooth bump on the unit sphere of directions round c (as samples.ts's face). */
function bump(x: number, y: number, z: number, c: readonly [number, number, number], sigma: number): number {
  const l = Math.hypot(c[0], c[1], c[2]);
  const dx = x - c[0] / l, dy = y - c[1] / l, dz = z - c[2] / l;
  return Math.exp(-(dx * dx + dy * dy + dz * dz) / (2 * sigma * sigma));
}

/**
 * The mesh samples' face and three targets of the same vertices, each moving them by smooth
 * bumps about the head's center in its own frame: 'smile' (the mouth's corners up and back),
 * 'brows-up' (the brows raised), 'jaw-open' (the chin and lower lip down).
 */
function face(d: number): ShapeSampleObject {
  const mesh = sampleMesh('face', d), p = mesh.positions;
  const center = findKernelPoint(mesh);
  const c = center ? [center[0]!, center[1]!, center[2]!] as [number, number, number] : undefined;
  // directions from the middle of the head (about 1.2 up: the head is 2.3 tall, on the ground)
  let minY = Infinity, maxY = -Infinity;
  for (let i = 1; i < p.length; i += 3) { minY = Math.min(minY, p[i]!); maxY = Math.max(maxY, p[i]!); }
  const mid = (minY + maxY) / 2;
  const target = (name: string, move: (x: number, y: number, z: number, out: number[]) => void) => {
    const q = new Float64Array(p.length), delta = [0, 0, 0];
    for (let i = 0; i < p.length; i += 3) {
      const x = p[i]!, y = p[i + 1]! - mid, z = p[i + 2]!, l = Math.hypot(x, y, z) || 1;
      delta[0] = 0; delta[1] = 0; delta[2] = 0;
      move(x / l, y / l, z / l, delta);
      q[i] = p[i]! + delta[0]!; q[i + 1] = p[i + 1]! + delta[1]!; q[i + 2] = p[i + 2]! + delta[2]!;
    }
    return { name, positions: q };
  };
  const targets = [
    target('smile', (x, y, z, o) => {
      for (const side of [-1, 1]) {
        const k = bump(x, y, z, [0.3 * side, -0.35, 0.9], 0.09);
        o[0] += 0.05 * side * k; o[1] += 0.07 * k; o[2] -= 0.04 * k;
      }
    }),
    target('brows-up', (x, y, z, o) => { for (const side of [-1, 1]) o[1] += 0.08 * bump(x, y, z, [0.34 * side, 0.4, 0.85], 0.1); }),
    target('jaw-open', (x, y, z, o) => { const k = bump(x, y, z, [0, -0.75, 0.65], 0.22); o[1] -= 0.18 * k; o[2] -= 0.03 * k; }),
  ];
  return c ? { mesh, center: c, targets } : { mesh, targets };
}
