import { describe, expect, it } from 'vitest';
import {
  addDeformer, baseMesh, boundsOf, cylinderTwistProject, defaultDeformer, hingeProject, evaluateMesh, ffdSampleProject, fitLattice, keyField, latticeRestPoints, meshProject,
  mirroredLatticePoint, resetLatticePoints, setDeformerNumbers, setLatticeDivisions, trackOf, validateProject, verticesOutsideLattice,
  type NewDeformer, type Project,
} from '../../../src/document/index';

const MESH = 'm1';
const TUBE = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };

function withLattice(extra?: (bounds: ReturnType<typeof boundsOf>) => NewDeformer): Project {
  const bounds = boundsOf(baseMesh(TUBE).positions);
  let project = addDeformer(meshProject('t', TUBE), MESH, defaultDeformer('lattice', bounds)).project;
  if (extra) project = addDeformer(project, MESH, extra(bounds)).project;
  return project;
}
const latticeOf = (project: Project) => {
  const d = project.deformers.f1!;
  if (d.kind !== 'lattice') throw new Error('f1 is not a lattice');
  return d;
};

describe('document/deform lattice', () => {
  describe('schema', () => {
    it('takes the FFD sample: a keyed bulge lattice, then a bend', () => {
      const project = ffdSampleProject();
      expect(validateProject(project).ok).toBe(true);
      expect(project.meshes[MESH]!.stack.map((id) => project.deformers[id]!.kind)).toEqual(['lattice', 'bend']);
      // 4 x 4 points in each of the two middle layers, x and z of each keyed
      expect(Object.keys(project.tracks)).toHaveLength(2 * 16 * 2);
    });

    it('refuses coplanar axes and a wrong number of points, naming the field', () => {
      const project = withLattice();
      const lattice = latticeOf(project);
      const flat = { ...project, deformers: { f1: { ...lattice, axes: [[1, 0, 0], [0, 1, 0], [1, 1, 0]] as typeof lattice.axes } } };
      const result = validateProject(flat);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.error).toContain('axes');
      const short = { ...project, deformers: { f1: { ...lattice, points: lattice.points.slice(3) } } };
      const second = validateProject(short);
      expect(second.ok).toBe(false);
      if (!second.ok) expect(second.error).toContain('points');
    });
  });

  describe('evaluateMesh', () => {
    it('gives an undone edit\'s shape back, though the edit wrote into the mesh\'s buffers since', () => {
      const rest = withLattice();
      const project = setDeformerNumbers(rest, 'f1', [['points.1', latticeOf(rest).points[1]! - 0.5]], 0);
      const before = evaluateMesh(project, project.meshes[MESH]!).deformedAt(0).positions.slice();
      const edited = setDeformerNumbers(project, 'f1', [['points.1', latticeOf(rest).points[1]! - 1]], 0);
      const moved = evaluateMesh(edited, edited.meshes[MESH]!).deformedAt(0).positions.slice();
      expect(moved).not.toEqual(before);
      // the project before the edit (as undo brings it back): its evaluation is memoized, its shape must be its own
      expect(evaluateMesh(project, project.meshes[MESH]!).deformedAt(0).positions).toEqual(before);
    });

    it('leaves the mesh where it is while the lattice rests, and moves it when a point moves', () => {
      const project = withLattice();
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const rest = model.deformedAt(0).positions;
      let worst = 0;
      for (let i = 0; i < rest.length; i++) worst = Math.max(worst, Math.abs(rest[i]! - model.base.positions[i]!));
      // the displacement form: exactly the identity at rest
      expect(worst).toBe(0);
      expect(verticesOutsideLattice(model, latticeOf(project))).toBe(0);
      // the top middle points (j = 3 of 0..3) lifted by 1: the top pole (0, 4, 0) rises, the bottom pole stays
      const lattice = latticeOf(project);
      const top: Array<readonly [string, number]> = [];
      for (let i = 0; i <= 3; i++) for (let k = 0; k <= 3; k++) top.push([`points.${3 * ((i * 4 + 3) * 4 + k) + 1}`, lattice.points[3 * ((i * 4 + 3) * 4 + k) + 1]! + 1]);
      const moved = setDeformerNumbers(project, 'f1', top, 0);
      const shape = evaluateMesh(moved, moved.meshes[MESH]!).deformedAt(0).positions;
      const count = shape.length / 3;
      let topPole = -1, bottomPole = -1;
      for (let v = 0; v < count; v++) {
        if (model.base.positions[3 * v]! === 0 && model.base.positions[3 * v + 2]! === 0) {
          if (model.base.positions[3 * v + 1]! === 4) topPole = v;
          if (model.base.positions[3 * v + 1]! === 0) bottomPole = v;
        }
      }
      // the lattice spans y -0.2 .. 4.2 (5 % padding): the top pole has t = 4.2 / 4.4 and rises by
      // B_3(t) = t^3 = 0.869741...; the bottom pole, t = 0.2 / 4.4, by t^3 = 9.391e-5
      expect(shape[3 * topPole + 1]! - 4).toBeCloseTo((4.2 / 4.4) ** 3, 10);
      expect(shape[3 * bottomPole + 1]!).toBeCloseTo((0.2 / 4.4) ** 3, 12);
    });

    it('says how many vertices a shrunk lattice leaves outside', () => {
      let project = withLattice();
      const bounds = boundsOf(baseMesh(TUBE).positions);
      project = fitLattice(project, 'f1', { min: bounds.min, max: [bounds.max[0], 2, bounds.max[2]] });
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const outside = verticesOutsideLattice(model, latticeOf(project))!;
      // the upper half of the tube (y > 2.1) is outside
      expect(outside).toBeGreaterThan(model.vertexCount / 3);
      expect(outside).toBeLessThan(model.vertexCount * 0.6);
    });
  });

  describe('commands', () => {
    it('rebinds with new divisions at rest, fits round the mesh turned about y, resets points, mirrors indices', () => {
      let project = withLattice();
      project = setDeformerNumbers(project, 'f1', [['points.0', 5]], 0);
      project = setLatticeDivisions(project, 'f1', [2, 3, 1]);
      const lattice = latticeOf(project);
      expect(lattice.points).toHaveLength(3 * 3 * 4 * 2);
      expect(lattice.points).toEqual(latticeRestPoints(lattice.origin, lattice.axes, [2, 3, 1]));
      // turned a quarter turn about +y: the S axis (along x) now points along -z
      const bounds = boundsOf(baseMesh(TUBE).positions);
      const turned = latticeOf(fitLattice(project, 'f1', bounds, 90));
      expect(turned.axes[0][2]).toBeLessThan(0);
      expect(Math.abs(turned.axes[0][0])).toBeLessThan(1e-12);
      // mirror of (i, j, k) is (l - i, j, k): for l, m, n = 2, 3, 1, point (0, 1, 1) = 3 <-> (2, 1, 1) = 19
      expect(mirroredLatticePoint([2, 3, 1], 3)).toBe(19);
      expect(mirroredLatticePoint([2, 3, 1], 19)).toBe(3);
      const moved = setDeformerNumbers(project, 'f1', [['points.3', 9]], 0);
      expect(latticeOf(resetLatticePoints(moved, 'f1', [1], 0)).points).toEqual(lattice.points);
    });

    it('drops the keys of the points when it binds anew (other divisions, or fitted again): they name other points now', () => {
      const sample = ffdSampleProject();
      const id = sample.meshes[MESH]!.stack[0]!;
      expect(Object.keys(sample.tracks).length).toBeGreaterThan(0);
      const rebound = setLatticeDivisions(sample, id, [4, 3, 3]);
      expect(rebound.tracks).toEqual({});
      expect(validateProject(rebound).ok).toBe(true);
      const refitted = fitLattice(sample, id, boundsOf(baseMesh(sample.meshes[MESH]!.source).positions));
      expect(refitted.tracks).toEqual({});
      // the same divisions: nothing to bind, nothing dropped
      expect(setLatticeDivisions(sample, id, [3, 3, 3])).toBe(sample);
    });

    it('keys the numbers that are animated and writes the others in one record', () => {
      let project = withLattice();
      project = keyField(project, { collection: 'deformers', recordId: 'f1', field: 'points.0' }, 0, latticeOf(project).points[0]!).project;
      const next = setDeformerNumbers(project, 'f1', [['points.0', 1], ['points.1', 2]], 1);
      expect(latticeOf(next).points[1]).toBe(2);
      // points.0 is animated: keyed at 1 s, its stored value untouched
      expect(latticeOf(next).points[0]).toBe(latticeOf(project).points[0]);
      expect(trackOf(next, { collection: 'deformers', recordId: 'f1', field: 'points.0' })!.keys.map((k) => k.value)).toEqual([latticeOf(project).points[0], 1]);
    });
  });

  describe('cylindrical lattice', () => {
    it('is exactly the identity at rest, and its twist sample turns the top and leaves the bottom and the axis', () => {
      const bounds = boundsOf(baseMesh(TUBE).positions);
      const rest = addDeformer(meshProject('c', TUBE), MESH, defaultDeformer('cylinder', bounds)).project;
      expect(validateProject(rest).ok).toBe(true);
      const model = evaluateMesh(rest, rest.meshes[MESH]!);
      expect(Array.from(model.deformedAt(0).positions)).toEqual(Array.from(model.base.positions));

      const twisted = cylinderTwistProject();
      expect(validateProject(twisted).ok).toBe(true);
      const twistedModel = evaluateMesh(twisted, twisted.meshes[MESH]!);
      const shape = twistedModel.deformedAt(0).positions;
      const base = twistedModel.base.positions;
      let poleTop = -1, rimTop = -1, rimBottom = -1;
      for (let v = 0; v < base.length / 3; v++) {
        const [x, y, z] = [base[3 * v]!, base[3 * v + 1]!, base[3 * v + 2]!];
        if (x === 0 && z === 0 && y === 4) poleTop = v;
        if (Math.abs(x - 0.5) < 1e-12 && Math.abs(z) < 1e-12 && Math.abs(y - 3.95) < 1e-12) rimTop = v;
        if (Math.abs(x - 0.5) < 1e-12 && Math.abs(z) < 1e-12 && Math.abs(y - 0.05) < 1e-12) rimBottom = v;
      }
      // on the axis only the axis points act, and they did not move
      expect([shape[3 * poleTop]!, shape[3 * poleTop + 2]!]).toEqual([0, 0]);
      // the top rim turned towards -z (a right-handed turn about +y), the bottom rim barely
      expect(shape[3 * rimTop + 2]!).toBeLessThan(-0.2);
      expect(Math.abs(shape[3 * rimBottom + 2]!)).toBeLessThan(0.05);
    });
  });

  describe('hinge', () => {
    /** The volume a closed mesh holds, by the divergence theorem (positive when it faces outward). */
    function volume(positions: Float64Array, indices: Uint32Array): number {
      let v = 0;
      for (let t = 0; t < indices.length; t += 3) {
        const [a, b, c] = [3 * indices[t]!, 3 * indices[t + 1]!, 3 * indices[t + 2]!];
        v += (positions[a]! * (positions[b + 1]! * positions[c + 2]! - positions[b + 2]! * positions[c + 1]!)
          - positions[a + 1]! * (positions[b]! * positions[c + 2]! - positions[b + 2]! * positions[c]!)
          + positions[a + 2]! * (positions[b]! * positions[c + 1]! - positions[b + 1]! * positions[c]!)) / 6;
      }
      return v;
    }

    it('is straight at 0 degrees, and at 150 swings the top towards -z without turning the skin inside out', () => {
      const project = hingeProject();
      expect(validateProject(project).ok).toBe(true);
      const model = evaluateMesh(project, project.meshes[MESH]!);
      const straight = model.deformedAt(0);
      let worst = 0;
      for (let i = 0; i < straight.positions.length; i++) worst = Math.max(worst, Math.abs(straight.positions[i]! - model.base.positions[i]!));
      expect(worst).toBeLessThan(1e-12);
      const restVolume = volume(model.base.positions, model.base.indices);
      // a tube of radius 0.5 and height 4, bevelled: a little under pi 0.25 4 = 3.14
      expect(restVolume).toBeGreaterThan(3);
      const bent = model.deformedAt(4);
      expect(bent.problems).toEqual({});
      let top = -1;
      for (let v = 0; v < model.vertexCount; v++) if (model.base.positions[3 * v + 1] === 4 && model.base.positions[3 * v] === 0) top = v;
      // 150 degrees: the top (2 above the joint) ends below its height and well towards -z
      expect(bent.positions[3 * top + 2]!).toBeLessThan(-1);
      expect(bent.positions[3 * top + 1]!).toBeLessThan(3);
      // folded skin would cancel volume: bent, the tube keeps most of it (muscles swell it a little)
      const bentVolume = volume(bent.positions, bent.indices);
      expect(bentVolume).toBeGreaterThan(0.8 * restVolume);
      expect(bentVolume).toBeLessThan(1.6 * restVolume);
    });
  });
});
