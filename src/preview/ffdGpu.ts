import * as THREE from 'three';
import type { DeformerDoc, EvaluatedMesh } from '../document/index';
import { createLattice, isInside, registerPoints, type Lattice } from '../engine/index';

/**
 * The free-form deformation on the GPU, for the preview (issue 10's performance goal): each
 * vertex's registered (s, t, u) in the lattice is a vertex attribute, computed once when the
 * lattice is bound (the engine's registration and its inside test, in doubles); the control
 * points' moves D = P_ijk - P_ijk rest are a uniform array, set each drag step; the vertex
 * shader does the engine's sum in its displacement form,
 *   P = p + sum_i B_i^l(s) sum_j B_j^m(t) sum_k B_k^n(u) D_ijk,
 * (the Bernstein weights by the same recurrence, sums over k, then j, then i), and vertices
 * outside the lattice keep their place. Normals: the Jacobian J = I + [dP/ds dP/dt dP/du] R
 * (R the registration rows, the derivatives from the derivative Bernstein weights, as the
 * engine's ffdJacobian), the rest normal carried by J's cofactor matrix (det J J^-T: the
 * normal's map, with the side a folded lattice turns it to). The CPU path makes its normals
 * from the deformed faces instead; the two agree to about a degree on a smooth mesh.
 */

const binomial = (d: number, i: number): number => (i === 0 || i === d ? 1 : binomial(d - 1, i - 1) + binomial(d - 1, i));
const glslFloat = (x: number) => (Number.isInteger(x) ? `${x}.0` : `${x}`);

/** GLSL lines for B_0..B_d of `x` (named {a}0..{a}d) and their derivatives (d{a}0..d{a}d), with no loops or arrays. */
function weightsGlsl(a: string, d: number, x: string): string {
  const lines = [`float ${a}T1 = ${x}, ${a}S1 = 1.0 - ${a}T1;`];
  for (let k = 2; k <= d; k++) lines.push(`float ${a}T${k} = ${a}T${k - 1} * ${a}T1, ${a}S${k} = ${a}S${k - 1} * ${a}S1;`);
  const term = (deg: number, i: number) => {
    const factors = [glslFloat(binomial(deg, i)), deg - i > 0 ? `${a}S${deg - i}` : '', i > 0 ? `${a}T${i}` : ''].filter((f) => f && f !== '1.0');
    return factors.length ? factors.join(' * ') : '1.0';
  };
  for (let i = 0; i <= d; i++) lines.push(`float ${a}${i} = ${term(d, i)};`);
  // d/dx B_i^d = d (B_(i-1)^(d-1) - B_i^(d-1))
  for (let i = 0; i <= d; i++) {
    const left = i > 0 ? `(${term(d - 1, i - 1)})` : '0.0', right = i < d ? `(${term(d - 1, i)})` : '0.0';
    lines.push(`float d${a}${i} = ${glslFloat(d)} * (${left} - ${right});`);
  }
  return lines.map((line) => `  ${line}`).join('\n');
}

/**
 * The GLSL for degrees l, m, n: ffdDeform(stu, move, normal) and its uniforms ffdD, ffdR, the
 * sums written out (constant indices, no arrays of weights: SwiftShader, Chromium's software
 * GL here, runs loops over arrays some five times slower).
 */
