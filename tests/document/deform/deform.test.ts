import { describe, expect, it } from 'vitest';
import {
  addDeformer, baseMesh, boundsOf, defaultDeformer, deformSampleProject, evaluateMesh, keyField, meshProject, moveDeformer,
  moveTrackKey, removeDeformer, removeTrackKey, setDeformerEnabled, setDeformerNumber, stopAnimating, trackOf, validateProject,
  type NewDeformer, type Project,
} from '../../../src/document/index';
import { vertexNormals } from '../../../src/engine/index';

const MESH = 'm1';

/** The tube project with `deformers` stacked in order; their ids f1, f2, ... */
function tubeWith(...deformers: NewDeformer[]): Project {
  let project = meshProject('test', { kind: 'sample', sample: 'tube', detail: 1 });
  for (const d of deformers) project = addDeformer(project, MESH, d).project;
  return project;
}
const tubeBounds = () => boundsOf(baseMesh({ kind: 'sample', sample: 'tube', detail: 1 }).positions);
const twist = (angleMaxDeg: number): NewDeformer => ({ kind: 'twist', name: 'Twist', enabled: true, axis: 'y', zMin: 0, zMax: 4, angleMinDeg: 0, angleMaxDeg });

/** The vertex of the base mesh nearest `p`. */
function vertexNear(project: Project, p: [number, number, number]): number {
  const positions = evaluateMesh(project, project.meshes[MESH]!).base.positions;
  let best = 0, bestD = Infinity;
  for (let v = 0; v < positions.length / 3; v++) {
    const d = Math.hypot(positions[3 * v]! - p[0], positions[3 * v + 1]! - p[1], positions[3 * v + 2]! - p[2]);
    if (d < bestD) { bestD = d; best = v; }
  }
  return best;
}
const at = (positions: Float64Array, v: number) => [positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!];

