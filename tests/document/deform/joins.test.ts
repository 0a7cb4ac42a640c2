import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createLattice, createLatticeTraversal, joinLattices, type Lattice } from '../../../src/engine/index';
import {
  addDeformer, addTravelPath, baseMesh, boundsOf, deformerAt, evaluateMesh, evaluateObject, faceProject, fitLattice, joinedProject, joinNewLattice, joinRefusal,
  latticeRestPoints, meshProject, moveDeformer, nestLattice, parseProject, removeDeformer, serializeProject, setDeformerNumbers, setJoinContinuity,
  setLatticeDivisions, setMeshTravel, travelProject, unjoinLattice, validateProject, type DeformerDoc, type Project,
} from '../../../src/document/index';

const MESH = 'm1';
const TUBE = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };
type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;

const lattice = (project: Project, id: string): LatticeDoc => {
  const d = project.deformers[id];
  if (d?.kind !== 'lattice') throw new Error(`${id} is not a lattice`);
  return d;
};

/** The tube with a lattice round its lower half (f1) and, joined on its top face, one round the upper half (f2). */
function pair(continuity: 'C0' | 'C1'): Project {
  const origin = [-0.55, -0.1, -0.55] as [number, number, number];
  const axes = [[1.1, 0, 0], [0, 2.1, 0], [0, 0, 1.1]] as [[number, number, number], [number, number, number], [number, number, number]];
  const added = addDeformer(meshProject('t', TUBE), MESH, {
    kind: 'lattice', name: 'A', enabled: true, origin, axes, divisions: [3, 3, 3], points: latticeRestPoints(origin, axes, [3, 3, 3]), parentId: null, join: null,
  });
  return joinNewLattice(added.project, 'f1', 't1', continuity).project;
}

const index = (i: number, j: number, k: number) => (i * 4 + j) * 4 + k;

/** The engine's own joined pair with the document's points, for an independent evaluation. */
function enginePair(project: Project): { a: Lattice; b: Lattice } {
  const make = (d: LatticeDoc) => {
    const l = createLattice({ origin: d.origin, axes: [d.axes[0], d.axes[1], d.axes[2]], divisions: [...d.divisions] });
    l.controlPoints.set(d.points);
    return l;
  };
  return { a: make(lattice(project, 'f1')), b: make(lattice(project, 'f2')) };
}

