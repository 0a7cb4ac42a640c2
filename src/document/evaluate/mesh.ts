import {
  createGlobalDeformation, InvalidInputError, vertexNormals,
  type Deformer, type GlobalDeformation, type GlobalDeformer, type TriangleMesh,
} from '../../engine/index';
import { sampleMesh } from '../meshes/samples';
import type { Bounds, DeformAxis, DeformerDoc, GlobalDeformerDoc, MeshDoc, MeshSource, Project } from '../schema/index';
import { withJoinsKept, withTracks } from './deformerAt';
import { engineDeformer, latticeOnRest, permute, warpOf } from './localDeformers';
import { isJoined, joinedDeformer, type LatticeDoc } from './joined';
import { memoize } from './memo';
import { evaluateObject } from './object';
import { tracksOfRecord } from './track';

/**
 * The mesh as its stack leaves it at one time. Its arrays belong to the mesh's vertices, not
 * to this result: the next deformedAt of the same mesh (after an edit too) writes into them.
 */
export interface DeformedMesh {
  readonly timeSec: number;
  readonly positions: Float64Array;
  readonly normals: Float64Array;
  readonly indices: Uint32Array;
  /** Deformers left out at this time, and why (a value animated out of range, a warp seed past the mesh). */
  readonly problems: Readonly<Record<string, string>>;
}

export interface EvaluatedMesh {
  readonly mesh: MeshDoc;
  /** The vertices before any deformer. */
  readonly base: TriangleMesh;
  readonly vertexCount: number;
  readonly bounds: Bounds;
  /** Whether any deformer of the stack has a track, or the mesh travels (so the shape changes with time). */
  readonly animated: boolean;
  /** Whether the mesh travels along an object's path through its lattices (mesh.travel, with a path that moves). */
  readonly travelling: boolean;
  /** The stack's deformers as they are at `timeSec` (their tracks applied); the same array again for the same time, so not to be changed. */
  deformersAt(timeSec: number): readonly DeformerDoc[];
  deformedAt(timeSec: number): DeformedMesh;
}

/** The source's vertices; a sample is built once per source record (the tube at detail 6 is 55 730 vertices). */
export const baseMesh = memoize((source: MeshSource): TriangleMesh => (source.kind === 'sample'
  ? sampleMesh(source.sample, source.detail)
  : { positions: Float64Array.from(source.positions), indices: Uint32Array.from(source.indices) }));

export function boundsOf(positions: Float64Array): Bounds {
  const min: [number, number, number] = [Infinity, Infinity, Infinity], max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let a = 0; a < 3; a++) {
      const v = positions[i + a]!;
      if (v < min[a]!) min[a] = v;
      if (v > max[a]!) max[a] = v;
    }
  }
  return { min, max };
}

/** The engine's form of a global deformer (radians; Barr's names). */
function globalStep(d: GlobalDeformerDoc): GlobalDeformation {
  switch (d.kind) {
    case 'taper': return { kind: 'taper', zMin: d.zMin, zMax: d.zMax, scaleMin: d.scaleMin, scaleMax: d.scaleMax };
    case 'twist': return { kind: 'twist', zMin: d.zMin, zMax: d.zMax, angleMin: (d.angleMinDeg * Math.PI) / 180, angleMax: (d.angleMaxDeg * Math.PI) / 180 };
    case 'bend': return { kind: 'bend', yMin: d.yMin, yMax: d.yMax, y0: d.y0, rate: d.rate };
  }
}

/**
 * Which mesh coordinate each of Barr's takes (Barr[i] = mesh[P[i]]): taper and twist run
 * along his z, the bend along his y; the axis the animator picked plays that part, the
 * others follow cyclically (a rotation of the frame, so normals keep their side).
 */
const PERMUTATIONS: Record<'taper' | 'bend', Record<DeformAxis, readonly [number, number, number]>> = {
  taper: { z: [0, 1, 2], y: [2, 0, 1], x: [1, 2, 0] },
  bend: { y: [0, 1, 2], z: [1, 2, 0], x: [2, 0, 1] },
};

/** How many vertices of the mesh, as they reach lattice `d`, lie outside it (for a first-in-stack lattice; null otherwise). */
export function verticesOutsideLattice(mesh: EvaluatedMesh, d: Extract<DeformerDoc, { kind: 'lattice' }>): number | null {
  // a joined lattice shares its mesh with its partner: what lies outside one may lie in the other
  const stack = mesh.deformersAt(0);
  if (mesh.travelling || d.join || stack.some((x) => isJoined(x) && x.join.partnerId === d.id)) return null;
  if (stack.find((x) => x.enabled)?.id !== d.id) return null;
  try {
    return latticeOnRest(mesh.base, d.origin, d.axes, d.divisions).outside;
  } catch (error) {
    if (error instanceof InvalidInputError) return null;
    throw error;
  }
}

/** The working buffers of a mesh's evaluations (see deformedAt), once per mesh. */
const buffersOf = memoize((base: TriangleMesh) => {
  const n = base.positions.length;
  return { p: new Float64Array(n), q: new Float64Array(n), np: new Float64Array(n), nq: new Float64Array(n), owner: null as DeformedMesh | null };
});