describe('document/deform', () => {
  describe('schema', () => {
    it('takes the sample: a tube with a taper, a twist and a bend, two of them keyed', () => {
      const project = deformSampleProject();
      expect(validateProject(project).ok).toBe(true);
      expect(project.meshes[MESH]!.stack).toHaveLength(3);
      expect(Object.keys(project.tracks)).toHaveLength(2);
    });

    it.each([
      ['a taper whose zMax is not above zMin', { kind: 'taper', name: 't', enabled: true, axis: 'y', zMin: 2, zMax: 2, scaleMin: 1, scaleMax: 1 }, 'zMax'],
      ['a taper to scale 0 (its normals would be undefined)', { kind: 'taper', name: 't', enabled: true, axis: 'y', zMin: 0, zMax: 2, scaleMin: 1, scaleMax: 0 }, 'scaleMax'],
      // 2 rad a unit over 4 units is 8 rad > 2 pi
      ['a bend past a full turn', { kind: 'bend', name: 'b', enabled: true, axis: 'y', yMin: 0, yMax: 4, y0: 0, rate: 2 }, 'rate'],
      ['a grid with too few points', { kind: 'grid', name: 'g', enabled: true, plane: 'xy', origin: [0, 0], size: [1, 1], divisions: [2, 2], points: [0, 0] }, 'points'],
    ] as const)('refuses %s, naming the field', (_, deformer, field) => {
      const result = validateProject(tubeWith(deformer as unknown as NewDeformer));
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.error).toContain(field);
    });

    it('refuses a stack naming a missing deformer, a deformer in no stack, and a track on a field that is not a number', () => {
      const project = tubeWith(twist(90));
      const missing = { ...project, meshes: { [MESH]: { ...project.meshes[MESH]!, stack: ['f1', 'f9'] } } };
      expect(validateProject(missing).ok).toBe(false);
      const orphan = { ...project, meshes: { [MESH]: { ...project.meshes[MESH]!, stack: [] } } };
      expect(validateProject(orphan).ok).toBe(false);
      const keyed = keyField(project, { collection: 'deformers', recordId: 'f1', field: 'angleMaxDeg' }, 0, 10).project;
      const wrongField = { ...keyed, tracks: { a1: { ...keyed.tracks.a1!, target: { collection: 'deformers' as const, recordId: 'f1', field: 'axis' } } } };
      expect(validateProject(wrongField).ok).toBe(false);
      expect(validateProject(keyed).ok).toBe(true);
    });
  });

  describe('commands', () => {
    it('adds, reorders, turns off and removes deformers, each edit leaving the rest as it was', () => {
      const bounds = tubeBounds();
      let project = tubeWith(defaultDeformer('taper', bounds), defaultDeformer('twist', bounds), defaultDeformer('bend', bounds));
      expect(project.meshes[MESH]!.stack).toEqual(['f1', 'f2', 'f3']);
      project = moveDeformer(project, MESH, 'f3', 0);
      expect(project.meshes[MESH]!.stack).toEqual(['f3', 'f1', 'f2']);
      expect(moveDeformer(project, MESH, 'f9', 0)).toBe(project);
      project = setDeformerEnabled(project, 'f1', false);
      expect(project.deformers.f1!.enabled).toBe(false);
      project = keyField(project, { collection: 'deformers', recordId: 'f2', field: 'angleMaxDeg' }, 1, 45).project;
      project = removeDeformer(project, 'f2');
      expect(project.meshes[MESH]!.stack).toEqual(['f3', 'f1']);
      // its track goes with it
      expect(project.tracks).toEqual({});
      expect(validateProject(project).ok).toBe(true);
    });

    it('keys a number: the first key starts a track, a key at the same time changes, typing on an animated number keys it', () => {
      let project = tubeWith(twist(90));
      const target = { collection: 'deformers' as const, recordId: 'f1', field: 'angleMaxDeg' };
      project = keyField(project, target, 0, 0).project;
      project = keyField(project, target, 2, 180).project;
      expect(trackOf(project, target)!.keys.map((k) => [k.timeSec, k.value])).toEqual([[0, 0], [2, 180]]);
      project = keyField(project, target, 2, 170).project;
      expect(trackOf(project, target)!.keys.map((k) => k.value)).toEqual([0, 170]);
      // typed at 1 s on an animated number: a key there, the static value untouched
      project = setDeformerNumber(project, 'f1', 'angleMaxDeg', 60, 1);
      expect(trackOf(project, target)!.keys.map((k) => [k.timeSec, k.value])).toEqual([[0, 0], [1, 60], [2, 170]]);
      expect(project.deformers.f1!.kind === 'twist' && project.deformers.f1!.angleMaxDeg).toBe(90);
      // a key moved in time stays between its neighbours
      const middle = trackOf(project, target)!.keys[1]!.id;
      project = moveTrackKey(project, trackOf(project, target)!.id, middle, 5);
      expect(trackOf(project, target)!.keys[1]!.timeSec).toBeLessThan(2);
      // removing the last key ends the animation and the number keeps that key's value
      const track = trackOf(project, target)!;
      for (const key of track.keys.slice(1)) project = removeTrackKey(project, track.id, key.id);
      project = removeTrackKey(project, track.id, track.keys[0]!.id);
      expect(trackOf(project, target)).toBeUndefined();
      expect(project.deformers.f1!.kind === 'twist' && project.deformers.f1!.angleMaxDeg).toBe(0);
      expect(validateProject(project).ok).toBe(true);
    });

    it('stops animating with the value it has now', () => {
      const target = { collection: 'deformers' as const, recordId: 'f1', field: 'angleMaxDeg' };
      const project = keyField(tubeWith(twist(90)), target, 0, 30).project;
      const stopped = stopAnimating(project, trackOf(project, target)!.id, 42);
      expect(stopped.tracks).toEqual({});
      expect(stopped.deformers.f1!.kind === 'twist' && stopped.deformers.f1!.angleMaxDeg).toBe(42);
    });
  });

  describe('evaluateMesh', () => {
    it('twists about y by the right hand: a quarter turn takes the top of the tube from +x to -z', () => {
      const project = tubeWith(twist(90));
      const v = vertexNear(project, [0.5, 3.95, 0]);
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const [x, y, z] = at(model.deformedAt(0).positions, v);
      // theta(3.95) = 90 deg x 3.95 / 4 = 88.875 deg; (0.5, 0) turned about +y: x = 0.5 cos, z = -0.5 sin
      const theta = (Math.PI / 2) * (3.95 / 4);
      expect(x).toBeCloseTo(0.5 * Math.cos(theta), 12);
      expect(y).toBeCloseTo(3.95, 12);
      expect(z).toBeCloseTo(-0.5 * Math.sin(theta), 12);
    });

    it('follows its tracks: an animated twist is half way at half time (linear keys)', () => {
      let project = tubeWith(twist(0));
      const target = { collection: 'deformers' as const, recordId: 'f1', field: 'angleMaxDeg' };
      project = keyField(project, target, 0, 0).project;
      project = keyField(project, target, 2, 180).project;
      const track = trackOf(project, target)!;
      project = { ...project, tracks: { [track.id]: { ...track, keys: track.keys.map((k) => ({ ...k, interpolation: 'linear' as const })) } } };
      const model = evaluateMesh(project, project.meshes[MESH]!);
      expect(model.animated).toBe(true);
      const v = vertexNear(project, [0.5, 4, 0]);
      // at 1 s the twist reaches 90 deg at y = 4: (0.5, 4, 0) -> (0, 4, -0.5)
      const [x, , z] = at(model.deformedAt(1).positions, v);
      const radius = Math.hypot(x, z);
      expect(Math.atan2(-z, x)).toBeCloseTo((Math.PI / 2) * (at(model.base.positions, v)[1]! / 4), 10);
      expect(radius).toBeCloseTo(Math.hypot(...at(model.base.positions, v).filter((_, i) => i !== 1)), 12);
    });

    it('gives the deformers at a time once for all who ask (the same answer again at that time, a new one at another)', () => {
      let project = tubeWith(twist(0));
      const target = { collection: 'deformers' as const, recordId: 'f1', field: 'angleMaxDeg' };
      project = keyField(project, target, 0, 0).project;
      project = keyField(project, target, 2, 180).project;
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const atOne = model.deformersAt(1);
      expect(model.deformersAt(1)).toBe(atOne);
      // the track's value there, not the one kept from another time: 0 at 0 s, 180 at 2 s
      const angle = (t: number) => { const d = model.deformersAt(t)[0]!; return d.kind === 'twist' ? d.angleMaxDeg : NaN; };
      expect(angle(0)).toBe(0);
      expect(angle(2)).toBe(180);
      expect(angle(1)).toBeGreaterThan(0);
      expect(angle(1)).toBeLessThan(180);
      expect(model.deformersAt(1)).not.toBe(atOne);
    });

    it('leaves out a deformer whose animated value is out of range at that time, and says why', () => {
      let project = tubeWith({ kind: 'taper', name: 'Taper', enabled: true, axis: 'y', zMin: 0, zMax: 4, scaleMin: 1, scaleMax: 0.5 });
      const target = { collection: 'deformers' as const, recordId: 'f1', field: 'zMax' };
      project = keyField(project, target, 0, 4).project;
      project = keyField(project, target, 2, -2).project;
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const late = model.deformedAt(2);
      expect(late.problems.f1).toMatch(/zMax/);
      // left out: the mesh as it is
      expect(Array.from(late.positions)).toEqual(Array.from(model.base.positions));
      expect(model.deformedAt(0).problems).toEqual({});
    });

    it('pulls a warp\'s seed by the whole displacement and its neighbours by S(i)', () => {
      const project0 = tubeWith(twist(0));
      const seed = vertexNear(project0, [0.5, 2, 0]);
      const project = addDeformer(meshProject('w', { kind: 'sample', sample: 'tube', detail: 1 }), MESH,
        { kind: 'warp', name: 'Warp', enabled: true, seeds: [seed], displacement: [0.3, 0, 0], edges: 3, power: 0 }).project;
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const shape = model.deformedAt(0);
      expect(at(shape.positions, seed)[0]! - at(model.base.positions, seed)[0]!).toBeCloseTo(0.3, 12);
      // a vertex 4 edges away (beyond n = 3) stays; S(1) = 1 - 1/4 = 0.75 for k = 0
      let moved = 0;
      for (let v = 0; v < model.vertexCount; v++) if (at(shape.positions, v)[0] !== at(model.base.positions, v)[0]) moved++;
      expect(moved).toBeGreaterThan(1);
      expect(moved).toBeLessThan(model.vertexCount / 4);
    });

    it('carries normals through taper, twist and bend (J^-T, axis permuted) as the deformed faces have them', () => {
      const bounds = boundsOf(baseMesh({ kind: 'sample', sample: 'tube', detail: 2 }).positions);
      let project = meshProject('n', { kind: 'sample', sample: 'tube', detail: 2 });
      for (const kind of ['taper', 'twist', 'bend'] as const) project = addDeformer(project, MESH, defaultDeformer(kind, bounds)).project;
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const shape = model.deformedAt(0);
      const fromFaces = vertexNormals({ positions: shape.positions, indices: shape.indices });
      let worst = 0;
      for (let v = 0; v < model.vertexCount; v++) {
        const y = model.base.positions[3 * v + 1]!;
        // the rims' vertices average faces across a crease: compare on the smooth side
        if (y < 0.1 || y > 3.9) continue;
        const dot = shape.normals[3 * v]! * fromFaces[3 * v]! + shape.normals[3 * v + 1]! * fromFaces[3 * v + 1]! + shape.normals[3 * v + 2]! * fromFaces[3 * v + 2]!;
        worst = Math.max(worst, Math.acos(Math.min(1, dot)));
      }
      // the face normals of a mesh 48 around and 131 rings tall are within a few degrees of the surface's
      expect(worst).toBeLessThan((4 * Math.PI) / 180);
    });
  });
});
