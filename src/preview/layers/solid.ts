import * as THREE from 'three';
import {
  firstSolid, onSolidCorrespondence, solidAt, solidPositionsAt, solidResultIfMade, solidTiming, type EvaluatedProject, type SolidTiming, type Project, type SessionState, type SolidCorrespondence,
} from '../../document/index';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS } from '../scene';

/** View settings of the shape workspace: the originals beside the in-between, and the correspondence drawn on it. */
export const SOLID_SIDE_VIEW = 'solid.sideBySide';
export const SOLID_CORRESPONDENCE_VIEW = 'solid.correspondence';
/** How far apart the originals stand from the in-between (world units: the samples are about 2 across). */
const GAP = 3.2;
/** The most rays drawn (every k-th vertex's ray), so the radial view stays a picture and not a blot. */
const MAX_RAYS = 600;

type Hooks = { inbetweenSolidShown?: () => { vertices: number; triangles: number; newVertices: number; sum: number; t: number; keys: number; originals: number } | null };

/** A new geometry of the mesh, the mesh's old one disposed (a new vertex count needs new buffers). */
const geometryOf = (positions: Float64Array, indices: Uint32Array, mesh: THREE.Mesh | THREE.Points): THREE.BufferGeometry => {
  mesh.geometry.dispose();
  const into = new THREE.BufferGeometry();
  mesh.geometry = into;
  into.setAttribute('position', new THREE.BufferAttribute(new Float32Array(positions), 3));
  into.setIndex(new THREE.BufferAttribute(indices, 1));
  into.computeVertexNormals();
  into.computeBoundingBox();
  return into;
};

/**
 * The shape family in 3D: the in-between of the first solid at the playhead (its method's
 * correspondence, once the panel's worker has made it, interpolated to t, the weights' targets added), and beside it the two
 * originals as they were loaded; on demand the correspondence over the in-between: rays from
 * the kernel point (radial), the slices' rings and the axis (axial), the merged edges on a
 * sphere view above it (sphere merge), and the vertices new to the first shape highlighted
 * (sphere merge, sheets).
 */
