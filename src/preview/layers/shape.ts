import * as THREE from 'three';
import { evaluateShape, type EvaluatedProject, type EvaluatedShape, type SessionState } from '../../document/index';
import type { LayerContext, PreviewLayer } from '../layer';

/** The shape's outline at the playhead in 3D, on the x-y plane: a filled outline over the floor line, the key outlines faint. */
export function shapeLayer({ scene }: LayerContext): PreviewLayer {
  const fill = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({ color: 0xfff4d6, transparent: true, opacity: 0.55, side: THREE.DoubleSide }));
  const line = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xffffff }));
  const keys = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xffa94d, transparent: true, opacity: 0.35 }));
  scene.scene.add(fill, line, keys);
  let shape: EvaluatedShape | null = null;
  let shown: { doc: unknown; timeSec: number } | null = null;
  const bounds = new THREE.Box3();

  /** The outline at a time; false when there is none, and none was drawn before. */
  const draw = (timeSec: number): void | false => {
    const p = shape?.at(timeSec) ?? null;
    const was = line.visible;
    fill.visible = line.visible = p !== null;
    if (!p) return was ? undefined : false;
    const points = Array.from({ length: p.length / 2 }, (_, i) => new THREE.Vector2(p[2 * i], p[2 * i + 1]));
    // a new attribute each time: the outline's point count changes with the shape (setFromPoints would keep the old length)
    line.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points.flatMap((v) => [v.x, v.y, 0]), 3));
    line.geometry.computeBoundingSphere();
    fill.geometry.dispose();
    fill.geometry = shape!.shape.closed ? new THREE.ShapeGeometry(new THREE.Shape(points)) : new THREE.BufferGeometry();
  };
  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      const doc = Object.values(evaluated.project.shapes)[0];
      // edits elsewhere in the project (another family's tracks) leave the outline as drawn
      if (shown && shown.doc === doc && shown.timeSec === state.playback.timeSec) return false;
      shown = { doc, timeSec: state.playback.timeSec };
      shape = doc ? evaluateShape(doc) : null;
      const segments: number[] = [];
      bounds.makeEmpty();
      for (const k of doc?.keys ?? []) {
        const n = k.points.length / 2;
        for (let i = 0; i < n; i++) {
          const j = (i + 1) % n;
          if (!doc!.closed && j === 0) break;
          segments.push(k.points[2 * i]!, k.points[2 * i + 1]!, 0, k.points[2 * j]!, k.points[2 * j + 1]!, 0);
          bounds.expandByPoint(new THREE.Vector3(k.points[2 * i], k.points[2 * i + 1], 0));
        }
      }
      keys.geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
      draw(state.playback.timeSec);
    },
    setTime: draw,
    expandBounds(box) { if (!bounds.isEmpty()) box.union(bounds); },
    dispose() {
      scene.scene.remove(fill, line, keys);
      for (const o of [fill, line, keys]) { o.geometry.dispose(); (o.material as THREE.Material).dispose(); }
    },
  };
}
