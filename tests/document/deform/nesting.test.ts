import { describe, expect, it } from 'vitest';
import {
  addDeformer, baseMesh, boundsOf, defaultDeformer, evaluateMesh, meshProject, moveDeformer, nestLattice, removeDeformer,
  setDeformerNumbers, validateProject, type Project,
} from '../../../src/document/index';
import { ancestorsOf, carryThrough, solveThrough } from '../../../src/preview/latticeChain';

const MESH = 'm1';
const TUBE = { kind: 'sample' as const, sample: 'tube' as const, detail: 1 };

/** Three lattices round the tube: f1, f2, f3 in that order. */
function threeLattices(): Project {
  const bounds = boundsOf(baseMesh(TUBE).positions);
  let project = meshProject('n', TUBE);
  for (const name of ['a', 'b', 'c']) project = addDeformer(project, MESH, { ...defaultDeformer('lattice', bounds), name } as ReturnType<typeof defaultDeformer>).project;
  return project;
}
const stack = (project: Project) => project.meshes[MESH]!.stack;
const parentOf = (project: Project, id: string) => {
  const d = project.deformers[id]!;
  return d.kind === 'lattice' ? d.parentId : undefined;
};

describe('document/deform nesting (hierarchical FFD)', () => {
  it('puts a child just before its parent, refuses loops, keeps the order on moves, and un-nests when the parent goes', () => {
    let project = threeLattices();
    // f3 nested in f1: f3 moves before f1
    project = nestLattice(project, 'f3', 'f1');
    expect(stack(project)).toEqual(['f3', 'f1', 'f2']);
    expect(parentOf(project, 'f3')).toBe('f1');
    expect(validateProject(project).ok).toBe(true);
    // f1 in f3 would be a loop: nothing changes
    expect(nestLattice(project, 'f1', 'f3')).toBe(project);
    // moving the child after its parent is not made
    expect(moveDeformer(project, MESH, 'f3', 2)).toBe(project);
    // f1 nested in f2: its child f3 comes along, still before f1
    project = nestLattice(project, 'f1', 'f2');
    expect(stack(project)).toEqual(['f3', 'f1', 'f2']);
    expect(validateProject(project).ok).toBe(true);
    project = removeDeformer(project, 'f1');
    expect(parentOf(project, 'f3')).toBeNull();
    expect(validateProject(project).ok).toBe(true);
  });

  it('refuses a file whose child comes after its parent', () => {
    const project = nestLattice(threeLattices(), 'f3', 'f1');
    const wrong = { ...project, meshes: { [MESH]: { ...project.meshes[MESH]!, stack: ['f1', 'f3', 'f2'] } } };
    const result = validateProject(wrong);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toContain('parentId');
  });

  it('is the composed maps: the mesh through child then parent, and the child drawn where its parent carries it', () => {
    let project = nestLattice(threeLattices(), 'f2', 'f1');
    project = removeDeformer(project, 'f3');
    // the parent's top layer lifted by 1, the child's point 0 moved by (0.1, 0, 0)
    const parent = project.deformers.f1!;
    if (parent.kind !== 'lattice') throw new Error('f1 is not a lattice');
    const lift: Array<readonly [string, number]> = [];
    for (let i = 0; i <= 3; i++) for (let k = 0; k <= 3; k++) lift.push([`points.${3 * ((i * 4 + 3) * 4 + k) + 1}`, parent.points[3 * ((i * 4 + 3) * 4 + k) + 1]! + 1]);
    project = setDeformerNumbers(project, 'f1', lift, 0);
    project = setDeformerNumbers(project, 'f2', [['points.0', (project.deformers.f2 as typeof parent).points[0]! + 0.1]], 0);
    const chain = ancestorsOf(project, project.deformers.f2!, 0);
    expect(chain).toHaveLength(1);
    // a child point dragged to a target where it is drawn lands there, through the parent
    const child = project.deformers.f2 as typeof parent;
    const start = child.points.slice(3 * 21, 3 * 21 + 3);
    const target = [start[0]! + 0.2, start[1]! + 0.3, start[2]! - 0.1];
    const solved = solveThrough(chain, start, target);
    const drawn = carryThrough(chain, solved);
    for (let c = 0; c < 3; c++) expect(drawn[c]!).toBeCloseTo(target[c]!, 9);
    // evaluated: the stack is child then parent
    expect(stack(project)).toEqual(['f2', 'f1']);
    expect(evaluateMesh(project, project.meshes[MESH]!).deformedAt(0).problems).toEqual({});
  });
});
