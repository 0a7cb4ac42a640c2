import * as THREE from 'three';
import type { LayerContext, PreviewLayer } from '../layer';

const PILLARS = 12;

/**
 * A ring of pillars and a block on the ground: something for the path camera to see, so
 * that its turning, banking and flips read in the shot. The camera family's; a workspace
 * without a camera (the deformers') keeps its ground clear. All thirteen are one unit box
 * instanced (each scaled to its size, in its own colour): one draw a frame, not thirteen
 * of a lit material (every frame of a drag draws them; issue 16, defect 10).
 */
export function sceneryLayer({ scene }: LayerContext): PreviewLayer {
  const geometry = new THREE.BoxGeometry(1, 1, 1);
  const material = new THREE.MeshStandardMaterial();
  const boxes = new THREE.InstancedMesh(geometry, material, PILLARS + 1);
  const colours = [0x4f6d7a, 0x6d597a, 0x7a6d4f, 0x4f7a5c];
  const place = new THREE.Matrix4(), colour = new THREE.Color();
  for (let i = 0; i < PILLARS; i++) {
    const a = (i / PILLARS) * Math.PI * 2;
    const height = 1.5 + 2.5 * ((i * 7) % 5) / 4;
    boxes.setMatrixAt(i, place.makeScale(0.8, height, 0.8).setPosition(13 * Math.cos(a), height / 2, 13 * Math.sin(a)));
    boxes.setColorAt(i, colour.setHex(colours[i % 4]!));
  }
  // the block in the middle
  boxes.setMatrixAt(PILLARS, place.makeScale(1.2, 0.6, 1.2).setPosition(0, 0.3, 0));
  boxes.setColorAt(PILLARS, colour.setHex(0x8a8f99));
  boxes.computeBoundingSphere();
  scene.scene.add(boxes);
  return {
    update() {},
    setTime: () => false,
    dispose() {
      scene.scene.remove(boxes);
      boxes.dispose();
      geometry.dispose();
      material.dispose();
    },
  };
}
