import { describe, expect, it } from 'vitest';
import {
  addMesh, downhillFrom, evaluateProject, focusOf, meshFocusOf, pathAcross, pathToolsSampleProject, rideSurfacePath,
  nearestOnSurface, setPathKind, surfaceNormalAt, surfaceOf, validateProject, type Project, type SurfacePathResult,
} from '../../src/document/index';
import { rotateVector } from '../../src/engine/index';

const project = pathToolsSampleProject();
const { objectId, pathId } = focusOf(project);
const terrainId = meshFocusOf(project)!;
const terrain = surfaceOf(project.meshes[terrainId]!.source);
const withSphere = addMesh(project, 'Sphere', { kind: 'sample', sample: 'sphere', detail: 1 });
const sphereId = withSphere.meshId;
const sphere = surfaceOf(withSphere.project.meshes[sphereId]!.source);

function found(result: SurfacePathResult | { refusal: string }): SurfacePathResult {
  if ('refusal' in result) throw new Error(result.refusal);
  return result;
}
function ridden(result: ReturnType<typeof rideSurfacePath>) {
  if ('refusal' in result) throw new Error(result.refusal);
  return result;
}

/** The distance from (x, y, z) to the polyline `line` (flat xyz). */
function distanceToPolyline(line: Float64Array, x: number, y: number, z: number): number {
  let best = Infinity;
  for (let i = 3; i < line.length; i += 3) {
    const ax = line[i - 3]!, ay = line[i - 2]!, az = line[i - 1]!;
    const dx = line[i]! - ax, dy = line[i + 1]! - ay, dz = line[i + 2]! - az;
    const len2 = dx * dx + dy * dy + dz * dz;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy + (z - az) * dz) / len2)) : 0;
    best = Math.min(best, Math.hypot(ax + t * dx - x, ay + t * dy - y, az + t * dz - z));
  }
  return best;
}

/** The object's path, drawn densely (4 000 points at equal u). */
function drawnPath(p: Project): Float64Array {
  const curve = evaluateProject(p).paths[pathId!]!.curve!;
  const out = new Float64Array(3 * 4001);
  for (let i = 0; i <= 4000; i++) out.set(curve.point(i / 4000), 3 * i);
  return out;
}

