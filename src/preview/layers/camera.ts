import * as THREE from 'three';
import { focusOf, type EvaluatedCamera, type EvaluatedProject, type SessionState } from '../../document/index';
import type { LayerContext, PreviewLayer } from '../layer';
import { CameraRig } from './cameraRig';
import { SHOT_VIEW } from './object';

/**
 * The camera family in 3D: the camera flying the path as the overview shows it (frustum,
 * target, sight line, its axes every 1/48 of the time) and, in a second canvas, the shot
 * through it, without what rides the path with it (the layers' hiddenInShot).
 */
export function cameraLayer({ scene, store, hiddenInShot }: LayerContext): PreviewLayer {
  const rig = new CameraRig(scene.scene);
  let shown: EvaluatedCamera | null = null;
  let shotAttached = false;
  let steppedOut = false;
  const stopShot = scene.onRender(() => rig.renderShot(scene.scene, [...hiddenInShot(), ...scene.gizmoHelpers()]));
  const bounds = new THREE.Box3();
  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      const { cameraId } = focusOf(evaluated.project);
      const camera = cameraId ? evaluated.cameras[cameraId] ?? null : null;
      // mid-drag, with nobody looking through it, the camera steps out of the overview and its
      // move (frames along the whole path) is built once the drag ends, not at every step
      // (stepped out once: the steps after it leave the rig alone, not clear it again each time)
      if (camera !== shown && store.inGesture && state.view[SHOT_VIEW] !== true) {
        if (!steppedOut) rig.setPath(null, 50, null, null);
        steppedOut = true;
        shown = null;
        return;
      }
      steppedOut = false;
      if (camera !== shown) {
        shown = camera;
        // the frustum and triads are drawn at a size that reads at the scene's scale
        bounds.makeEmpty();
        const samples = camera?.path ? evaluated.objects[camera.camera.rides]?.path?.samples : null;
        for (let i = 0; samples && i < samples.length; i += 3) bounds.expandByPoint(new THREE.Vector3(samples[i], samples[i + 1], samples[i + 2]));
        const size = bounds.isEmpty() ? 10 : bounds.getSize(new THREE.Vector3()).length();
        rig.setPath(camera?.path ?? null, camera?.camera.fovDeg ?? 50, camera?.axes() ?? null, camera?.target?.line ?? null, Math.max(1, size / 12));
      }
      rig.setTime(state.playback.timeSec);
    },
    setTime(timeSec) {
      rig.setTime(timeSec);
    },
    expandBounds(box) {
      const target = shown?.target;
      for (const key of target?.keys ?? []) box.expandByPoint(new THREE.Vector3(...key.position));
    },
    extraView: {
      id: 'shot',
      label: 'Through the camera (16:9)',
      shown: (state) => state.view[SHOT_VIEW] === true,
      attach(canvas) {
        rig.attachShotCanvas(canvas);
        shotAttached = canvas !== null;
      },
      resize(width, height) {
        if (shotAttached) rig.resizeShot(width, height);
      },
      message(evaluated) {
        const { cameraId } = focusOf(evaluated.project);
        const problem = cameraId ? evaluated.cameras[cameraId]?.problem : null;
        if (!problem) return null;
        return problem.kind === 'rides' ? 'No camera move until the path and its speed work.' : problem.error.message;
      },
    },
    dispose() {
      stopShot();
      rig.dispose();
    },
  };
}
