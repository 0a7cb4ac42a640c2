/**
 * Hierarchical FFD (the chapter's "Hierarchical FFDs"): finer lattices embedded in coarser
 * ones. "As a coarser-level FFD is used to modify the object's vertices, it also modifies the
 * control points of any of its children FFDs ... A modification made at a finer level ...
 * will remain well defined even as the animator works at a coarser level."
 *
 * The definition here: a child's lattice and its control points live in its parent's rest
 * space (where the child was placed, inside the parent's rest box); the child deforms first,
 * and its parent then carries the result, so a node's map is
 *   H_node = F_node o H_child_n o ... o H_child_1      (children in order, as a stack)
 * and a chain root > child > grandchild is F_root o F_child o F_grandchild: the hierarchy is
 * exactly the composed maps. The parent moves the child's control points in the sense the
 * chapter draws: the child's lattice as the animator sees it is F_parent (and the ancestors
 * above) applied to the child's control points (displayedControlPoints), and the child's
 * deformed volume, mesh included, is carried the same way. The child's own edits are its
 * control points in the parent's rest space, which no parent edit touches: they stay well
 * defined, and follow the parent. (Where the parent's edit is affine this is also the
 * child's Bernstein sum over its displayed points, as an FFD of affinely moved control
 * points is the affine map of the FFD.) To edit a child where it is drawn, moveDisplayedPoint
 * finds the rest-space control point whose image is the target (Newton's method on the
 * ancestors' map, with their Jacobians).
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import type { Deformer } from '../deformer';
import { deformInto, ffdJacobian, prepareLattice, type PreparedLattice } from './ffd';
import { requireLattice, requireVec3, type Lattice } from './lattice';

export interface FfdHierarchyNode {
  lattice: Lattice;
  children?: FfdHierarchyNode[];
}

export interface FfdHierarchy extends Deformer {
  readonly root: FfdHierarchyNode;
  /** H_root of the positions (see the file's comment): the children first, deepest first, then each parent. */
  apply(positions: Float64Array, out: Float64Array): Float64Array;
  /** `lattice`'s control points carried by its ancestors (nearest first, the root last): the child drawn through its parent. */
  displayedControlPoints(lattice: Lattice, out?: Float64Array): Float64Array;
  /** Sets control point `index` of `lattice` so that its displayed place is `target`; refused ('target') where the ancestors' map cannot reach it. */
  moveDisplayedPoint(lattice: Lattice, index: number, target: ArrayLike<number>): void;
}

interface Flat { lattice: Lattice; depth: number; ancestors: Lattice[] }

/**
 * A hierarchy of lattices from `root` (each node { lattice, children }); a lattice may appear
 * once. The nodes are read when used, so children added to a node's array later count.
 */
