import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import {
  focusOf, setRotationKeyAt, setRotationKeyQuat,
  type EvaluatedObject, type EvaluatedProject, type Id, type Quat, type SessionState,
} from '../../document/index';
import { cancelDragOnEscape } from '../escape';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS, type GizmoHandlers } from '../scene';

/** The session view setting that shows the shot through the camera (the camera family's); the plane steps aside then. */
export const SHOT_VIEW = 'camera.shot';

/**
 * The animated object in 3D: a small plane where its motion has it, turned by its
 * orientation keys (or nose along the path), and with the Rotate tool a rotation gizmo
 * that keys the orientation at the playhead (one drag, one undo step; Escape puts it back).
 */
export function objectLayer({ scene, store, session }: LayerContext): PreviewLayer {
  const plane = makePlane();
  scene.scene.add(plane);
  let object: EvaluatedObject | null = null;
  let objectId: Id | null = null;
  let planeShown = true;
  let dragKey: Id | null = null;
  let handlers: GizmoHandlers<Float64Array> | null = null;
  const position = new Float64Array(3), orientation = new Float64Array(4);
  const q = plane.quaternion;
  const gizmo = scene.makeGizmo('rotate', () => handlers, () => Float64Array.of(q.x, q.y, q.z, q.w));
  gizmo.setSpace('local');
  const stopEscape = cancelDragOnEscape(store, () => dragKey !== null, () => { dragKey = null; });

  const place = (timeSec: number) => {
    const at = object?.positionAt(timeSec, position) ?? null;
    plane.visible = planeShown && at !== null;
    if (!at) return;
    plane.position.set(at[0]!, at[1]!, at[2]!);
    // mid-drag the gizmo turns the plane itself
    if (dragKey !== null) return;
    const turned = object!.orientationAt(timeSec, orientation);
    if (turned) plane.quaternion.set(turned[0]!, turned[1]!, turned[2]!, turned[3]!);
  };

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      objectId = focusOf(evaluated.project).objectId;
      object = objectId ? evaluated.objects[objectId] ?? null : null;
      planeShown = state.view[SHOT_VIEW] !== true;
      place(state.playback.timeSec);
      const id = objectId;
      if (state.tool === 'rotate' && object && id && object.orientationAt(state.playback.timeSec, orientation)) {
        handlers = {
          onStart: () => {
            const timeSec = Math.min(store.project.durationSec, Math.max(0, session.playback.timeSec));
            store.beginGesture(`Rotate orientation at ${Math.round(timeSec * 100) / 100} s`);
            const result = setRotationKeyAt(store.project, id, timeSec, [q.x, q.y, q.z, q.w]);
            store.updateGesture(() => result.project);
            dragKey = result.keyId;
            if (dragKey) session.select({ family: 'rotation', recordId: id, keyId: dragKey });
            session.setView({ 'shell.tab': 'rotation' });
          },
          onChange: (turned) => {
            if (dragKey && store.inGesture) store.updateGesture((p) => setRotationKeyQuat(p, id, dragKey!, Array.from(turned) as Quat));
          },
          onEnd: () => {
            if (dragKey && store.inGesture) store.endGesture();
            dragKey = null;
          },
        };
        scene.showGizmo(gizmo, plane);
      } else {
        handlers = null;
        scene.showGizmo(gizmo, null);
      }
    },
    setTime: place,
    hiddenInShot: () => [plane],
    dispose() {
      stopEscape();
      scene.showGizmo(gizmo, null);
      scene.scene.remove(plane);
    },
  };
}

/**
 * A small plane made of primitives, nose along local +z, up along +y (the canopy and the
 * fin), right wing along -x: its heading, pitch and bank can all be read at a glance,
 * which an arrow's roll cannot.
 */
function makePlane(): THREE.Group {
  const group = new THREE.Group();
  const body = new THREE.MeshStandardMaterial({ color: PREVIEW_COLORS.object, emissive: 0x330000 });
  const wing = new THREE.MeshStandardMaterial({ color: 0xf2f2f2 });
  const fin = new THREE.MeshStandardMaterial({ color: 0xffd166 });
  // the parts of one material are one mesh (their places baked into one geometry): four draws
  // a frame, not seven, on every frame of a drag (issue 16, defect 10)
  const fuselage = placed(new THREE.CylinderGeometry(0.07, 0.05, 0.7, 14), (o) => { o.rotation.x = Math.PI / 2; });
  const nose = placed(new THREE.ConeGeometry(0.07, 0.18, 14), (o) => { o.rotation.x = Math.PI / 2; o.position.z = 0.44; });
  const wings = placed(new THREE.BoxGeometry(0.9, 0.025, 0.16), (o) => { o.position.z = 0.06; });
  const tailplane = placed(new THREE.BoxGeometry(0.34, 0.02, 0.1), (o) => { o.position.z = -0.3; });
  const rudder = placed(new THREE.BoxGeometry(0.02, 0.18, 0.12), (o) => { o.position.set(0, 0.09, -0.3); });
  // a dark canopy on top and a yellow belly stripe: upright and upside down look different
  const canopy = new THREE.Mesh(new THREE.SphereGeometry(0.055, 12, 8), new THREE.MeshStandardMaterial({ color: 0x1d3557, roughness: 0.2 }));
  canopy.scale.set(1, 0.8, 2);
  canopy.position.set(0, 0.06, 0.16);
  const belly = placed(new THREE.BoxGeometry(0.05, 0.02, 0.5), (o) => { o.position.set(0, -0.06, 0); });
  group.add(
    new THREE.Mesh(mergeGeometries([fuselage, nose]), body),
    new THREE.Mesh(mergeGeometries([wings, tailplane]), wing),
    new THREE.Mesh(mergeGeometries([rudder, belly]), fin),
    canopy,
  );
  group.scale.setScalar(2);
  return group;
}

/** `geometry` moved where `place` puts an object (its rotation and position baked into the vertices). */
function placed(geometry: THREE.BufferGeometry, place: (object: THREE.Object3D) => void): THREE.BufferGeometry {
  const object = new THREE.Object3D();
  place(object);
  object.updateMatrix();
  return geometry.applyMatrix4(object.matrix);
}
