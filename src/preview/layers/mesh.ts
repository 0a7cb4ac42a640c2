import * as THREE from 'three';
import {
  meshFocusOf, setDeformerNumbers, tryDeformerNumber, updateDeformer, warpWeights,
  type DeformerDoc, type DeformedMesh, type EvaluatedMesh, type EvaluatedProject, type Id, type SessionState,
} from '../../document/index';
import { cancelDragOnEscape } from '../escape';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS, type GizmoHandlers } from '../scene';
import { boxSelect, wasClick } from '../boxSelect';
import { regionOf } from './deformRegion';
import { gpuDeformer } from './meshGpu';

/** The tool that picks warp seeds and drags them (the deform family's). */
export const WARP_TOOL = 'warp';

const BASE_COLOR = new THREE.Color(0xc9b28f);
const PULL_COLOR = new THREE.Color(PREVIEW_COLORS.selected);

/**
 * The deform family in 3D: the mesh as its stack leaves it at the playhead (positions and
 * normals from the engine; striped round its axis, so a twist shows), the selected global deformer's region as two planes across its
 * axis with a gizmo on each to drag them, and for a selected warp its seed vertices, the
 * fall-off drawn as a colour ramp, and with the Warp tool a gizmo that pulls the seeds (a
 * click on the mesh picks the seed, Shift+click adds one).
 */
