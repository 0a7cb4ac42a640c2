import * as THREE from 'three';
import { restNormals, type EvaluatedMesh } from '../../document/index';
import { bindGpuLattice, ffdGpu, ffdMaterial, gpuLatticeOf, useGpu, type GpuBinding, type PlainLattice } from '../ffdGpu';
import { compareWithCpu, readBackFfd, type FfdGpuComparison } from '../ffdGpuCheck';
import type { PreviewScene } from '../scene';

/** The browser test's hook: the GPU deformation now, read back and compared with the engine's. */
type CheckHook = { inbetweenFfdGpuCheck?: () => FfdGpuComparison };

/**
 * The mesh layer's GPU path (issue 10): when the stack is one plain lattice and the setting
 * (auto: a big mesh) sends it to the GPU, the mesh's geometry holds the rest positions and
 * normals (written once per mesh), the lattice's (s, t, u) attribute (once per binding), and
 * each step sets only the control points' moves; the vertex shader deforms (see ffdGpu.ts).
 * `show` returns false when the CPU path should draw instead; `leave` hands the mesh back.
 */
export function gpuDeformer(scene: PreviewScene, mesh: THREE.Mesh, cpuMaterial: THREE.MeshStandardMaterial, onMode: () => void) {
  const { material, use } = ffdMaterial(cpuMaterial);
  const maxUniforms = scene.renderer.capabilities.maxVertexUniforms;
  const bounds = new THREE.Box3();
  let bound: { base: Float64Array; d: PlainLattice; binding: GpuBinding } | null = null;
  let restShown: Float64Array | null = null;
  let mode = ffdGpu.getState().mode;
  const stop = ffdGpu.subscribe(() => {
    if (ffdGpu.getState().mode === mode) return;
    mode = ffdGpu.getState().mode;
    onMode();
  });
  const point = new THREE.Vector3();

  return {
    /** The deformed mesh's bounds while the GPU draws it: the rest mesh's and the control points' (the sum stays in their hull). */
    bounds,
    show(evaluated: EvaluatedMesh, timeSec: number, index: Uint32Array): boolean {
      const d = gpuLatticeOf(evaluated, timeSec);
      const vertices = evaluated.vertexCount;
      if (!d || !useGpu(mode, vertices, d, maxUniforms)) {
        ffdGpu.report(d ? { gpu: false, vertices } : null);
        return false;
      }
      const geometry = mesh.geometry;
      const base = evaluated.base.positions;
      if (restShown !== base || geometry.index?.array !== index) {
        geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(base), 3));
        geometry.setAttribute('normal', new THREE.BufferAttribute(Float32Array.from(restNormals(evaluated)), 3));
        const color = geometry.getAttribute('color') as THREE.BufferAttribute | undefined;
        if (!color || color.array.length !== base.length) geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(base.length), 3));
        geometry.setIndex(new THREE.BufferAttribute(index, 1));
        restShown = base;
      }
      if (!bound || bound.base !== base || !sameFrame(bound.d, d)) {
        bound = { base, d, binding: bindGpuLattice(d, base) };
        geometry.setAttribute('ffdStu', bound.binding.stu);
      }
      bound.binding.setPoints(d.points);
      use(bound.binding);
      mesh.material = material;
      bounds.setFromArray(base);
      for (let i = 0; i < d.points.length; i += 3) bounds.expandByPoint(point.set(d.points[i]!, d.points[i + 1]!, d.points[i + 2]!));
      geometry.boundingBox = bounds.clone();
      geometry.boundingSphere = bounds.getBoundingSphere(geometry.boundingSphere ?? new THREE.Sphere());
      ffdGpu.report({ gpu: true, vertices });
      const binding = bound.binding;
      (globalThis as CheckHook).inbetweenFfdGpuCheck = () => compareWithCpu(readBackFfd(scene.renderer, geometry, binding), evaluated.deformedAt(timeSec), base);
      return true;
    },
    /** The CPU draws now: its material back (it writes the deformed positions over the rest ones). */
    leave() {
      mesh.material = cpuMaterial;
      delete (globalThis as CheckHook).inbetweenFfdGpuCheck;
      restShown = null;
    },
    dispose() {
      stop();
      material.dispose();
      ffdGpu.report(null);
    },
  };
}

/** Whether two lattices have the same frame and divisions (so the registration stays). */
function sameFrame(a: PlainLattice, b: PlainLattice): boolean {
  return a.divisions.every((x, i) => x === b.divisions[i]) && a.origin.every((x, i) => x === b.origin[i])
    && a.axes.every((axis, k) => axis.every((x, i) => x === b.axes[k]![i]));
}