export function createFfdHierarchy(root: FfdHierarchyNode): FfdHierarchy {
  const walk = (node: FfdHierarchyNode, field: string, ancestors: Lattice[], seen: Set<Lattice>, out: Flat[]): void => {
    if (!node || typeof node !== 'object') throw new InvalidInputError(field, 'must be a node { lattice, children }');
    requireLattice(node.lattice, `${field}.lattice`, false);
    if (seen.has(node.lattice)) throw new InvalidInputError(`${field}.lattice`, 'appears twice in the hierarchy');
    seen.add(node.lattice);
    out.push({ lattice: node.lattice, depth: ancestors.length, ancestors });
    if (node.children !== undefined && !Array.isArray(node.children)) throw new InvalidInputError(`${field}.children`, 'must be an array of nodes');
    (node.children ?? []).forEach((c, i) => walk(c, `${field}.children[${i}]`, [node.lattice, ...ancestors], seen, out));
  };
  const nodes = (): Flat[] => {
    const out: Flat[] = [];
    walk(root, 'root', [], new Set(), out);
    return out;
  };
  nodes();
  const scratch = new Map<Lattice, PreparedLattice>();
  const applyLattice = (lattice: Lattice, field: string, p: Float64Array, out: Float64Array) => {
    requireLattice(lattice, field);
    const prepared = prepareLattice(lattice, scratch.get(lattice));
    scratch.set(lattice, prepared);
    return deformInto(prepared, p, out);
  };
  const applyNode = (node: FfdHierarchyNode, field: string, p: Float64Array, out: Float64Array): void => {
    let from = p;
    (node.children ?? []).forEach((c, i) => { applyNode(c, `${field}.children[${i}]`, from, out); from = out; });
    applyLattice(node.lattice, `${field}.lattice`, from, out);
  };
  const find = (lattice: Lattice): Flat => {
    const found = nodes().find((n) => n.lattice === lattice);
    if (!found) throw new InvalidInputError('lattice', 'is not in this hierarchy');
    return found;
  };
  /** The ancestors' map (nearest first) of one point into out. */
  const carry = (ancestors: Lattice[], p: Float64Array, out: Float64Array): Float64Array => {
    out.set(p);
    ancestors.forEach((a, i) => applyLattice(a, `ancestors[${i}]`, out, out));
    return out;
  };
  return {
    root,
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      nodes();
      applyNode(root, 'root', positions, out);
      return out;
    },
    displayedControlPoints(lattice, out) {
      const { ancestors } = find(lattice);
      requireLattice(lattice);
      const o = out ?? new Float64Array(lattice.controlPoints.length);
      requireOut(o, lattice.controlPoints.length);
      return carry(ancestors, lattice.controlPoints, o);
    },
    moveDisplayedPoint(lattice, index, target) {
      const { ancestors } = find(lattice);
      requireLattice(lattice);
      const count = lattice.controlPoints.length / 3;
      if (!Number.isInteger(index) || index < 0 || index >= count) {
        throw new InvalidInputError('index', `must be a whole number in [0, ${count - 1}], got ${String(index)}`, 'out-of-range', { min: 0, max: count - 1, value: index });
      }
      const goal = requireVec3(target, 'target');
      const c = lattice.controlPoints.slice(3 * index, 3 * index + 3);
      const J = new Float64Array(9), Jk = new Float64Array(9), at = new Float64Array(3), trial = new Float64Array(3);
      const scale = Math.max(1, Math.abs(goal[0]!), Math.abs(goal[1]!), Math.abs(goal[2]!));
      const residual = (x: Float64Array): number[] => {
        carry(ancestors, x, at);
        return [goal[0]! - at[0]!, goal[1]! - at[1]!, goal[2]! - at[2]!];
      };
      const size = (r: number[]) => Math.max(Math.abs(r[0]!), Math.abs(r[1]!), Math.abs(r[2]!));
      let r = residual(c);
      for (let iteration = 0; iteration < 60; iteration++) {
        if (size(r) <= 1e-12 * scale) {
          lattice.controlPoints.set(c, 3 * index);
          return;
        }
        // the Jacobian of the chain by the chain rule, J = J_root ... J_parent, at the points the chain passes
        at.set(c);
        J.set([1, 0, 0, 0, 1, 0, 0, 0, 1]);
        for (const a of ancestors) {
          ffdJacobian(a, at, Jk);
          const product = new Float64Array(9);
          for (let col = 0; col < 3; col++) {
            for (let row = 0; row < 3; row++) product[3 * col + row] = Jk[row]! * J[3 * col]! + Jk[3 + row]! * J[3 * col + 1]! + Jk[6 + row]! * J[3 * col + 2]!;
          }
          J.set(product);
          applyLattice(a, 'ancestors', at, at);
        }
        const step = solve3(J, r);
        if (!step) break;
        // damped: halve the Newton step until the residual shrinks (a full step can overshoot where the map bends hard)
        let k = 1, accepted = false;
        for (let halving = 0; halving < 40 && !accepted; halving++, k /= 2) {
          for (let d = 0; d < 3; d++) trial[d] = c[d]! + k * step[d]!;
          const next = residual(trial);
          if (size(next) < size(r)) {
            c.set(trial);
            r = next;
            accepted = true;
          }
        }
        if (!accepted) break;
      }
      throw new InvalidInputError('target', 'cannot be reached: the parents\' deformation folds or does not converge there');
    },
  };
}

/** J x = r for a column-major 3x3 J by Cramer's rule; null where J is singular. */
function solve3(J: Float64Array, r: number[]): number[] | null {
  const [a, b, c, d, e, f, g, h, i] = J as unknown as number[];
  // columns (a, b, c), (d, e, f), (g, h, i)
  const det = a! * (e! * i! - h! * f!) - d! * (b! * i! - h! * c!) + g! * (b! * f! - e! * c!);
  if (!(Math.abs(det) > 1e-300)) return null;
  const col = (x: number[], k: number) => { const m = Array.from(J); m[3 * k] = x[0]!; m[3 * k + 1] = x[1]!; m[3 * k + 2] = x[2]!; return m; };
  const det3 = (m: number[]) => m[0]! * (m[4]! * m[8]! - m[7]! * m[5]!) - m[3]! * (m[1]! * m[8]! - m[7]! * m[2]!) + m[6]! * (m[1]! * m[5]! - m[4]! * m[2]!);
  return [det3(col(r, 0)) / det, det3(col(r, 1)) / det, det3(col(r, 2)) / det];
}