/** The rest mesh's bounds, once per mesh. */
const restBoundsOf = memoize((base: TriangleMesh): Bounds => boundsOf(base.positions));

/** Normals of the undeformed mesh, once per mesh. */
const restNormalsOf = memoize((base: TriangleMesh): Float64Array => vertexNormals(base));

/** One step of the stack, ready to run: the engine's deformer, and how it carries normals. */
type Step =
  | { readonly kind: 'global'; readonly deformer: GlobalDeformer; readonly permutation: readonly [number, number, number] | null }
  | { readonly kind: 'local'; readonly deformer: Deformer };

function stepOf(d: DeformerDoc, base: TriangleMesh): Step {
  if (d.kind === 'taper' || d.kind === 'twist' || d.kind === 'bend') {
    const p = PERMUTATIONS[d.kind === 'bend' ? 'bend' : 'taper'][d.axis];
    return { kind: 'global', deformer: createGlobalDeformation([globalStep(d)]), permutation: p[0] === 0 && p[1] === 1 ? null : p };
  }
  return { kind: 'local', deformer: engineDeformer(d, base) };
}

/** The positions of a travelling mesh before its stack, once per mesh. */
const placedOf = memoize((base: TriangleMesh) => new Float64Array(base.positions.length));
const P_T = new Float64Array(3), P_0 = new Float64Array(3);

const evaluateMeshRecord = memoize((mesh: MeshDoc, deformers: Project['deformers'], tracks: Project['tracks'],
  objects: Project['objects'], paths: Project['paths'], durationSec: number): EvaluatedMesh => {
  const base = baseMesh(mesh.source);
  const stack = mesh.stack.map((id) => deformers[id]).filter((d): d is DeformerDoc => d !== undefined);
  const trackMaps = stack.map((d) => tracksOfRecord(tracks, 'deformers', d.id));
  const animated = trackMaps.some((m) => m.size > 0);
  const n = base.positions.length;
  // two buffers each for positions and normals: a step writes into the other pair, which becomes
  // the current one only when the step succeeded (a refusal halfway leaves the shape as it was);
  // kept per mesh across edits, so a drag does not allocate four arrays of the mesh a step
  const buffers = buffersOf(base);
  let { p, q, np, nq } = buffers;
  let last: DeformedMesh | null = null;

  // the last time's answer kept: the panels and the preview ask it of one time several times a frame
  let at: { timeSec: number; deformers: readonly DeformerDoc[] } | null = null;
  const deformersAt = (timeSec: number): readonly DeformerDoc[] => {
    if (at?.timeSec !== timeSec) at = { timeSec, deformers: withJoinsKept(stack.map((d, i) => withTracks(d, trackMaps[i]!, timeSec))) };
    return at.deformers;
  };
  // the object the mesh travels with, if any: carried rigidly, p + P(t) - P(0), before its stack
  const rider = mesh.travel ? objects[mesh.travel.objectId] : undefined;
  const carrier = rider ? evaluateObject(rider, rider.pathId ? paths[rider.pathId] ?? null : null, durationSec) : null;
  const travelling = carrier !== null && carrier.motion.motion !== null;
  const placed = travelling ? placedOf(base) : null;

  /** Runs a global step from (p, np) into (q, nq); false when its normals are undefined somewhere (a singular Jacobian). */
  const runGlobal = (step: Extract<Step, { kind: 'global' }>): boolean => {
    const perm = step.permutation;
    if (perm) { permute(p, perm, q, false); permute(np, perm, nq, false); }
    const from = perm ? q : p, fromNormals = perm ? nq : np;
    let normalsOk = true;
    try {
      step.deformer.applyWithNormals(from, fromNormals, q, nq);
    } catch (error) {
      if (!(error instanceof InvalidInputError)) throw error;
      step.deformer.apply(from, q);
      normalsOk = false;
    }
    if (perm) { permute(q, perm, q, true); permute(nq, perm, nq, true); }
    return normalsOk;
  };

  /** The stack run at t (already resolved for animation) into the buffers: what deformedAt gives. */
  const computeAt = (t: number): DeformedMesh => {
    // until a deformer has moved them, the positions are the rest mesh's (a lattice first in the stack keeps its registration)
    let input: Float64Array = base.positions;
    if (placed && carrier) {
      const at = carrier.positionAt(t, P_T)!, start = carrier.positionAt(0, P_0)!;
      for (let i = 0; i < n; i += 3) for (let c = 0; c < 3; c++) placed[i + c] = base.positions[i + c]! + at[c]! - start[c]!;
      input = placed;
    }
    p.set(input);
    np.set(restNormalsOf(base));
    // normals by J^-T through the global deformers; a local deformer (warp, grid, polyline) moves
    // vertices with no Jacobian of its own, so the normals are made again from the faces after it
    let normalsValid = true;
    const problems: Record<string, string> = {};
    const now = deformersAt(t);
    for (const d of now) {
      if (!d.enabled) continue;
      // joined lattices act side by side, as one step where the first of the two stands
      const partner = isJoined(d) ? now.find((x) => x.id === d.join.partnerId) : undefined;
      if (partner?.enabled) continue;
      const joined = d.kind === 'lattice' ? now.find((x): x is LatticeDoc & { join: NonNullable<LatticeDoc['join']> } => isJoined(x) && x.enabled && x.join.partnerId === d.id) : undefined;
      try {
        const step: Step = joined ? { kind: 'local', deformer: joinedDeformer(d as LatticeDoc, joined, base) } : stepOf(d, base);
        if (step.kind === 'global') {
          if (!normalsValid) np.set(vertexNormals({ positions: p, indices: base.indices }));
          normalsValid = runGlobal(step);
        } else {
          step.deformer.apply(input, q);
          nq.set(np);
          normalsValid = false;
        }
        for (let i = 0; i < n; i++) if (!Number.isFinite(q[i]!)) throw new InvalidInputError(d.kind, 'would move a vertex to infinity');
        [p, q, np, nq] = [q, p, nq, np];
        input = p;
      } catch (error) {
        if (!(error instanceof InvalidInputError)) throw error;
        problems[d.id] = error.message;
        if (joined) problems[joined.id] = `is joined to ${d.name}, which ${error.message}`;
      }
    }
    if (!normalsValid) np.set(vertexNormals({ positions: p, indices: base.indices }));
    last = { timeSec: t, positions: p, normals: np, indices: base.indices, problems };
    Object.assign(buffers, { p, q, np, nq, owner: last });
    return last;
  };

  // ---- GPU preview (issue 10) ------------------------------------------------------------------
  // A stack whose only enabled deformer is a lattice is deformed when its positions or normals are
  // first read, not when deformedAt is called: the preview can draw it on the GPU (rest positions
  // and the lattice's points as uniforms) while the panels, which read only `problems`, cost
  // nothing a drag step. Any other stack is run at once, as before.
  let pending: DeformedMesh | null = null;
  const deformedAt = (timeSec: number): DeformedMesh => {
    const t = animated || travelling ? timeSec : 0;
    // the buffers are the mesh's: another evaluation (an edit since undone) may have written them since
    if (last && last.timeSec === t && (buffers.owner === last || last === pending)) return last;
    // a travelling mesh is not at its rest place: the GPU path (rest positions) does not draw it
    const problems = travelling ? null : singleLatticeProblems(deformersAt(t), base);
    if (!problems) return computeAt(t);
    let shape: DeformedMesh | null = null;
    const made = () => (shape && buffers.owner === shape ? shape : (shape = computeAt(t)));
    last = pending = {
      timeSec: t, indices: base.indices, problems,
      get positions() { return made().positions; },
      get normals() { return made().normals; },
    };
    return last;
  };
  // ---- end GPU preview -------------------------------------------------------------------------

  return { mesh, base, vertexCount: n / 3, bounds: restBoundsOf(base), animated: animated || travelling, travelling, deformersAt, deformedAt };
});

