import * as THREE from 'three';
import type { DeformerDoc } from '../../document/index';

/** Where a global deformer acts, as the preview draws it: two planes across its axis and the axis between them. */
export interface Region {
  readonly axisIndex: number;
  readonly planeCenters: readonly [THREE.Vector3, THREE.Vector3];
  readonly planeQuaternion: THREE.Quaternion;
  readonly planeSize: number;
  readonly axisEnds: readonly [THREE.Vector3, THREE.Vector3];
}

const AXES = { x: 0, y: 1, z: 2 } as const;
const NORMALS = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

/**
 * The region of a taper or twist (zMin, zMax) or a bend (yMin, yMax) along its axis, the
 * planes centred on the mesh's rest bounds and a little larger than them; null for the
 * deformers that have no region (warp, grid, polyline).
 */
export function regionOf(deformer: DeformerDoc, bounds: THREE.Box3): Region | null {
  if (deformer.kind !== 'taper' && deformer.kind !== 'twist' && deformer.kind !== 'bend') return null;
  const axisIndex = AXES[deformer.axis];
  const [lo, hi] = deformer.kind === 'bend' ? [deformer.yMin, deformer.yMax] : [deformer.zMin, deformer.zMax];
  const center = bounds.isEmpty() ? new THREE.Vector3() : bounds.getCenter(new THREE.Vector3());
  const size = bounds.isEmpty() ? new THREE.Vector3(1, 1, 1) : bounds.getSize(new THREE.Vector3());
  const across = [0, 1, 2].filter((a) => a !== axisIndex).map((a) => size.getComponent(a));
  const at = (value: number) => center.clone().setComponent(axisIndex, value);
  const extent = Math.max(size.getComponent(axisIndex), hi - lo) * 0.15;
  return {
    axisIndex,
    planeCenters: [at(lo), at(hi)],
    // PlaneGeometry faces +z: turned to face along the axis
    planeQuaternion: new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), NORMALS[axisIndex]!),
    planeSize: Math.max(0.5, 1.3 * Math.max(...across)),
    axisEnds: [at(Math.min(lo, center.getComponent(axisIndex) - size.getComponent(axisIndex) / 2) - extent),
      at(Math.max(hi, center.getComponent(axisIndex) + size.getComponent(axisIndex) / 2) + extent)],
  };
}