describe('document/surface', () => {
  it('the sample is a valid project: the plane over the terrain (the first mesh, empty stack)', () => {
    expect(validateProject(project).ok).toBe(true);
    expect(project.meshes[terrainId]!.source).toMatchObject({ kind: 'sample', sample: 'terrain' });
    expect(project.meshes[terrainId]!.stack).toEqual([]);
    expect(objectId).not.toBeNull();
  });

  it('surfaceNormalAt: on the sphere the normal is the radial direction (within the facets)', () => {
    const n = surfaceNormalAt(sphere, [0.6, 1.8, 0]);
    const r = Math.hypot(0.6, 0.8);
    expect(n[0]! * (0.6 / r) + n[1]! * (0.8 / r)).toBeGreaterThan(0.995);
  });

  describe('rideSurfacePath', () => {
    const across = found(pathAcross(sphere, 5, 200));
    const down = found(downhillFrom(terrain, [3, 3, -2.5]));

    it.each([['across the sphere', sphereId, across, withSphere.project], ['downhill on the terrain', terrainId, down, project]] as const)(
      '%s: the fitted path is within the tolerance of every point; a few keys, one undo step of a valid project', (_, meshId, result, start) => {
        const toleranceM = 0.02;
        const done = ridden(rideSurfacePath(start, { objectId: objectId!, meshId, points: result.points, toleranceM }));
        expect(validateProject(done.project).ok).toBe(true);
        expect(done.kind).toBe('catmull-rom');
        expect(done.keyCount).toBeLessThan(result.points.length / 3);
        expect(done.maxErrorM).toBeLessThanOrEqual(toleranceM);
        const line = drawnPath(done.project);
        let worst = 0;
        for (let i = 0; i < result.points.length; i += 3) worst = Math.max(worst, distanceToPolyline(line, result.points[i]!, result.points[i + 1]!, result.points[i + 2]!));
        // the drawn polyline is a chord of the curve, a hair off it
        expect(worst).toBeLessThanOrEqual(toleranceM + 1e-3);
      });

    it('the orientation keys: one a key, at increasing times; the nose along the path, the head up along the surface normal', () => {
      const done = ridden(rideSurfacePath(project, { objectId: objectId!, meshId: terrainId, points: down.points, toleranceM: 0.02 }));
      const object = done.project.objects[objectId!]!;
      expect(object.rotation.timing).toBe('keys');
      expect(object.rotation.keys.length).toBe(done.keyCount);
      const evaluated = evaluateProject(done.project).objects[objectId!]!;
      const up = new Float64Array(3), nose = new Float64Array(3), there = new Float64Array(3), ahead = new Float64Array(3);
      object.rotation.keys.forEach((key, i) => {
        if (i > 0) expect(key.timeSec).toBeGreaterThan(object.rotation.keys[i - 1]!.timeSec);
        const at = evaluated.positionAt(key.timeSec, there)!;
        rotateVector(up, Float64Array.from(key.q), [0, 1, 0]);
        rotateVector(nose, Float64Array.from(key.q), [0, 0, 1]);
        const n = surfaceNormalAt(terrain, at);
        // the key's up is the normal, made perpendicular to the nose (which lies along the ground)
        expect(up[0]! * n[0]! + up[1]! * n[1]! + up[2]! * n[2]!).toBeGreaterThan(0.98);
        // and the nose points where the plane goes next
        const later = evaluated.positionAt(Math.min(project.durationSec, key.timeSec + 1e-3), ahead)!;
        const step = [later[0]! - at[0]!, later[1]! - at[1]!, later[2]! - at[2]!];
        const length = Math.hypot(...step);
        if (length > 1e-9) expect((nose[0]! * step[0]! + nose[1]! * step[1]! + nose[2]! * step[2]!) / length).toBeGreaterThan(0.9);
      });
    });

    it('lifts the path along the normal: the plane rides liftM above the sphere', () => {
      const done = ridden(rideSurfacePath(withSphere.project, { objectId: objectId!, meshId: sphereId, points: across.points, toleranceM: 0.005, liftM: 0.2 }));
      for (const key of done.project.paths[pathId!]!.keys) {
        const [x, y, z] = key.position;
        expect(Math.hypot(x, y - 1, z)).toBeGreaterThan(1.15);
        expect(Math.hypot(x, y - 1, z)).toBeLessThan(1.21);
      }
    });

    it('keeps a Kochanek-Bartels path of its kind; a Bezier path gets Catmull-Rom keys', () => {
      const kb = ridden(rideSurfacePath(setPathKind(project, pathId!, 'kochanek-bartels'), { objectId: objectId!, meshId: terrainId, points: down.points, toleranceM: 0.02 }));
      expect(kb.project.paths[pathId!]!.kind).toBe('kochanek-bartels');
      const bezier = ridden(rideSurfacePath(setPathKind(project, pathId!, 'bezier'), { objectId: objectId!, meshId: terrainId, points: down.points, toleranceM: 0.02 }));
      expect(bezier.project.paths[pathId!]!.kind).toBe('catmull-rom');
    });

    it.each([
      ['no such object', { objectId: 'nobody' }, /no object nobody/],
      ['no such mesh', { meshId: 'm9' }, /no surface m9/],
      ['one point', { points: [0, 1, 0] }, /at least two points/],
      ['a point that is not finite', { points: [0, 1, 0, NaN, 1, 0] }, /point 2/],
      ['a zero tolerance', { toleranceM: 0 }, /tolerance must be a distance above 0/],
      ['a negative lift', { liftM: -1 }, /height above the surface/],
    ] as const)('refuses %s in words and leaves the project as it was', (_, change, message) => {
      const before = JSON.stringify(project);
      const result = rideSurfacePath(project, { objectId: objectId!, meshId: terrainId, points: down.points, toleranceM: 0.02, ...change });
      expect('refusal' in result && result.refusal).toMatch(message);
      expect(JSON.stringify(project)).toBe(before);
    });
  });

  describe('pathAcross and downhillFrom', () => {
    it('refuse the same vertex twice, and a path the engine refuses, in words', () => {
      expect(pathAcross(sphere, 7, 7)).toMatchObject({ refusal: expect.stringMatching(/two different/) });
      // the two poles of the sphere: their normals cancel, the plane is undefined
      const count = sphere.mesh.positions.length / 3;
      expect(pathAcross(sphere, 0, count - 1)).toMatchObject({ refusal: expect.stringMatching(/No path across from vertex 0/) });
    });

    it('a ball dropped at the hollow does not roll; one dropped on a hill rolls down, never up', () => {
      const p = terrain.mesh.positions;
      let lowest = 0;
      for (let v = 0; v < p.length / 3; v++) if (p[3 * v + 1]! < p[3 * lowest + 1]!) lowest = v;
      expect(downhillFrom(terrain, [p[3 * lowest]!, p[3 * lowest + 1]!, p[3 * lowest + 2]!])).toMatchObject({ refusal: expect.stringMatching(/does not roll/) });
      const down = found(downhillFrom(terrain, [3, 3, -2.5]));
      for (let i = 4; i < down.points.length; i += 3) expect(down.points[i]!).toBeLessThanOrEqual(down.points[i - 3]! + 1e-12);
      expect(down.lengthM).toBeGreaterThan(1);
    });
  });
});