export function solidLayer({ scene }: LayerContext): PreviewLayer {
  const material = new THREE.MeshStandardMaterial({ color: 0xc9b28f, roughness: 0.55, metalness: 0.05, side: THREE.DoubleSide, flatShading: false });
  const ghost = new THREE.MeshStandardMaterial({ color: 0x8fa6c9, roughness: 0.7, metalness: 0, side: THREE.DoubleSide });
  const wire = new THREE.MeshBasicMaterial({ color: 0x303848, wireframe: true, transparent: true, opacity: 0.35 });
  const holder = new THREE.Group();
  holder.name = 'solid';
  const inbetween = new THREE.Mesh(new THREE.BufferGeometry(), material);
  const inbetweenWire = new THREE.Mesh(inbetween.geometry, wire);
  // the keys between which t is now, drawn warmer than the other originals
  const near = new THREE.MeshStandardMaterial({ color: 0xd9a066, roughness: 0.7, metalness: 0, side: THREE.DoubleSide });
  const originals: THREE.Mesh[] = [];
  /** Where the originals stand: two on either side; three or more in a row under the in-between, in key order. */
  let rowY = 0;
  const newPoints = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: PREVIEW_COLORS.selected, size: 2.5, sizeAttenuation: false }));
  const guides = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x2f7fd0, transparent: true, opacity: 0.7, depthTest: false }));
  const sphereView = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({ color: 0x2f7fd0, wireframe: true, transparent: true, opacity: 0.5 }));
  // each original's center (a cross) or axis (its polyline, the orientation from its start), drawn over it
  const marks = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xe05050, depthTest: false, transparent: true }));
  marks.renderOrder = 2;
  holder.add(inbetween, inbetweenWire, newPoints, guides, sphereView, marks);
  scene.scene.add(holder);

  let project: Project | null = null;
  let shown: SolidCorrespondence | null = null;
  let positions = new Float64Array(0);
  let timeSec = 0;
  let sideBySide = true;
  let correspondence = false;
  let sphereTop = 0;
  let timing: SolidTiming | null = null;

  /** An original a key shape: as many meshes as keys, the ones there already reused. */
  const layOriginals = (c: SolidCorrespondence) => {
    while (originals.length < c.originals.length) { const m = new THREE.Mesh(new THREE.BufferGeometry(), ghost); originals.push(m); holder.add(m); }
    while (originals.length > c.originals.length) { const m = originals.pop()!; holder.remove(m); m.geometry.dispose(); }
    const n = originals.length, box = inbetween.geometry.boundingBox!;
    rowY = n > 2 ? box.min.y - (box.max.y - box.min.y) - 0.8 : 0;
    c.originals.forEach((o, k) => {
      geometryOf(o.mesh.positions, o.mesh.indices, originals[k]!);
      originals[k]!.position.set(n > 2 ? (k - (n - 1) / 2) * GAP : k === 0 ? -GAP : GAP, rowY, 0);
    });
  };

  /** The centers (radial, sphere) or axes (axial) on the originals where they stand. */
  const drawMarks = (c: SolidCorrespondence) => {
    const lines: number[] = [], r = 0.3;
    originals.forEach((o, k) => {
      const at = o.position;
      const center = c.method === 'axial' ? null : c.centers[k];
      if (center) for (let d = 0; d < 3; d++) {
        const e = [0, 0, 0]; e[d] = r;
        lines.push(center[0]! + at.x - e[0]!, center[1]! + at.y - e[1]!, center[2]! + at.z - e[2]!, center[0]! + at.x + e[0]!, center[1]! + at.y + e[1]!, center[2]! + at.z + e[2]!);
      }
      const axis = c.method === 'axial' ? c.axes[k] : null;
      for (let i = 0; axis && i + 1 < axis.length; i++) lines.push(axis[i]![0] + at.x, axis[i]![1] + at.y, axis[i]![2] + at.z, axis[i + 1]![0] + at.x, axis[i + 1]![1] + at.y, axis[i + 1]![2] + at.z);
      const o3 = c.orientations[k];
      if (axis && o3) {
        const len = Math.hypot(...o3) || 1, s0 = axis[0]!;
        lines.push(s0[0] + at.x, s0[1] + at.y, s0[2] + at.z, s0[0] + at.x + (0.5 * o3[0]) / len, s0[1] + at.y + (0.5 * o3[1]) / len, s0[2] + at.z + (0.5 * o3[2]) / len);
      }
    });
    marks.geometry.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
    marks.geometry.computeBoundingSphere();
  };

  /** Lines of the correspondence at the in-between's positions now. */
  const drawGuides = (c: SolidCorrespondence, t: number) => {
    const lines: number[] = [];
    const n = positions.length / 3;
    if (c.method === 'radial') {
      const a = c.centers[0], b = c.centers[c.centers.length - 1];
      if (a && b) {
        const cx = a[0]! + t * (b[0]! - a[0]!), cy = a[1]! + t * (b[1]! - a[1]!), cz = a[2]! + t * (b[2]! - a[2]!);
        const step = Math.max(1, Math.ceil(n / MAX_RAYS));
        for (let v = 0; v < n; v += step) lines.push(cx, cy, cz, positions[3 * v]!, positions[3 * v + 1]!, positions[3 * v + 2]!);
      }
    } else if (c.method === 'axial') {
      // vertex k rays + j: ring k closes from its last ray back to its first
      const rays = c.indices.length > 0 ? ringLength(c) : 0;
      for (let k = 0; rays > 0 && k < n / rays; k += 2) {
        for (let j = 0; j < rays; j++) {
          const p = 3 * (k * rays + j), q = 3 * (k * rays + ((j + 1) % rays));
          lines.push(positions[p]!, positions[p + 1]!, positions[p + 2]!, positions[q]!, positions[q + 1]!, positions[q + 2]!);
        }
      }
      const axis = c.axes[0];
      for (let i = 0; axis && i + 1 < axis.length; i++) lines.push(...axis[i]!, ...axis[i + 1]!);
    }
    guides.geometry.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
    guides.geometry.computeBoundingSphere();
    guides.visible = correspondence && lines.length > 0;
  };

  const place = () => {
    const solid = project && firstSolid(project);
    // made by the panel's worker: until it arrives the layer draws nothing (never blocks the page making it here)
    const made = solid ? solidResultIfMade(solid) : null;
    const c = made?.ok ? made.value : null;
    holder.visible = !!c;
    if (!c || !solid || !project) { shown = null; return; }
    const now = solidAt(project, solid, timeSec);
    const timed = solidTiming(solid);
    const retimed = !timing || timing.temporal !== timed.temporal || timing.times.join() !== timed.times.join();
    if (retimed) timing = timed;
    if (c !== shown) {
      shown = c;
      positions = new Float64Array(c.keys[0]!.length);
      solidPositionsAt(c, now.t, now.weights, positions, timing!);
      inbetweenWire.geometry = geometryOf(positions, c.indices, inbetween);
      layOriginals(c);
      drawMarks(c);
      // the vertices new to the first shape, on the in-between
      const fresh = c.firstNew === null ? 0 : positions.length / 3 - c.firstNew;
      newPoints.geometry.setDrawRange(c.firstNew ?? 0, fresh);
      if (c.sphere) {
        geometryOf(c.sphere, c.indices, sphereView);
        const box = inbetween.geometry.boundingBox!;
        sphereTop = box.max.y + 1.4;
        sphereView.position.set(0, sphereTop, 0);
      }
    } else {
      solidPositionsAt(c, now.t, now.weights, positions, timing!);
      const attr = inbetween.geometry.getAttribute('position') as THREE.BufferAttribute;
      (attr.array as Float32Array).set(positions);
      attr.needsUpdate = true;
      inbetween.geometry.computeVertexNormals();
      inbetween.geometry.computeBoundingBox();
      inbetween.geometry.computeBoundingSphere();
    }
    newPoints.geometry.setAttribute('position', inbetween.geometry.getAttribute('position'));
    newPoints.visible = correspondence && c.firstNew !== null;
    inbetweenWire.visible = correspondence;
    // the rays and the axis run inside: the in-between turns see-through while they are drawn
    material.transparent = correspondence; material.opacity = correspondence ? 0.45 : 1; material.depthWrite = !correspondence;
    sphereView.visible = correspondence && !!c.sphere;
    // the keys on either side of t (one when t is at a key or beyond the ends)
    const times = timing!.times;
    let after = times.findIndex((x) => x > now.t);
    if (after < 0) after = times.length;
    originals.forEach((o, k) => { o.visible = sideBySide; o.material = originals.length > 2 && (k === after - 1 || k === after) ? near : ghost; });
    marks.visible = sideBySide;
    drawGuides(c, now.t);
  };

  const stopArrivals = onSolidCorrespondence(() => { place(); scene.render(); });
  const hooks = globalThis as Hooks;
  hooks.inbetweenSolidShown = () => {
    if (!shown || !holder.visible) return null;
    let sum = 0;
    for (let i = 0; i < positions.length; i++) sum += positions[i]! * ((i % 7) + 1);
    const solid = project && firstSolid(project);
    return {
      vertices: positions.length / 3, triangles: shown.indices.length / 3,
      newVertices: shown.firstNew === null ? 0 : positions.length / 3 - shown.firstNew, sum, t: solid && project ? solidAt(project, solid, timeSec).t : NaN,
      keys: shown.keys.length, originals: originals.filter((o) => o.visible).length,
    };
  };

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      project = evaluated.project;
      sideBySide = state.view[SOLID_SIDE_VIEW] !== false;
      correspondence = state.view[SOLID_CORRESPONDENCE_VIEW] === true;
      timeSec = state.playback.timeSec;
      place();
      scene.render();
    },
    setTime(t: number) {
      timeSec = t;
      place();
      scene.render();
    },
    expandBounds(box) {
      if (!shown) return;
      const b = inbetween.geometry.boundingBox;
      if (!b) return;
      box.union(b);
      if (sideBySide) {
        const reach = originals.length > 2 ? ((originals.length - 1) / 2) * GAP : GAP;
        box.expandByPoint(new THREE.Vector3(b.min.x - reach, b.min.y + rowY, b.min.z)).expandByPoint(new THREE.Vector3(b.max.x + reach, b.max.y, b.max.z));
      }
      if (correspondence && shown.sphere) box.expandByPoint(new THREE.Vector3(0, sphereTop + 1, 0));
    },
    dispose() {
      scene.scene.remove(holder);
      for (const m of [inbetween, ...originals, sphereView]) m.geometry.dispose();
      newPoints.geometry.dispose(); guides.geometry.dispose(); marks.geometry.dispose();
      for (const m of [material, ghost, near, wire]) m.dispose();
      delete hooks.inbetweenSolidShown;
      stopArrivals();
    },
  };
}

/** Rays a slice of an axial correspondence: its tube's first triangle joins vertex 0 to its neighbour in the next ring. */
function ringLength(c: SolidCorrespondence): number {
  // tubeIndices(slices, rays): (slices - 1) rays quads, 2 triangles each, over slices rays vertices
  const vertices = c.keys[0]!.length / 3, quads = c.indices.length / 6;
  // slices rays = V and (slices - 1) rays = Q, so rays = V - Q
  return vertices - quads;
}
