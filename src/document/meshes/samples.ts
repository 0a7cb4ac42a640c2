import type { TriangleMesh } from '../../engine/index';
import { lathe, steps } from './lathe';
import { terrain } from './terrain';

/**
 * The project's own sample meshes, made in code (never copied from elsewhere): each stands on
 * the ground (y = 0) about the y axis, so a bend along y and a taper or twist about it act
 * on its height. `detail` (1..6) multiplies the resolution; detail 1 is light enough for a
 * test, detail 6 is 55 730 vertices for the tube. The dense tube is the same tube about 4.3
 * times finer each way (detail 1: 25 346 vertices, detail 6: 1 040 210), for the GPU preview.
 * The terrain (terrain.ts) is the one open surface: a heightfield whose outside is up, for
 * paths across it and balls rolling down it.
 */
export const MESH_SAMPLES = ['tube', 'pawn', 'sphere', 'box', 'face', 'dense', 'terrain'] as const;
export type MeshSample = (typeof MESH_SAMPLES)[number];
export const MAX_DETAIL = 6;

export const MESH_SAMPLE_LABELS: Record<MeshSample, string> = {
  tube: 'Tube (subdivided, 4 units tall)',
  pawn: 'Chess pawn (turned profile)',
  sphere: 'Sphere',
  box: 'Box (subdivided)',
  face: 'Face (a head with nose, brows, mouth)',
  dense: 'Dense tube (1 million vertices at detail 6)',
  terrain: 'Terrain (hills round a valley, 10 x 10 units)',
};

/** The dense tube's resolution at `detail`: the tube's of round(26 d / 6), 26 at detail 6 (1 040 210 vertices). */
export function denseTubeScale(detail: number): number {
  return Math.round((26 * detail) / 6);
}

/** The sample `name` at `detail`. */
export function sampleMesh(name: MeshSample, detail: number): TriangleMesh {
  const d = Math.max(1, Math.min(MAX_DETAIL, Math.round(detail)));
  switch (name) {
    case 'tube': return tube(d);
    case 'pawn': return pawn(d);
    case 'sphere': return sphere(d);
    case 'box': return box(d);
    case 'face': return face(d);
    case 'dense': return tube(denseTubeScale(d));
    case 'terrain': return terrain(d);
  }
}

/** A closed tube of radius 0.5 from y = 0 to y = 4: 24 d around, 64 d + 3 rings (fine enough to bend smoothly). */
function tube(d: number): TriangleMesh {
  const rings = 64 * d, around = 24 * d;
  // a small bevel at each rim so the caps' normals do not smear the side's
  const profile: Array<[number, number]> = [[0, 0], [0.45, 0], [0.5, 0.05]];
  for (const y of steps(0.05, 3.95, rings).slice(1, -1)) profile.push([0.5, y]);
  profile.push([0.5, 3.95], [0.45, 4], [0, 4]);
  return lathe(profile, around);
}

/** A pawn about 2.2 units tall: base, collar, a waisted stem, a neck ring and a round head. */
function pawn(d: number): TriangleMesh {
  const profile: Array<[number, number]> = [[0, 0]];
  const push = (r: number, y: number) => profile.push([r, y]);
  // base: a wide foot with a rounded edge
  for (const a of steps(-Math.PI / 2, Math.PI / 2, 4 * d)) push(0.7 + 0.08 * Math.cos(a), 0.08 + 0.08 * Math.sin(a));
  push(0.62, 0.22);
  // the stem narrowing in a smooth waist up to the neck
  for (const y of steps(0.3, 1.35, 12 * d)) {
    const s = (y - 0.3) / 1.05;
    push(0.55 - 0.33 * Math.sin((s * Math.PI) / 2) ** 0.8, y);
  }
  // the collar under the head
  for (const a of steps(-Math.PI / 2, Math.PI / 2, 4 * d)) push(0.36 + 0.05 * Math.cos(a), 1.42 + 0.05 * Math.sin(a));
  push(0.2, 1.5);
  // the head: a sphere of radius 0.36 centred at 1.82, from just above the neck to the top pole
  const start = Math.asin((1.5 - 1.82) / 0.36);
  for (const a of steps(start, Math.PI / 2, 10 * d).slice(1)) {
    const r = 0.36 * Math.cos(a);
    push(r < 1e-9 ? 0 : r, 1.82 + 0.36 * Math.sin(a));
  }
  return lathe(profile, 24 * d);
}

/** A sphere of radius 1 centred at (0, 1, 0): 12 d latitudes, 24 d longitudes. */
function sphere(d: number): TriangleMesh {
  const profile: Array<[number, number]> = [];
  for (const a of steps(-Math.PI / 2, Math.PI / 2, 12 * d)) {
    const r = Math.cos(a);
    profile.push([Math.abs(a) === Math.PI / 2 ? 0 : r, 1 + Math.sin(a)]);
  }
  return lathe(profile, 24 * d);
}

