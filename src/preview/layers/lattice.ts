import * as THREE from 'three';
import {
  deformerAt, fitLattice, LATTICE_MIRROR_VIEW, meshFocusOf, mirroredLatticePoint, setDeformerNumbers,
  type DeformerDoc, type EvaluatedProject, type Id, type SessionState,
} from '../../document/index';
import { InvalidInputError, type Lattice } from '../../engine/index';
import { boxSelect, wasClick } from '../boxSelect';
import { cancelDragOnEscape } from '../escape';
import type { LayerContext, PreviewLayer } from '../layer';
import { ancestorsOf, carryThrough, solveThrough } from '../latticeChain';
import { PREVIEW_COLORS, type GizmoHandlers } from '../scene';

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' | 'cylinder' }>;

/** The tool that fits the selected lattice round the part of the mesh a box is dragged over. */
export const LATTICE_PART_TOOL = 'lattice-part';

/** The selection part a lattice's control points are selected under (`items`: their indices). */
export const LATTICE_POINTS = 'lattice-points';

const POINT = new THREE.Color(0xe8e8e8), PICKED = new THREE.Color(PREVIEW_COLORS.selected);

/** Index of control point (i, j, k) of an l x m x n lattice, the contract's order. */
const at = (m: number, n: number, i: number, j: number, k: number) => (i * (m + 1) + j) * (n + 1) + k;

/**
 * The lines of a lattice, as pairs of point indices: along each of a box's three directions;
 * round each ring of a cylinder (closing on itself), out along its spokes from the axis point,
 * and up its height (the engine's order: the axis first, then ring i >= 1, angle j).
 */
function edgesOf(d: LatticeDoc): Array<readonly [number, number]> {
  const edges: Array<readonly [number, number]> = [];
  if (d.kind === 'lattice') {
    const [l, m, n] = d.divisions;
    for (let i = 0; i <= l; i++) {
      for (let j = 0; j <= m; j++) {
        for (let k = 0; k <= n; k++) {
          if (i < l) edges.push([at(m, n, i, j, k), at(m, n, i + 1, j, k)]);
          if (j < m) edges.push([at(m, n, i, j, k), at(m, n, i, j + 1, k)]);
          if (k < n) edges.push([at(m, n, i, j, k), at(m, n, i, j, k + 1)]);
        }
      }
    }
    return edges;
  }
  const [r, a, h] = d.divisions;
  const ring = (i: number, j: number, k: number) => (i === 0 ? k : (h + 1) * (1 + (i - 1) * a + (j % a)) + k);
  for (let k = 0; k <= h; k++) {
    if (k < h) edges.push([ring(0, 0, k), ring(0, 0, k + 1)]);
    for (let i = 1; i <= r; i++) {
      for (let j = 0; j < a; j++) {
        edges.push([ring(i, j, k), ring(i, j + 1, k)], [ring(i - 1, j, k), ring(i, j, k)]);
        if (k < h) edges.push([ring(i, j, k), ring(i, j, k + 1)]);
      }
    }
  }
  return edges;
}

/**
 * The selected lattice in 3D (Sederberg and Parry's FFD): its lines and control points as
 * they are at the playhead, drawn through the mesh; a click picks a point (Shift toggles it),
 * B and a drag box-selects, and a gizmo at the selection's centre moves every selected point
 * together (one undo step a drag; Escape puts them back; keyed where animated).
 */
