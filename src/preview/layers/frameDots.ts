import * as THREE from 'three';
import { focusOf, type EvaluatedProject } from '../../document/index';
import type { PathMotion } from '../../engine/index';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS } from '../scene';

const MAX_DOTS = 2000;
const DOT_RADIUS = 0.045;

/**
 * The speed family in 3D: a dot where the object is on every frame, so their spacing is
 * the speed control made visible (bunched: slow; spread: fast).
 */
export function frameDotsLayer({ scene }: LayerContext): PreviewLayer {
  const geometry = new THREE.SphereGeometry(DOT_RADIUS, 8, 6);
  const material = new THREE.MeshBasicMaterial({ color: PREVIEW_COLORS.frames });
  let dots = new THREE.InstancedMesh(geometry, material, 0);
  scene.scene.add(dots);
  let shown: { motion: PathMotion | null; fps: number } = { motion: null, fps: 0 };
  const position = new Float64Array(3);
  const place = new THREE.Matrix4();
  const box = new THREE.Box3(), point = new THREE.Vector3(), dotBounds = new THREE.Sphere();
  return {
    update(evaluated: EvaluatedProject) {
      const { objectId } = focusOf(evaluated.project);
      const motion = objectId ? evaluated.objects[objectId]?.motion.motion ?? null : null;
      const fps = evaluated.project.fps;
      if (motion === shown.motion && fps === shown.fps) return;
      shown = { motion, fps };
      // one dot a frame, up to MAX_DOTS (a long shot at a high rate is drawn every few frames)
      const frames = motion ? Math.min(MAX_DOTS, Math.max(1, Math.round(motion.durationSec * fps))) : -1;
      // the mesh kept while it has room: a drag moves the dots every frame, it does not make a new mesh each time
      if (dots.instanceMatrix.count < frames + 1) {
        scene.scene.remove(dots);
        dots.dispose();
        dots = new THREE.InstancedMesh(geometry, material, frames + 1);
        scene.scene.add(dots);
      }
      dots.count = frames + 1;
      box.makeEmpty();
      for (let f = 0; f <= frames; f++) {
        motion!.positionAt(Math.min(motion!.durationSec, (f * motion!.durationSec) / frames), position);
        place.makeTranslation(position[0]!, position[1]!, position[2]!);
        box.expandByPoint(point.set(position[0]!, position[1]!, position[2]!));
        dots.setMatrixAt(f, place);
      }
      dots.instanceMatrix.needsUpdate = true;
      // the dots' box and a dot's radius bound them (computeBoundingSphere would read back every instance's matrix)
      box.getBoundingSphere(dotBounds);
      if (!box.isEmpty()) dotBounds.radius += DOT_RADIUS;
      dots.boundingSphere = dotBounds;
    },
    setTime: () => false,
    hiddenInShot: () => [dots],
    dispose() {
      scene.scene.remove(dots);
      dots.dispose();
      geometry.dispose();
    },
  };
}