/**
 * A 2-unit box on the ground (x, z in [-1, 1], y in [0, 2]), each face an 8 d x 8 d grid; the
 * faces share their edge vertices, so the mesh is watertight.
 */
function box(d: number): TriangleMesh {
  const n = 8 * d;
  const positions: number[] = [];
  const indices: number[] = [];
  const index = new Map<string, number>();
  const vertex = (x: number, y: number, z: number): number => {
    const key = `${x},${y},${z}`;
    let i = index.get(key);
    if (i === undefined) {
      i = positions.length / 3;
      index.set(key, i);
      positions.push(x, y + 1, z);
    }
    return i;
  };
  // each face: its normal axis and sign, and two in-face axes (u, v) with u x v = the outward normal
  const faces: Array<[number, number, number, number]> = [
    [0, 1, 1, 2], [0, -1, 2, 1], [1, 1, 2, 0], [1, -1, 0, 2], [2, 1, 0, 1], [2, -1, 1, 0],
  ];
  for (const [axis, sign, u, v] of faces) {
    const grid: number[][] = [];
    for (let i = 0; i <= n; i++) {
      grid.push([]);
      for (let j = 0; j <= n; j++) {
        const p = [0, 0, 0];
        p[axis] = sign;
        p[u] = -1 + (2 * i) / n;
        p[v] = -1 + (2 * j) / n;
        grid[i]!.push(vertex(p[0]!, p[1]!, p[2]!));
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const a = grid[i]![j]!, b = grid[i + 1]![j]!, c = grid[i + 1]![j + 1]!, e = grid[i]![j + 1]!;
        indices.push(a, b, c, a, c, e);
      }
    }
  }
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) };
}

/** A gaussian bump of the unit direction (x, y, z) round the unit direction c, sigma wide (radians, near enough). */
function bump(x: number, y: number, z: number, c: readonly [number, number, number], sigma: number): number {
  const l = Math.hypot(c[0], c[1], c[2]);
  const dx = x - c[0] / l, dy = y - c[1] / l, dz = z - c[2] / l;
  return Math.exp(-(dx * dx + dy * dy + dz * dz) / (2 * sigma * sigma));
}

/**
 * A head about 2.4 units tall facing +z, for keying expressions with a lattice: a sphere
 * (16 d latitudes, 32 d longitudes) pushed along its radius by smooth bumps (a nose, brows
 * over two eye sockets, cheeks, a chin, a mouth groove), then stretched into an egg.
 */
function face(d: number): TriangleMesh {
  const profile: Array<[number, number]> = [];
  for (const a of steps(-Math.PI / 2, Math.PI / 2, 16 * d)) profile.push([Math.abs(a) === Math.PI / 2 ? 0 : Math.cos(a), Math.sin(a)]);
  const head = lathe(profile, 32 * d);
  const p = head.positions;
  for (let i = 0; i < p.length; i += 3) {
    const x = p[i]!, y = p[i + 1]!, z = p[i + 2]!;
    let r = 1 + 0.28 * bump(x, y, z, [0, -0.05, 1], 0.11) + 0.07 * bump(x, y, z, [0, -0.8, 0.6], 0.16);
    for (const side of [-1, 1]) {
      r += -0.13 * bump(x, y, z, [0.34 * side, 0.22, 0.92], 0.1) + 0.07 * bump(x, y, z, [0.34 * side, 0.4, 0.85], 0.08)
        + 0.06 * bump(x, y, z, [0.5 * side, -0.2, 0.8], 0.15);
    }
    // the mouth: a groove across the front, 0.5 wide and thin
    if (z > 0) r -= 0.12 * Math.exp(-((x / 0.24) ** 2 + ((y + 0.42) / 0.05) ** 2) / 2);
    p[i] = 0.85 * r * x; p[i + 1] = 1.15 * r * y; p[i + 2] = 0.95 * r * z;
  }
  // stood on the ground and centred like the others (the nose moves the mean forward a little)
  let minY = Infinity, meanX = 0, meanZ = 0;
  for (let i = 0; i < p.length; i += 3) { minY = Math.min(minY, p[i + 1]!); meanX += p[i]!; meanZ += p[i + 2]!; }
  meanX /= p.length / 3; meanZ /= p.length / 3;
  for (let i = 0; i < p.length; i += 3) { p[i]! -= meanX; p[i + 1]! -= minY; p[i + 2]! -= meanZ; }
  return head;
}
export { terrainHeight, TERRAIN_HALF_M } from './terrain';