export function meshLayer({ scene, store, hasKeyboard }: LayerContext): PreviewLayer {
  const geometry = new THREE.BufferGeometry();
  const material = new THREE.MeshStandardMaterial({ color: 0xffffff, vertexColors: true, roughness: 0.55, metalness: 0.05, side: THREE.DoubleSide });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = 'deformed-mesh';
  const planeGeometry = new THREE.PlaneGeometry(1, 1);
  const planeMaterial = new THREE.MeshBasicMaterial({ color: PREVIEW_COLORS.selected, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false });
  const planes = [new THREE.Mesh(planeGeometry, planeMaterial), new THREE.Mesh(planeGeometry, planeMaterial)] as const;
  const edges = planes.map((plane) => {
    const edge = new THREE.LineSegments(new THREE.EdgesGeometry(planeGeometry), new THREE.LineBasicMaterial({ color: PREVIEW_COLORS.selected }));
    plane.add(edge);
    return edge;
  });
  const axisLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: PREVIEW_COLORS.selected, dashSize: 0.15, gapSize: 0.1 }));
  const seeds = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: PREVIEW_COLORS.selected, size: 9, sizeAttenuation: false, depthTest: false }));
  const pullTarget = new THREE.Object3D();
  scene.scene.add(mesh, ...planes, axisLine, seeds, pullTarget);
  // a stack of one lattice may be deformed in the vertex shader instead (see meshGpu.ts)
  const gpu = gpuDeformer(scene, mesh, material, () => {
    place(timeSec);
    paint();
    scene.render();
  });
  const bounds = new THREE.Box3();

  let evaluatedMesh: EvaluatedMesh | null = null;
  let selected: DeformerDoc | null = null;
  let tool = 'none';
  let timeSec = 0;
  let drag: { deformerId: Id; field: string; label: string } | null = null;
  let regionHandlers: [GizmoHandlers<number> | null, GizmoHandlers<number> | null] = [null, null];
  let pullHandlers: GizmoHandlers<THREE.Vector3> | null = null;
  const axisGizmos = [0, 1].map((i) => scene.makeGizmo('translate', () => regionHandlers[i]!, () => planeCoordinate(i))) as [ReturnType<typeof scene.makeGizmo>, ReturnType<typeof scene.makeGizmo>];
  const pullGizmo = scene.makeGizmo('translate', () => pullHandlers, () => pullTarget.position.clone());
  let region: ReturnType<typeof regionOf> = null;
  let pullFrom: THREE.Vector3 | null = null;

  /** Where plane i sits along the region's axis now (the gizmo moves the plane itself). */
  const planeCoordinate = (i: number): number => (region ? planes[i]!.position.getComponent(region.axisIndex) : 0);

  const stopEscape = cancelDragOnEscape(store, () => drag !== null, () => { drag = null; });

  // a click on the mesh with the Warp tool picks the seed vertex (Shift adds it); a drag orbits;
  // B and then a drag picks every vertex inside the box (Shift adds them), as Blender's box select
  let pressed: { x: number; y: number } | null = null;
  const canvas = scene.renderer.domElement;
  const stopBox = boxSelect(scene, () => tool === WARP_TOOL && selected?.kind === 'warp', (rect, additive) => {
    const warp = selected;
    const shown = evaluatedMesh?.deformedAt(timeSec);
    if (warp?.kind !== 'warp' || !shown) return;
    const p = shown.positions, at = new THREE.Vector3();
    const inside: number[] = [];
    for (let v = 0; v < p.length / 3; v++) {
      scene.toCanvasPx(p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!, at);
      if (at.x >= rect.left && at.x <= rect.right && at.y >= rect.top && at.y <= rect.bottom && at.z <= 1) inside.push(v);
    }
    if (inside.length === 0) return;
    const seedsNow = additive ? [...new Set([...warp.seeds, ...inside])] : inside;
    store.apply(`Seeds of ${warp.name}: ${seedsNow.length} vertices`, (q) => updateDeformer(q, warp.id, (d) => (d.kind === 'warp' ? { ...d, seeds: seedsNow } : d)));
  }, hasKeyboard);
  const onPointerDown = (event: PointerEvent) => { pressed = event.button === 0 ? { x: event.clientX, y: event.clientY } : null; };
  const onPointerUp = (event: PointerEvent) => {
    const start = pressed;
    pressed = null;
    if (!wasClick(start, event)) return;
    if (tool !== WARP_TOOL || selected?.kind !== 'warp' || !evaluatedMesh) return;
    const hit = scene.pointerRay(event.clientX, event.clientY).intersectObject(mesh, false)[0];
    if (!hit?.face) return;
    const corners = [hit.face.a, hit.face.b, hit.face.c];
    const position = geometry.getAttribute('position') as THREE.BufferAttribute;
    const nearest = corners.reduce((best, v) => (new THREE.Vector3().fromBufferAttribute(position, v).distanceToSquared(hit.point)
      < new THREE.Vector3().fromBufferAttribute(position, best).distanceToSquared(hit.point) ? v : best), corners[0]!);
    const warp = selected;
    const next = event.shiftKey ? (warp.seeds.includes(nearest) ? warp.seeds.filter((s) => s !== nearest) : [...warp.seeds, nearest]) : [nearest];
    if (next.length === 0) return;
    store.apply(event.shiftKey ? `Seeds of ${warp.name}` : `Seed of ${warp.name}: vertex ${nearest}`,
      (p) => updateDeformer(p, warp.id, (d) => (d.kind === 'warp' ? { ...d, seeds: next } : d)));
  };
  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointerup', onPointerUp);

  const showShape = (shape: DeformedMesh) => {
    gpu.leave();
    const n = shape.positions.length;
    let position = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
    if (!position || position.array.length !== n || geometry.index?.array !== shapeIndex(shape)) {
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n), 3));
      geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(n), 3));
      geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n), 3));
      geometry.setIndex(new THREE.BufferAttribute(shapeIndex(shape), 1));
      position = geometry.getAttribute('position') as THREE.BufferAttribute;
    }
    (position.array as Float32Array).set(shape.positions);
    position.needsUpdate = true;
    const normal = geometry.getAttribute('normal') as THREE.BufferAttribute;
    (normal.array as Float32Array).set(shape.normals);
    normal.needsUpdate = true;
    geometry.computeBoundingSphere();
    geometry.computeBoundingBox();
    bounds.copy(geometry.boundingBox!);
  };
  const indexCache = new WeakMap<Uint32Array, Uint32Array>();
  const shapeIndex = (shape: DeformedMesh): Uint32Array => {
    let index = indexCache.get(shape.indices);
    if (!index) indexCache.set(shape.indices, (index = shape.indices.slice()));
    return index;
  };

  // the colours depend on the rest mesh and the selected warp's weights only: painted again when either changes, not every step of a drag
  let painted: { color: THREE.BufferAttribute; base: Float64Array; weights: Float64Array | null } | null = null;
  const paint = () => {
    const color = geometry.getAttribute('color') as THREE.BufferAttribute | undefined;
    if (!color || !evaluatedMesh) return;
    const base = evaluatedMesh.base.positions;
    const weights = selected?.kind === 'warp' ? warpWeights(evaluatedMesh, selected) : null;
    if (painted && painted.color === color && painted.base === base && painted.weights === weights) return;
    painted = { color, base, weights };
    const array = color.array as Float32Array;
    array.set(stripesOf(base));
    if (weights) {
      const c = new THREE.Color();
      for (let v = 0; v < weights.length; v++) {
        if (!(weights[v]! > 0)) continue;
        c.fromArray(array, 3 * v).lerp(PULL_COLOR, 0.25 + 0.75 * weights[v]!).toArray(array, 3 * v);
      }
    }
    color.needsUpdate = true;
  };

  const place = (t: number) => {
    timeSec = t;
    if (!evaluatedMesh) return;
    const shape = evaluatedMesh.deformedAt(t);
    // the GPU path reads neither the shape's positions nor its normals (so the CPU deforms nothing)
    if (gpu.show(evaluatedMesh, t, shapeIndex(shape))) bounds.copy(gpu.bounds);
    else showShape(shape);
    const current = selected && evaluatedMesh.deformersAt(t).find((d) => d.id === selected!.id);
    placeRegion(current ?? null);
    placeSeeds(current ?? null, shape);
  };

  const placeRegion = (deformer: DeformerDoc | null) => {
    region = deformer && evaluatedMesh ? regionOf(deformer, restBounds(evaluatedMesh)) : null;
    planes.forEach((plane, i) => {
      plane.visible = region !== null;
      if (!region) return;
      if (!axisGizmos[i]!.dragging) plane.position.copy(region.planeCenters[i]!);
      plane.quaternion.copy(region.planeQuaternion);
      plane.scale.set(region.planeSize, region.planeSize, 1);
    });
    edges.forEach((e) => { e.visible = region !== null; });
    axisLine.visible = region !== null;
    if (region) {
      axisLine.geometry.setFromPoints([...region.axisEnds]);
      axisLine.computeLineDistances();
    }
  };

  const placeSeeds = (deformer: DeformerDoc | null, shape: DeformedMesh) => {
    seeds.visible = deformer?.kind === 'warp';
    if (deformer?.kind !== 'warp') return;
    const points = deformer.seeds.filter((s) => s < shape.positions.length / 3)
      .map((s) => new THREE.Vector3(shape.positions[3 * s]!, shape.positions[3 * s + 1]!, shape.positions[3 * s + 2]!));
    seeds.geometry.setFromPoints(points);
    // the gizmo sits on the first seed where the stack leaves it; the pull is its move from there
    if (points[0] && !pullGizmo.dragging) pullTarget.position.copy(points[0]);
  };

  const gesture = (deformerId: Id, field: string, label: string): GizmoHandlers<number> => ({
    onStart: () => {
      drag = { deformerId, field, label };
      store.beginGesture(`Drag ${label}`);
    },
    onChange: (value) => {
      if (!drag || !store.inGesture) return;
      const t = timeSec;
      // a region dragged through its other end (or a bend past a full turn) is refused: it stops there
      store.updateGesture((p) => {
        const result = tryDeformerNumber(p, deformerId, field, value, t);
        return 'project' in result ? result.project : p;
      });
    },
    onEnd: () => {
      if (drag && store.inGesture) store.endGesture();
      drag = null;
    },
  });

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      const meshId = meshFocusOf(evaluated.project);
      evaluatedMesh = meshId ? evaluated.meshes[meshId] ?? null : null;
      mesh.visible = evaluatedMesh !== null;
      tool = state.tool;
      const selection = state.selection;
      const id = selection?.family === 'deform' ? selection.recordId : null;
      selected = id && evaluatedMesh?.mesh.stack.includes(id) ? evaluated.project.deformers[id] ?? null : null;
      place(state.playback.timeSec);
      paint();
      const current = selected && evaluatedMesh ? evaluatedMesh.deformersAt(state.playback.timeSec).find((d) => d.id === selected!.id) ?? null : null;
      if (region && current && current.kind !== 'warp' && current.kind !== 'grid' && current.kind !== 'polyline') {
        const [lo, hi] = current.kind === 'bend' ? ['yMin', 'yMax'] : ['zMin', 'zMax'];
        regionHandlers = [gesture(current.id, lo!, `${current.name} ${lo}`), gesture(current.id, hi!, `${current.name} ${hi}`)];
        axisGizmos.forEach((gizmo, i) => {
          gizmo.showX = region!.axisIndex === 0; gizmo.showY = region!.axisIndex === 1; gizmo.showZ = region!.axisIndex === 2;
          scene.showGizmo(gizmo, planes[i]!);
        });
      } else {
        regionHandlers = [null, null];
        axisGizmos.forEach((gizmo) => scene.showGizmo(gizmo, null));
      }
      if (tool === WARP_TOOL && current?.kind === 'warp' && seeds.visible) {
        const warp = current;
        pullHandlers = {
          onStart: () => {
            pullFrom = pullTarget.position.clone().sub(new THREE.Vector3(...warp.displacement));
            drag = { deformerId: warp.id, field: 'displacement', label: `pull of ${warp.name}` };
            store.beginGesture(`Pull ${warp.name}`);
          },
          onChange: (to) => {
            if (!drag || !store.inGesture || !pullFrom) return;
            const d = to.clone().sub(pullFrom);
            const t = timeSec;
            store.updateGesture((p) => setDeformerNumbers(p, warp.id, [0, 1, 2].map((i) => [`displacement.${i}`, d.getComponent(i)] as const), t));
          },
          onEnd: () => {
            if (drag && store.inGesture) store.endGesture();
            drag = null;
            pullFrom = null;
          },
        };
        scene.showGizmo(pullGizmo, pullTarget);
      } else {
        pullHandlers = null;
        scene.showGizmo(pullGizmo, null);
      }
    },
    setTime(t) {
      timeSec = t;
      if (!evaluatedMesh?.animated) return false;
      place(t);
    },
    expandBounds(box) {
      if (mesh.visible) box.union(bounds);
    },
    dispose() {
      stopEscape();
      stopBox();
      canvas.removeEventListener('pointerdown', onPointerDown);
      canvas.removeEventListener('pointerup', onPointerUp);
      for (const gizmo of [...axisGizmos, pullGizmo]) scene.showGizmo(gizmo, null);
      scene.scene.remove(mesh, ...planes, axisLine, seeds, pullTarget);
      geometry.dispose();
      planeGeometry.dispose();
      gpu.dispose();
    },
  };
}

const stripes = new WeakMap<Float64Array, Float32Array>();

/** Eight darker and lighter stripes round the y axis, by the rest position (so a twist shows on a round tube), once per mesh. */
function stripesOf(rest: Float64Array): Float32Array {
  let colours = stripes.get(rest);
  if (colours) return colours;
  colours = new Float32Array(rest.length);
  const c = new THREE.Color();
  for (let v = 0; v < rest.length / 3; v++) {
    const stripe = Math.floor((4 * (Math.atan2(rest[3 * v + 2]!, rest[3 * v]!) + Math.PI)) / Math.PI) % 2;
    c.copy(BASE_COLOR).multiplyScalar(stripe ? 0.82 : 1).toArray(colours, 3 * v);
  }
  stripes.set(rest, colours);
  return colours;
}

/** The mesh's bounds before its stack, as a Box3. */
function restBounds(mesh: EvaluatedMesh): THREE.Box3 {
  return new THREE.Box3(new THREE.Vector3(...mesh.bounds.min), new THREE.Vector3(...mesh.bounds.max));
}
