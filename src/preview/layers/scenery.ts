import * as THREE from 'three';
import type { LayerContext, PreviewLayer } from '../layer';

/**
 * A ring of pillars and a block on the ground: something for the path camera to see, so
 * that its turning, banking and flips read in the shot. The camera family's; a workspace
 * without a camera (the deformers') keeps its ground clear.
 */
export function sceneryLayer({ scene }: LayerContext): PreviewLayer {
  const group = new THREE.Group();
  const colours = [0x4f6d7a, 0x6d597a, 0x7a6d4f, 0x4f7a5c];
  for (let i = 0; i < 12; i++) {
    const a = (i / 12) * Math.PI * 2;
    const height = 1.5 + 2.5 * ((i * 7) % 5) / 4;
    const pillar = new THREE.Mesh(new THREE.BoxGeometry(0.8, height, 0.8), new THREE.MeshStandardMaterial({ color: colours[i % 4] }));
    pillar.position.set(13 * Math.cos(a), height / 2, 13 * Math.sin(a));
    group.add(pillar);
  }
  const block = new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.6, 1.2), new THREE.MeshStandardMaterial({ color: 0x8a8f99 }));
  block.position.set(0, 0.3, 0);
  group.add(block);
  scene.scene.add(group);
  return {
    update() {},
    setTime: () => false,
    dispose() {
      scene.scene.remove(group);
      group.traverse((node) => {
        const mesh = node as THREE.Mesh;
        if (mesh.isMesh) { mesh.geometry.dispose(); (mesh.material as THREE.Material).dispose(); }
      });
    },
  };
}