export function ffdGlsl(l: number, m: number, n: number): string {
  const body: string[] = [];
  for (let i = 0; i <= l; i++) {
    body.push('  xi = vec3(0.0); xit = vec3(0.0); xiu = vec3(0.0);');
    for (let j = 0; j <= m; j++) {
      const p = (i * (m + 1) + j) * (n + 1);
      const ks = Array.from({ length: n + 1 }, (_, k) => k);
      body.push(`  xj = ${ks.map((k) => `u${k} * ffdD[${p + k}]`).join(' + ')};`);
      body.push(`  xju = ${ks.map((k) => `du${k} * ffdD[${p + k}]`).join(' + ')};`);
      body.push(`  xi += t${j} * xj; xit += dt${j} * xj; xiu += t${j} * xju;`);
    }
    body.push(`  move += s${i} * xi; ds += ds${i} * xi; dt += s${i} * xit; du += s${i} * xiu;`);
  }
  return `
uniform vec3 ffdD[${(l + 1) * (m + 1) * (n + 1)}];
uniform mat3 ffdR;
// s < -0.5 marks a vertex outside the lattice: it keeps its place and its normal
void ffdDeform(vec3 stu, out vec3 move, inout vec3 normal) {
  move = vec3(0.0);
  if (stu.x < -0.5) return;
${weightsGlsl('s', l, 'stu.x')}
${weightsGlsl('t', m, 'stu.y')}
${weightsGlsl('u', n, 'stu.z')}
  vec3 ds = vec3(0.0), dt = vec3(0.0), du = vec3(0.0), xi, xit, xiu, xj, xju;
${body.join('\n')}
  mat3 J = mat3(1.0) + mat3(ds, dt, du) * ffdR;
  normal = mat3(cross(J[1], J[2]), cross(J[2], J[0]), cross(J[0], J[1])) * normal;
}
`;
}

// ---- which path: a setting the preview's toggle changes, and what the mesh layer did with it ----

/** auto: the GPU for meshes of GPU_AUTO_VERTICES or more; gpu, cpu: always that path (where the GPU can take the stack). */
export type FfdGpuMode = 'auto' | 'gpu' | 'cpu';
export const GPU_AUTO_VERTICES = 100_000;
/** What the preview draws: null while no mesh's stack is one plain lattice (the GPU path cannot take it). */
export interface FfdGpuState { readonly mode: FfdGpuMode; readonly active: { readonly gpu: boolean; readonly vertices: number } | null }

let state: FfdGpuState = { mode: 'auto', active: null };
const listeners = new Set<() => void>();
const setState = (next: FfdGpuState) => {
  if (next.mode === state.mode && next.active?.gpu === state.active?.gpu && next.active?.vertices === state.active?.vertices) return;
  state = next;
  for (const listener of listeners) listener();
};
export const ffdGpu = {
  getState: (): FfdGpuState => state,
  subscribe(listener: () => void): () => void {
    listeners.add(listener);
    return () => listeners.delete(listener);
  },
  setMode: (mode: FfdGpuMode) => setState({ ...state, mode }),
  /** The mesh layer says which path it drew with. */
  report: (active: FfdGpuState['active']) => setState({ ...state, active }),
};

export type PlainLattice = Extract<DeformerDoc, { kind: 'lattice' }>;

/**
 * The stack's only enabled deformer when it is a lattice nested in none at time t (what the
 * GPU path takes), else null; never for a travelling mesh (it is not at its rest place).
 */
export function gpuLatticeOf(mesh: EvaluatedMesh, timeSec: number): PlainLattice | null {
  if (mesh.travelling) return null;
  const on = mesh.deformersAt(timeSec).filter((d) => d.enabled);
  const d = on[0];
  return on.length === 1 && d?.kind === 'lattice' && d.parentId === null ? d : null;
}

/** Whether a mesh of `vertices` with lattice `d` goes to the GPU under `mode`, given the renderer's uniform room. */
export function useGpu(mode: FfdGpuMode, vertices: number, d: PlainLattice, maxVertexUniforms: number): boolean {
  const [l, m, n] = d.divisions;
  // the material's own uniforms take some 30 vectors; a vec3 array takes a vector an element
  const fits = (l + 1) * (m + 1) * (n + 1) + 64 <= maxVertexUniforms;
  return fits && (mode === 'gpu' || (mode === 'auto' && vertices >= GPU_AUTO_VERTICES));
}

// ---- the material and the attribute ----

