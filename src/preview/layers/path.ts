import * as THREE from 'three';
import { focusOf, movePathKey, type EvaluatedProject, type Id, type SessionState } from '../../document/index';
import { cancelDragOnEscape } from '../escape';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS, type GizmoHandlers } from '../scene';

/** A key's ball (the selected one is drawn 1.4 times larger, as a mesh of its own). */
const KEY_RADIUS = 0.12;

/**
 * The path family in 3D: the curve as a line, its keys as balls (the selected one larger,
 * in the accent colour), and with the Move tool a translate gizmo on the selected key that
 * drags it (one drag, one undo step; Escape puts it back). The balls that are not selected
 * are one InstancedMesh, one draw call however many keys: as a Mesh each, 40 keys cost 40
 * draws of a lit material a frame, most of the preview's script time in a drag (issue 16,
 * defect 10).
 */
export function pathLayer({ scene, store }: LayerContext): PreviewLayer {
  const line = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: PREVIEW_COLORS.path }));
  // the path is what the preview is about: never culled, so a step of a drag does not measure its bounding sphere (401 points, twice)
  line.frustumCulled = false;
  const keys = new THREE.Group();
  const keyGeometry = new THREE.SphereGeometry(KEY_RADIUS, 16, 12);
  const keyMaterial = new THREE.MeshStandardMaterial({ color: PREVIEW_COLORS.key });
  const selectedMaterial = new THREE.MeshStandardMaterial({ color: PREVIEW_COLORS.selected, emissive: 0x442200 });
  // the unselected balls (room for `capacity`, `count` drawn) and the selected one
  let balls = new THREE.InstancedMesh(keyGeometry, keyMaterial, 0);
  const selectedBall = new THREE.Mesh(keyGeometry, selectedMaterial);
  selectedBall.scale.setScalar(1.4);
  keys.add(balls, selectedBall);
  const place = new THREE.Matrix4();
  const at = new THREE.Vector3();
  const bounds = new THREE.Box3();
  const ballBounds = new THREE.Sphere();
  const moveTarget = new THREE.Object3D();
  scene.scene.add(line, keys, moveTarget);
  let shownPath: EvaluatedProject['paths'][string] | null = null;
  // the playhead when the drag started: a drag of an animated key keys it there
  let drag: { pathId: Id; keyId: Id; timeSec: number } | null = null;
  let handlers: GizmoHandlers<Float64Array> | null = null;
  const gizmo = scene.makeGizmo('translate', () => handlers, () => Float64Array.of(moveTarget.position.x, moveTarget.position.y, moveTarget.position.z));
  const stopEscape = cancelDragOnEscape(store, () => drag !== null, () => { drag = null; });

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      const { pathId } = focusOf(evaluated.project);
      const path = pathId ? evaluated.paths[pathId] ?? null : null;
      if (path !== shownPath) {
        shownPath = path;
        const geometry = line.geometry;
        if (path?.samples) {
          // the samples the path was evaluated with (CURVE_SAMPLES + 1 at equal u): no second sampling
          const attribute = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
          if (attribute && attribute.array.length === path.samples.length) {
            (attribute.array as Float32Array).set(path.samples);
            attribute.needsUpdate = true;
          } else {
            geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(path.samples), 3));
          }
        } else {
          geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(0), 3));
        }
        // made again by three where it needs one (nothing here casts rays at the line)
        geometry.boundingSphere = null;
      }
      const selection = state.selection;
      const selectedKey = selection?.family === 'path' && selection.recordId === pathId ? selection.keyId : null;
      // the balls kept from update to update (room made in doublings): a drag moves them, it does not make new ones
      const list = path?.path.keys ?? [];
      if (balls.instanceMatrix.count < list.length) {
        keys.remove(balls);
        balls.dispose();
        balls = new THREE.InstancedMesh(keyGeometry, keyMaterial, Math.max(list.length, 2 * balls.instanceMatrix.count));
        keys.add(balls);
      }
      bounds.makeEmpty();
      let count = 0;
      selectedBall.visible = false;
      for (const key of list) {
        at.set(...key.position);
        bounds.expandByPoint(at);
        if (key.id === selectedKey) {
          selectedBall.visible = true;
          selectedBall.position.copy(at);
        } else {
          balls.setMatrixAt(count++, place.makeTranslation(at));
        }
      }
      balls.count = count;
      balls.instanceMatrix.needsUpdate = true;
      // the balls move: three's culling would use the bounding sphere of their first places. The
      // keys' box and a ball's radius bound them, without computeBoundingSphere's pass over every
      // instance's matrix (400 keys: 400 matrices a step of a drag)
      bounds.getBoundingSphere(ballBounds);
      if (!bounds.isEmpty()) ballBounds.radius += KEY_RADIUS;
      balls.boundingSphere = ballBounds;
      const key = path?.path.keys.find((k) => k.id === selectedKey);
      if (state.tool === 'move' && key && pathId) {
        const keyId = key.id;
        handlers = {
          onStart: () => {
            drag = { pathId, keyId, timeSec: state.playback.timeSec };
            store.beginGesture(`Move key ${path!.path.keys.findIndex((k) => k.id === keyId) + 1}`);
          },
          onChange: (p) => {
            if (drag && store.inGesture) store.updateGesture((project) => movePathKey(project, drag!.pathId, drag!.keyId, [p[0]!, p[1]!, p[2]!], drag!.timeSec));
          },
          onEnd: () => {
            if (drag && store.inGesture) store.endGesture();
            drag = null;
          },
        };
        if (!gizmo.dragging) moveTarget.position.set(...key.position);
        scene.showGizmo(gizmo, moveTarget);
      } else {
        handlers = null;
        scene.showGizmo(gizmo, null);
      }
    },
    setTime: () => false,
    expandBounds(box) {
      box.union(bounds);
    },
    hiddenInShot: () => [keys],
    dispose() {
      stopEscape();
      scene.showGizmo(gizmo, null);
      scene.scene.remove(line, keys, moveTarget);
      line.geometry.dispose();
      balls.dispose();
      keyGeometry.dispose();
    },
  };
}
