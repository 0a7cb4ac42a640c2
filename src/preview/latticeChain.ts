import { createFfd, ffdJacobian, type Lattice } from '../engine/index';
import type { DeformerDoc, Project } from '../document/index';
import { deformerAt, engineLattice } from '../document/index';

/** The lattices a nested lattice is drawn through, nearest first (its parent, then the parent's parent, ...), at `timeSec`. */
export function ancestorsOf(project: Project, d: DeformerDoc, timeSec: number): Lattice[] {
  const chain: Lattice[] = [];
  const seen = new Set<string>();
  for (let id = d.kind === 'lattice' ? d.parentId : null; id !== null && !seen.has(id);) {
    seen.add(id);
    const parent = deformerAt(project, id, timeSec);
    if (parent?.kind !== 'lattice') break;
    chain.push(engineLattice(parent));
    id = parent.parentId;
  }
  return chain;
}

/** `points` (3 numbers each) carried through `chain` in order: where a nested lattice's points are drawn. */
export function carryThrough(chain: readonly Lattice[], points: ArrayLike<number>): Float64Array {
  let current: Float64Array = Float64Array.from(points);
  for (const lattice of chain) current = createFfd(lattice, current).apply(new Float64Array(current.length));
  return current;
}

const J = new Float64Array(9), step = new Float64Array(9), PRODUCT = new Float64Array(9);

/**
 * The point x whose image through `chain` is `target`, from `start` (the chapter's "a
 * modification at a finer level remains well defined": the child's point lives in its
 * parent's rest space): Newton's method with the chain's Jacobian, the product of each
 * lattice's at the point it sees. Stops at 1e-10 of the lattice's size or after 8 steps.
 */
export function solveThrough(chain: readonly Lattice[], start: ArrayLike<number>, target: ArrayLike<number>): [number, number, number] {
  const x = [start[0]!, start[1]!, start[2]!];
  if (chain.length === 0) return [target[0]!, target[1]!, target[2]!];
  for (let iteration = 0; iteration < 8; iteration++) {
    // F(x) and J(x) through the chain, the nearest lattice first
    let p: Float64Array = Float64Array.of(x[0]!, x[1]!, x[2]!);
    J.set([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    for (const lattice of chain) {
      ffdJacobian(lattice, p, step);
      // J = step * J (column-major 3x3)
      const product = PRODUCT;
      for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) product[3 * c + r] = step[r]! * J[3 * c]! + step[3 + r]! * J[3 * c + 1]! + step[6 + r]! * J[3 * c + 2]!;
      J.set(product);
      p = createFfd(lattice, p).apply(new Float64Array(3));
    }
    const residual = [target[0]! - p[0]!, target[1]! - p[1]!, target[2]! - p[2]!];
    if (Math.hypot(...residual) < 1e-10) break;
    const dx = solve3(J, residual);
    if (!dx) break;
    for (let i = 0; i < 3; i++) x[i]! += dx[i]!;
  }
  return [x[0]!, x[1]!, x[2]!];
}

/** J d = r for a column-major 3x3 J, by Cramer's rule; null when J is singular. */
function solve3(m: Float64Array, r: readonly number[]): [number, number, number] | null {
  const a = m[0]!, b = m[3]!, c = m[6]!, d = m[1]!, e = m[4]!, f = m[7]!, g = m[2]!, h = m[5]!, i = m[8]!;
  const det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  if (!(Math.abs(det) > 1e-14)) return null;
  const [x, y, z] = r as [number, number, number];
  return [
    (x * (e * i - f * h) - b * (y * i - f * z) + c * (y * h - e * z)) / det,
    (a * (y * i - f * z) - x * (d * i - f * g) + c * (d * z - y * g)) / det,
    (a * (e * z - y * h) - b * (d * z - y * g) + x * (d * h - e * g)) / det,
  ];
}