export function latticeLayer({ scene, store, session, hasKeyboard }: LayerContext): PreviewLayer {
  const lines = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: PREVIEW_COLORS.selected, transparent: true, opacity: 0.7, depthTest: false }));
  const points = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ size: 10, sizeAttenuation: false, vertexColors: true, depthTest: false }));
  // the other lattice of a joined pair, fainter: where the shared face carries the edit
  const partnerLines = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: PREVIEW_COLORS.selected, transparent: true, opacity: 0.3, depthTest: false }));
  lines.renderOrder = 2;
  points.renderOrder = 3;
  partnerLines.renderOrder = 2;
  const handle = new THREE.Object3D();
  scene.scene.add(lines, points, partnerLines, handle);
  let lattice: LatticeDoc | null = null;
  /** The lattices a nested one is drawn through (nearest first), and its points as drawn. */
  let chain: Lattice[] = [];
  let shown: ArrayLike<number> = [];
  let picked: readonly number[] = [];
  let mirror = false;
  let timeSec = 0;
  let drag: { from: THREE.Vector3; start: readonly number[]; shownStart: ArrayLike<number> } | null = null;
  let handlers: GizmoHandlers<THREE.Vector3> | null = null;
  const gizmo = scene.makeGizmo('translate', () => handlers, () => handle.position.clone());
  const stopEscape = cancelDragOnEscape(store, () => drag !== null, () => { drag = null; });

  const select = (items: readonly number[]) => {
    if (!lattice) return;
    session.select({ family: 'deform', recordId: lattice.id, part: LATTICE_POINTS, keyId: null, items: [...new Set(items)].sort((a, b) => a - b) });
  };
  const canvasPx = (i: number, out: THREE.Vector3) => scene.toCanvasPx(shown[3 * i]!, shown[3 * i + 1]!, shown[3 * i + 2]!, out);
  // Fit to a part: the box's vertices (as drawn now) give the rest bounds the lattice is fitted round
  let tool = 'none';
  let meshNow: { base: Float64Array; shown: Float64Array } | null = null;
  const partBox = boxSelect(scene, () => tool === LATTICE_PART_TOOL && lattice?.kind === 'lattice', (rect) => {
    if (!lattice || !meshNow) return;
    const v = new THREE.Vector3(), min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    const { base, shown: at } = meshNow;
    for (let i = 0; i < at.length; i += 3) {
      scene.toCanvasPx(at[i]!, at[i + 1]!, at[i + 2]!, v);
      if (v.x < rect.left || v.x > rect.right || v.y < rect.top || v.y > rect.bottom || v.z > 1) continue;
      for (let c = 0; c < 3; c++) { min[c] = Math.min(min[c]!, base[i + c]!); max[c] = Math.max(max[c]!, base[i + c]!); }
    }
    // a box that held no vertex: the tool stays, for another try (the hint says what to do)
    if (!(min[0]! <= max[0]!)) { partBox.arm(); return; }
    session.setTool('none');
    const id = lattice.id, turnDeg = Number(session.view['lattice.turnDeg'] ?? 0);
    store.apply('Fit lattice to the boxed part', (p) => fitLattice(p, id, { min: min as [number, number, number], max: max as [number, number, number] }, turnDeg));
  }, hasKeyboard);
  // Escape puts the tool down and does nothing else (captured before the shell clears the selection)
  const onEscape = (event: KeyboardEvent) => {
    if (event.key !== 'Escape' || tool !== LATTICE_PART_TOOL || !hasKeyboard()) return;
    event.stopImmediatePropagation();
    partBox.disarm();
    session.setTool('none');
  };
  window.addEventListener('keydown', onEscape, true);
  const stopBox = boxSelect(scene, () => lattice !== null && tool !== LATTICE_PART_TOOL, (rect, additive) => {
    if (!lattice) return;
    const v = new THREE.Vector3(), inside: number[] = [];
    for (let i = 0; i < lattice.points.length / 3; i++) {
      canvasPx(i, v);
      if (v.x >= rect.left && v.x <= rect.right && v.y >= rect.top && v.y <= rect.bottom && v.z <= 1) inside.push(i);
    }
    select(additive ? [...picked, ...inside] : inside);
  }, hasKeyboard);
  // a click picks the nearest point within 12 px (Shift toggles it); a drag orbits
  let pressed: { x: number; y: number } | null = null;
  const canvas = scene.renderer.domElement;
  const onDown = (event: PointerEvent) => { pressed = event.button === 0 ? { x: event.clientX, y: event.clientY } : null; };
  const onUp = (event: PointerEvent) => {
    const start = pressed;
    pressed = null;
    if (!lattice || !wasClick(start, event) || gizmo.dragging) return;
    const box = canvas.getBoundingClientRect();
    const x = event.clientX - box.left, y = event.clientY - box.top;
    const v = new THREE.Vector3();
    let best = -1, bestD = 12;
    for (let i = 0; i < lattice.points.length / 3; i++) {
      canvasPx(i, v);
      const d = Math.hypot(v.x - x, v.y - y);
      if (d < bestD && v.z <= 1) { bestD = d; best = i; }
    }
    if (best < 0) return;
    select(event.shiftKey ? (picked.includes(best) ? picked.filter((p) => p !== best) : [...picked, best]) : [best]);
  };
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointerup', onUp);

  const draw = () => {
    if (!lattice) return;
    const p = shown;
    const segments: number[] = [];
    for (const [a, b] of edgesOf(lattice)) segments.push(p[3 * a]!, p[3 * a + 1]!, p[3 * a + 2]!, p[3 * b]!, p[3 * b + 1]!, p[3 * b + 2]!);
    lines.geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
    const colours = new Float32Array(p.length);
    const chosen = new Set(picked);
    for (let i = 0; i < p.length / 3; i++) (chosen.has(i) ? PICKED : POINT).toArray(colours, 3 * i);
    points.geometry.setAttribute('position', new THREE.Float32BufferAttribute(Array.from(p), 3));
    points.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    points.geometry.computeBoundingSphere();
    lines.geometry.computeBoundingSphere();
    if (!gizmo.dragging && picked.length > 0) {
      const c = new THREE.Vector3();
      for (const i of picked) c.add(new THREE.Vector3(p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!));
      handle.position.copy(c.multiplyScalar(1 / picked.length));
    }
  };

  const refresh = (evaluated: EvaluatedProject, state: SessionState) => {
    const selection = state.selection;
    const record = selection?.family === 'deform' ? evaluated.project.deformers[selection.recordId] : undefined;
    lattice = record?.kind === 'lattice' || record?.kind === 'cylinder' ? (deformerAt(evaluated.project, record.id, timeSec) as LatticeDoc) : null;
    // a nested lattice is drawn, picked and dragged through its parents
    try {
      chain = lattice ? ancestorsOf(evaluated.project, lattice, timeSec) : [];
    } catch (error) {
      if (!(error instanceof InvalidInputError)) throw error;
      chain = [];
    }
    shown = lattice ? (chain.length > 0 ? carryThrough(chain, lattice.points) : lattice.points) : [];
    const count = lattice ? lattice.points.length / 3 : 0;
    picked = selection?.part === LATTICE_POINTS ? (selection.items ?? []).filter((i) => i < count) : [];
    mirror = state.view[LATTICE_MIRROR_VIEW] === true;
    const wasTool = tool;
    tool = state.tool;
    if (tool === LATTICE_PART_TOOL && wasTool !== tool) partBox.arm();
    const meshId = meshFocusOf(evaluated.project);
    const model = meshId ? evaluated.meshes[meshId] : undefined;
    meshNow = model ? { base: model.base.positions, get shown() { return model.deformedAt(timeSec).positions; } } : null;
    lines.visible = points.visible = lattice !== null;
    const partnerId = lattice?.kind !== 'lattice' ? undefined : lattice.join?.partnerId
      ?? Object.values(evaluated.project.deformers).find((d) => d.kind === 'lattice' && d.join?.partnerId === lattice!.id)?.id;
    const partner = partnerId ? deformerAt(evaluated.project, partnerId, timeSec) : undefined;
    partnerLines.visible = partner?.kind === 'lattice';
    if (partner?.kind === 'lattice') {
      const q = partner.points, segments: number[] = [];
      for (const [a, b] of edgesOf(partner)) segments.push(q[3 * a]!, q[3 * a + 1]!, q[3 * a + 2]!, q[3 * b]!, q[3 * b + 1]!, q[3 * b + 2]!);
      partnerLines.geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
      partnerLines.geometry.computeBoundingSphere();
    }
    draw();
    if (lattice && picked.length > 0) {
      const id: Id = lattice.id;
      const chosen = picked;
      handlers = {
        onStart: () => {
          const now = deformerAt(store.project, id, timeSec) as LatticeDoc;
          drag = { from: handle.position.clone(), start: now.points.slice(), shownStart: chain.length > 0 ? carryThrough(chain, now.points) : now.points.slice() };
          store.beginGesture(chosen.length === 1 ? `Move lattice point ${chosen[0]! + 1}` : `Move ${chosen.length} lattice points`);
        },
        onChange: (to) => {
          if (!drag || !store.inGesture) return;
          const d = to.clone().sub(drag.from);
          const start = drag.start, t = timeSec;
          const moves = new Map<number, THREE.Vector3>(chosen.map((i) => [i, d]));
          if (mirror && lattice!.kind === 'lattice') {
            // the mirror point moves by d reflected across the plane normal to the lattice's first axis
            const s = new THREE.Vector3(...lattice!.axes[0]).normalize();
            const reflected = d.clone().addScaledVector(s, -2 * d.dot(s));
            for (const i of chosen) {
              const j = mirroredLatticePoint(lattice!.divisions, i);
              if (!moves.has(j)) moves.set(j, reflected);
            }
          }
          const shownStart = drag.shownStart;
          const changes = [...moves].flatMap(([i, v]) => {
            // where it is drawn moves by v; through parents, the point in their rest space that lands there
            const target = [0, 1, 2].map((c) => shownStart[3 * i + c]! + v.getComponent(c));
            const x = chain.length > 0 ? solveThrough(chain, [start[3 * i]!, start[3 * i + 1]!, start[3 * i + 2]!], target) : target;
            return [0, 1, 2].map((c) => [`points.${3 * i + c}`, x[c]!] as const);
          });
          store.updateGesture((project) => setDeformerNumbers(project, id, changes, t));
        },
        onEnd: () => {
          if (drag && store.inGesture) store.endGesture();
          drag = null;
        },
      };
      scene.showGizmo(gizmo, handle);
    } else {
      handlers = null;
      scene.showGizmo(gizmo, null);
    }
  };

  let last: { evaluated: EvaluatedProject; state: SessionState } | null = null;
  return {
    update(evaluated, state) {
      timeSec = state.playback.timeSec;
      last = { evaluated, state };
      refresh(evaluated, state);
    },
    setTime(t) {
      timeSec = t;
      if (last && lattice) refresh(last.evaluated, last.state);
    },
    expandBounds(box) {
      if (lattice) box.expandByObject(points);
    },
    dispose() {
      stopEscape();
      stopBox();
      partBox();
      window.removeEventListener('keydown', onEscape, true);
      canvas.removeEventListener('pointerdown', onDown);
      canvas.removeEventListener('pointerup', onUp);
      scene.showGizmo(gizmo, null);
      scene.scene.remove(lines, points, partnerLines, handle);
      lines.geometry.dispose();
      points.geometry.dispose();
      partnerLines.geometry.dispose();
      (partnerLines.material as THREE.Material).dispose();
    },
  };
}