describe('document/deform joins', () => {
  describe('joinNewLattice', () => {
    it('adds the partner one lattice along the face, just after it in the stack, the faces meeting', () => {
      const project = pair('C1');
      expect(validateProject(project).ok).toBe(true);
      expect(project.meshes[MESH]!.stack).toEqual(['f1', 'f2']);
      const b = lattice(project, 'f2');
      // A spans y -0.1..2.0: B starts at its top face, y = 2.0, and is as tall
      expect(b.origin[1]).toBeCloseTo(2.0, 12);
      expect(b.join).toEqual({ partnerId: 'f1', partnerFace: 't1', face: 't0', continuity: 'C1' });
    });

    it('refuses a second join, a nested lattice and one that is a parent, in words', () => {
      const project = pair('C0');
      expect(joinRefusal(project, 'f1')).toContain('joined already');
      expect(joinNewLattice(project, 'f1', 's1', 'C0').deformerId).toBeNull();
      const bounds = boundsOf(baseMesh(TUBE).positions);
      let nested = addDeformer(meshProject('t', TUBE), MESH, { kind: 'lattice', name: 'child', enabled: true, origin: [-1, -1, -1], axes: [[2, 0, 0], [0, 6, 0], [0, 0, 2]], divisions: [1, 1, 1], points: latticeRestPoints([-1, -1, -1], [[2, 0, 0], [0, 6, 0], [0, 0, 2]], [1, 1, 1]), parentId: null, join: null }).project;
      nested = addDeformer(nested, MESH, { kind: 'lattice', name: 'parent', enabled: true, origin: [-2, -2, -2], axes: [[4, 0, 0], [0, 8, 0], [0, 0, 4]], divisions: [2, 2, 2], points: latticeRestPoints([-2, -2, -2], [[4, 0, 0], [0, 8, 0], [0, 0, 4]], [2, 2, 2]), parentId: null, join: null }).project;
      nested = nestLattice(nested, 'f1', 'f2');
      expect(joinRefusal(nested, 'f1')).toContain('nested');
      expect(joinRefusal(nested, 'f2')).toContain('nested in it');
      expect(bounds.max[1]).toBeCloseTo(4, 12);
    });
  });

  describe('evaluateMesh', () => {
    it('applies the pair side by side, as the engine\'s joinLattices does', () => {
      let project = pair('C1');
      // the upper lattice's top swung along x, its middle less: a bend across the seam
      const b = lattice(project, 'f2');
      const moves: Array<readonly [string, number]> = [];
      for (let i = 0; i <= 3; i++) for (let k = 0; k <= 3; k++) for (const [j, dx] of [[2, 0.4], [3, 1.2]] as const) moves.push([`points.${3 * index(i, j, k)}`, b.points[3 * index(i, j, k)]! + dx]);
      project = setDeformerNumbers(project, 'f2', moves, 0);
      const ours = evaluateMesh(project, project.meshes[MESH]!).deformedAt(0).positions;
      const { a, b: lb } = enginePair(project);
      const join = joinLattices(a, lb, { faceA: 't1', faceB: 't0', continuity: 'C1' });
      const theirs = join.apply(baseMesh(TUBE).positions, new Float64Array(ours.length));
      let worst = 0;
      for (let q = 0; q < ours.length; q++) worst = Math.max(worst, Math.abs(ours[q]! - theirs[q]!));
      expect(worst).toBeLessThan(1e-12);
      // and the top of the tube moved along x (near the top layer's 1.2 there)
      const base = baseMesh(TUBE).positions;
      expect(Math.max(...Array.from({ length: ours.length / 3 }, (_, v) => ours[3 * v]! - base[3 * v]!))).toBeGreaterThan(0.8);
    });

    it('keeps C1 whichever lattice is edited: the face point the midpoint of its neighbours either side', () => {
      fc.assert(fc.property(fc.boolean(), fc.integer({ min: 0, max: 3 }), fc.integer({ min: 0, max: 3 }), fc.double({ min: -0.5, max: 0.5, noNaN: true }), fc.integer({ min: 1, max: 2 }),
        (editB, i, k, dx, layer) => {
          let project = pair('C1');
          // a's layer j = 3 - layer is its face (j = 3) or the one below it; b's j = layer - 1 its face (0) or the one above
          const [id, j] = editB ? ['f2', layer - 1] : ['f1', 4 - layer];
          const d = lattice(project, id);
          project = setDeformerNumbers(project, id, [[`points.${3 * index(i, j, k)}`, d.points[3 * index(i, j, k)]! + dx]], 0);
          const a = deformerAt(project, 'f1', 0) as LatticeDoc, b = deformerAt(project, 'f2', 0) as LatticeDoc;
          for (let c = 0; c < 3; c++) {
            const face = a.points[3 * index(i, 3, k) + c]!;
            expect(b.points[3 * index(i, 0, k) + c]).toBeCloseTo(face, 12);
            // equal rest steps either side (c = 1): P_b_in - P_f = P_f - P_a_in
            expect(b.points[3 * index(i, 1, k) + c]! - face).toBeCloseTo(face - a.points[3 * index(i, 2, k) + c]!, 12);
          }
        }), { seed: 20261217, numRuns: 40 });
    });

    it('C0 shares the face and leaves the layers beside it alone', () => {
      let project = pair('C0');
      const a = lattice(project, 'f1');
      project = setDeformerNumbers(project, 'f1', [[`points.${3 * index(1, 2, 1)}`, a.points[3 * index(1, 2, 1)]! + 0.3], [`points.${3 * index(1, 3, 1)}`, a.points[3 * index(1, 3, 1)]! + 0.2]], 0);
      const b = lattice(project, 'f2'), rest = latticeRestPoints(b.origin, b.axes, b.divisions);
      expect(b.points[3 * index(1, 0, 1)]).toBeCloseTo(a.points[3 * index(1, 3, 1)]! + 0.2, 12);
      expect(b.points[3 * index(1, 1, 1)]).toBe(rest[3 * index(1, 1, 1)]);
      // switching to C1 brings b's next layer into line: 2 f - a_in
      project = setJoinContinuity(project, 'f2', 'C1');
      const b1 = lattice(project, 'f2');
      expect(b1.points[3 * index(1, 1, 1)]).toBeCloseTo(2 * (a.points[3 * index(1, 3, 1)]! + 0.2) - (a.points[3 * index(1, 2, 1)]! + 0.3), 12);
    });

    it('reports a join whose faces no longer meet, and leaves both lattices out', () => {
      const project = pair('C1');
      const b = lattice(project, 'f2');
      const apart = { ...project, deformers: { ...project.deformers, f2: { ...b, origin: [b.origin[0], b.origin[1] + 0.5, b.origin[2]] as LatticeDoc['origin'] } } };
      const shape = evaluateMesh(apart, apart.meshes[MESH]!).deformedAt(0);
      expect(shape.problems.f1).toContain('faceB');
      expect(shape.problems.f2).toContain('joined to A');
    });
  });

  describe('stack commands', () => {
    it('moves the pair as one, never splits it, and unjoins the survivor of a removal', () => {
      let project = pair('C0');
      const bounds = boundsOf(baseMesh(TUBE).positions);
      project = addDeformer(project, MESH, { kind: 'bend', name: 'Bend', enabled: true, axis: 'y', yMin: 2, yMax: 4, y0: 2, rate: 0.3 }).project;
      expect(project.meshes[MESH]!.stack).toEqual(['f1', 'f2', 'f3']);
      project = moveDeformer(project, MESH, 'f3', 1);
      // not between the two: past them, the way it moved
      expect(project.meshes[MESH]!.stack).toEqual(['f3', 'f1', 'f2']);
      project = moveDeformer(project, MESH, 'f2', 1);
      expect(project.meshes[MESH]!.stack).toEqual(['f1', 'f2', 'f3']);
      expect(validateProject(project).ok).toBe(true);
      // divisions and fitting would break the shared face: not made while joined
      expect(setLatticeDivisions(project, 'f1', [2, 2, 2])).toBe(project);
      expect(fitLattice(project, 'f2', bounds)).toBe(project);
      expect(lattice(removeDeformer(project, 'f1'), 'f2').join).toBeNull();
      expect(lattice(unjoinLattice(project, 'f2'), 'f2').join).toBeNull();
    });

    it('saves and opens the join and the travel, and refuses a join to a lattice that is not before it', () => {
      const project = joinedProject();
      const opened = parseProject(serializeProject(project));
      expect(opened.ok && opened.project).toEqual(project);
      const wrong = { ...project, meshes: { [MESH]: { ...project.meshes[MESH]!, stack: ['f2', 'f1'] } } };
      const result = validateProject(wrong);
      expect(result.ok).toBe(false);
      if (!result.ok) expect(result.error).toContain('join');
      const travel = parseProject(serializeProject(travelProject()));
      expect(travel.ok && travel.project.meshes[MESH]!.travel).toEqual({ objectId: 'o1' });
    });
  });
});