// ---- GPU preview (issue 10) --------------------------------------------------------------------
/**
 * The problems of a stack whose only enabled deformer is a lattice, found without moving a
 * vertex (binding it to the rest mesh, memoized; finite points of the right count); null for
 * any other stack, or points so large the sum could overflow (then the stack runs as usual).
 */
function singleLatticeProblems(deformers: readonly DeformerDoc[], base: TriangleMesh): Record<string, string> | null {
  const on = deformers.filter((d) => d.enabled);
  const d = on[0];
  if (on.length !== 1 || d?.kind !== 'lattice' || !d.points.every((x) => Math.abs(x) < 1e150)) return null;
  try {
    const bound = latticeOnRest(base, d.origin, d.axes, d.divisions);
    return bound.lattice.restPoints.length === d.points.length ? {} : null;
  } catch (error) {
    if (error instanceof InvalidInputError) return { [d.id]: error.message };
    throw error;
  }
}

/** The mesh's normals before its stack (what the GPU preview turns by the lattice's Jacobian), once per mesh. */
export function restNormals(mesh: EvaluatedMesh): Float64Array {
  return restNormalsOf(mesh.base);
}
// ---- end GPU preview ---------------------------------------------------------------------------

/**
 * S(i) of a warp at every vertex of the mesh (0 where it does not reach), for drawing its
 * fall-off; null when a seed is not a vertex of this mesh.
 */
export function warpWeights(mesh: EvaluatedMesh, warp: Extract<DeformerDoc, { kind: 'warp' }>): Float64Array | null {
  if (warp.seeds.some((s) => s >= mesh.vertexCount)) return null;
  try {
    return warpOf(mesh.base, warp.seeds, warp.edges, warp.power).weights;
  } catch (error) {
    if (error instanceof InvalidInputError) return null;
    throw error;
  }
}

/** Mesh `mesh` of `project` evaluated (memoized on the records it reads). */
export function evaluateMesh(project: Project, mesh: MeshDoc): EvaluatedMesh {
  return evaluateMeshRecord(mesh, project.deformers, project.tracks, project.objects, project.paths, project.durationSec);
}