describe('document/surface: nearestOnSurface', () => {
  const small = [surfaceOf({ kind: 'sample', sample: 'terrain', detail: 1 }), surfaceOf({ kind: 'sample', sample: 'sphere', detail: 1 })];

  it('a point on a face is found on it, at distance 0; its normal is that face\'s blend of vertex normals (seeded)', () => {
    let seed = 7;
    const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (const surface of small) {
      const { positions: p, indices } = surface.mesh;
      for (let trial = 0; trial < 30; trial++) {
        const f = Math.floor(random() * (indices.length / 3));
        const w = [random() + 0.05, random() + 0.05, random() + 0.05], sum = w[0]! + w[1]! + w[2]!;
        const point = [0, 1, 2].map((c) => [0, 1, 2].reduce((acc, k) => acc + (w[k]! / sum) * p[3 * indices[3 * f + k]! + c]!, 0));
        const found = nearestOnSurface(surface, point);
        expect(found.distanceM).toBeLessThan(1e-9);
        expect(found.face).toBe(f);
        const n = surfaceNormalAt(surface, point);
        const blend = [0, 1, 2].map((c) => [0, 1, 2].reduce((acc, k) => acc + (w[k]! / sum) * surface.normals[3 * indices[3 * f + k]! + c]!, 0));
        const length = Math.hypot(...blend);
        for (let c = 0; c < 3; c++) expect(n[c]!).toBeCloseTo(blend[c]! / length, 9);
      }
    }
  });

  it('off the surface (near it and far away) no face is nearer than the one found: against every face sampled (seeded)', () => {
    let seed = 11;
    const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (const surface of small) {
      const { positions: p, indices } = surface.mesh;
      for (let trial = 0; trial < 20; trial++) {
        const f = Math.floor(random() * (indices.length / 3));
        const spread = trial % 5 === 4 ? 30 : 0.8;
        const point = [0, 1, 2].map((c) => p[3 * indices[3 * f]! + c]! + spread * (random() - 0.5));
        const found = nearestOnSurface(surface, point);
        // every face's corners and points between them are at least as far as the nearest point found
        let sampled = Infinity;
        for (let g = 0; g < indices.length / 3; g++) {
          for (let a = 0; a <= 3; a++) for (let b = 0; a + b <= 3; b++) {
            const q = [0, 1, 2].map((c) => ((3 - a - b) * p[3 * indices[3 * g]! + c]! + a * p[3 * indices[3 * g + 1]! + c]! + b * p[3 * indices[3 * g + 2]! + c]!) / 3);
            sampled = Math.min(sampled, Math.hypot(q[0]! - point[0]!, q[1]! - point[1]!, q[2]! - point[2]!));
          }
        }
        expect(found.distanceM).toBeLessThanOrEqual(sampled + 1e-12);
        expect(Math.hypot(...surfaceNormalAt(surface, point))).toBeCloseTo(1, 12);
      }
    }
  });
});