describe('document/deform travel', () => {
  describe('evaluateMesh', () => {
    it('carries the mesh along the object\'s path through the lattice, as the engine\'s createLatticeTraversal does', () => {
      const project = travelProject();
      const model = evaluateMesh(project, project.meshes[MESH]!);
      expect(model.travelling).toBe(true);
      const carrier = evaluateObject(project.objects.o1!, project.paths.p1!, project.durationSec);
      const d = lattice(project, 'f1');
      const engineLattice = createLattice({ origin: d.origin, axes: [d.axes[0], d.axes[1], d.axes[2]], divisions: [...d.divisions] });
      engineLattice.controlPoints.set(d.points);
      const traversal = createLatticeTraversal(engineLattice, model.base.positions, carrier.motion.motion!);
      for (const timeSec of [0, 1.3, 2, 2.7, 4]) {
        const ours = model.deformedAt(timeSec).positions;
        const theirs = traversal.at(timeSec, new Float64Array(ours.length));
        let worst = 0;
        for (let q = 0; q < ours.length; q++) worst = Math.max(worst, Math.abs(ours[q]! - theirs[q]!));
        expect(worst).toBeLessThan(1e-9);
      }
      // in the lattice's pinch (mid-shot) the tube is lower than it is tall at rest (4); out of it at the end, 4 again
      const heightAt = (timeSec: number) => boundsOf(model.deformedAt(timeSec).positions);
      const mid = heightAt(2), end = heightAt(4);
      expect(mid.max[1] - mid.min[1]).toBeLessThan(3.6);
      expect(end.max[1] - end.min[1]).toBeCloseTo(4, 9);
      expect(end.min[0]).toBeGreaterThan(5);
    });

    it('stays put without a travel, and refuses an object that is not there', () => {
      const project = travelProject();
      const still = setMeshTravel(project, MESH, null);
      expect(evaluateMesh(still, still.meshes[MESH]!).travelling).toBe(false);
      expect(setMeshTravel(project, MESH, 'nobody')).toBe(project);
      const made = addTravelPath(meshProject('t', TUBE), MESH, boundsOf(baseMesh(TUBE).positions), { min: [-1, -1, -1], max: [1, 5, 1] }, [2, 0, 0]);
      // the lattice holds the tube's centre: the path leads out along its first edge, 1.5 of it
      expect(made.project.paths.p1!.keys.map((k) => k.position[0])).toEqual([0, 1.5, 3]);
    });
  });
});

describe('document/deform faceProject', () => {
  it('keys an expression a second: at rest at 0 and 4 s, the jaw lower at 1 s, the brows higher at 3 s', () => {
    const project = faceProject();
    expect(validateProject(project).ok).toBe(true);
    const model = evaluateMesh(project, project.meshes[MESH]!);
    const base = model.base.positions;
    const worstFrom = (timeSec: number) => {
      const p = model.deformedAt(timeSec).positions;
      let worst = 0;
      for (let q = 0; q < p.length; q++) worst = Math.max(worst, Math.abs(p[q]! - base[q]!));
      return worst;
    };
    expect(worstFrom(0)).toBeLessThan(1e-12);
    expect(worstFrom(4)).toBeLessThan(1e-12);
    expect(boundsOf(model.deformedAt(1).positions).min[1]).toBeLessThan(boundsOf(base).min[1] - 0.1);
    // the brows: the front of the upper face (z > 0.5, y > 1.4 at rest) rises on average
    const brow = (p: Float64Array) => {
      let sum = 0, count = 0;
      for (let v = 0; v < base.length / 3; v++) if (base[3 * v + 2]! > 0.5 && base[3 * v + 1]! > 1.4) { sum += p[3 * v + 1]!; count++; }
      return sum / count;
    };
    expect(brow(model.deformedAt(3).positions) - brow(base)).toBeGreaterThan(0.05);
    expect(Math.abs(brow(model.deformedAt(1).positions) - brow(base))).toBeLessThan(0.05);
  });
});