/** (s, t, u) of every vertex of `positions` (clamped into [0, 1]), or (-1, -1, -1) outside: the attribute ffdStu. */
export function registeredStu(lattice: Lattice, positions: Float64Array): Float32Array {
  const stu = registerPoints(lattice, positions);
  const out = new Float32Array(stu.length);
  for (let o = 0; o < stu.length; o += 3) {
    const s = stu[o]!, t = stu[o + 1]!, u = stu[o + 2]!;
    if (isInside(s, t, u)) {
      out[o] = Math.min(1, Math.max(0, s)); out[o + 1] = Math.min(1, Math.max(0, t)); out[o + 2] = Math.min(1, Math.max(0, u));
    } else {
      out[o] = -1; out[o + 1] = -1; out[o + 2] = -1;
    }
  }
  return out;
}

/** The uniforms of one bound lattice: D (control - rest, float) and R (the registration rows, as a mat3 of d(s, t, u)/dP). */
export interface FfdUniforms { readonly ffdD: { value: Float32Array }; readonly ffdR: { value: THREE.Matrix3 } }

/**
 * A lattice bound for the GPU: its engine lattice (for the rest points and registration), the
 * ffdStu attribute of the mesh, and the uniforms. `setPoints` writes D from the document's points.
 */
export interface GpuBinding {
  readonly lattice: Lattice;
  readonly stu: THREE.BufferAttribute;
  readonly uniforms: FfdUniforms;
  readonly divisions: readonly [number, number, number];
  setPoints(points: readonly number[]): void;
}

export function bindGpuLattice(d: PlainLattice, positions: Float64Array): GpuBinding {
  const lattice = createLattice({ origin: d.origin, axes: [d.axes[0], d.axes[1], d.axes[2]], divisions: [...d.divisions] });
  const [S, T, U] = lattice.axes;
  // rows of d(s, t, u)/dP: the inverse of the matrix of columns S, T, U (what the engine's registration rows are)
  const R = new THREE.Matrix3().set(S[0]!, T[0]!, U[0]!, S[1]!, T[1]!, U[1]!, S[2]!, T[2]!, U[2]!).invert();
  const rest = lattice.restPoints;
  const uniforms: FfdUniforms = { ffdD: { value: new Float32Array(rest.length) }, ffdR: { value: R } };
  return {
    lattice, uniforms, divisions: d.divisions,
    stu: new THREE.BufferAttribute(registeredStu(lattice, positions), 3),
    setPoints(points) {
      const D = uniforms.ffdD.value;
      for (let k = 0; k < D.length; k++) D[k] = points[k]! - rest[k]!;
    },
  };
}

/**
 * A MeshStandardMaterial like `like` that deforms on the GPU by the binding set with `use`.
 * Its uniforms are its own (a binding's arrays are put in them); a lattice of other divisions
 * compiles its own program (the cache key names the degrees), once.
 */
export function ffdMaterial(like: THREE.MeshStandardMaterial): { material: THREE.MeshStandardMaterial; use(binding: GpuBinding): void } {
  const material = like.clone();
  const uniforms: FfdUniforms = { ffdD: { value: new Float32Array(3) }, ffdR: { value: new THREE.Matrix3() } };
  let degrees = '';
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    const [l, m, n] = degrees.split('x').map(Number) as [number, number, number];
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>\nattribute vec3 ffdStu;\n${ffdGlsl(l, m, n)}`)
      .replace('#include <beginnormal_vertex>', '#include <beginnormal_vertex>\n\tvec3 ffdMove;\n\tffdDeform(ffdStu, ffdMove, objectNormal);')
      .replace('#include <begin_vertex>', '#include <begin_vertex>\n\ttransformed += ffdMove;');
  };
  material.customProgramCacheKey = () => `ffd-gpu-${degrees}`;
  return {
    material,
    use(binding) {
      uniforms.ffdD.value = binding.uniforms.ffdD.value;
      uniforms.ffdR.value.copy(binding.uniforms.ffdR.value);
      const next = binding.divisions.join('x');
      if (next === degrees) return;
      degrees = next;
      material.needsUpdate = true;
    },
  };
}
