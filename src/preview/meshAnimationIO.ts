import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MESH_NODE } from './meshIO';

/** The mesh as the stack leaves it at one time. */
export interface MeshFrame {
  readonly timeSec: number;
  readonly positions: Float64Array;
  readonly normals: Float64Array;
}

/** The most numbers an animation file holds (positions and normals of every sampled frame): about 6 MB of float32. */
export const MAX_ANIMATION_NUMBERS = 1_500_000;

/**
 * The times to sample a deformation of `vertexCount` vertices over [0, durationSec] at `fps`:
 * every frame when the file stays under MAX_ANIMATION_NUMBERS, else evenly fewer (never
 * under two, the first and the last).
 */
export function animationSampleTimes(durationSec: number, fps: number, vertexCount: number): number[] {
  const frames = Math.max(1, Math.round(durationSec * fps));
  const fit = Math.max(2, Math.floor(MAX_ANIMATION_NUMBERS / (6 * Math.max(1, vertexCount))));
  const count = Math.min(frames + 1, fit);
  return Array.from({ length: count }, (_, i) => (durationSec * i) / (count - 1));
}

/**
 * A binary glTF (.glb) of a deforming mesh, the way game engines and three.js play one: the
 * first frame as the mesh, every later frame a morph target (its moves from the first), and
 * an animation that weights the target of each frame 1 at its time, linearly between (so
 * in-betweens of the samples blend, as frames of a point cache do).
 */
export async function animatedMeshGlb(frames: readonly MeshFrame[], indices: Uint32Array, name: string): Promise<ArrayBuffer> {
  if (frames.length < 2) throw new Error('an animation needs at least two frames');
  const [first] = frames as [MeshFrame, ...MeshFrame[]];
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(first.positions), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(Float32Array.from(first.normals), 3));
  geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(indices), 1));
  const later = frames.slice(1);
  const delta = (from: Float64Array, to: Float64Array) => {
    const out = new Float32Array(to.length);
    for (let i = 0; i < to.length; i++) out[i] = to[i]! - from[i]!;
    return new THREE.BufferAttribute(out, 3);
  };
  geometry.morphAttributes.position = later.map((f) => delta(first.positions, f.positions));
  geometry.morphAttributes.normal = later.map((f) => delta(first.normals, f.normals));
  geometry.morphTargetsRelative = true;
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0xc9b28f }));
  mesh.name = MESH_NODE;
  mesh.updateMorphTargets();
  // weights: at frame k (k >= 1) target k - 1 is 1 and the others 0; at the first frame all 0
  const values: number[] = [];
  frames.forEach((_, k) => later.forEach((__, target) => values.push(target === k - 1 ? 1 : 0)));
  const track = new THREE.NumberKeyframeTrack(`${MESH_NODE}.morphTargetInfluences`, frames.map((f) => f.timeSec), values);
  const clip = new THREE.AnimationClip(name, frames[frames.length - 1]!.timeSec, [track]);
  const scene = new THREE.Scene();
  scene.add(mesh);
  const result = await new GLTFExporter().parseAsync(scene, { binary: true, animations: [clip] });
  geometry.dispose();
  return result as ArrayBuffer;
}

/**
 * What three.js plays from such a file at `timeSec`: the file read with GLTFLoader, its first
 * animation run by an AnimationMixer to that time, the mesh's positions with the morph
 * weights applied (as the GPU would draw them).
 */
export async function playedPositions(glb: ArrayBuffer, timeSec: number): Promise<Float32Array> {
  const gltf = await new GLTFLoader().parseAsync(glb, '');
  let mesh: THREE.Mesh | null = null;
  gltf.scene.traverse((node) => { if (!mesh && (node as THREE.Mesh).isMesh) mesh = node as THREE.Mesh; });
  if (!mesh) throw new Error('the file has no mesh');
  const found = mesh as THREE.Mesh;
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const clip = gltf.animations[0];
  if (!clip) throw new Error('the file has no animation');
  mixer.clipAction(clip).play();
  mixer.setTime(timeSec);
  const geometry = found.geometry;
  const base = geometry.getAttribute('position');
  const targets = geometry.morphAttributes.position ?? [];
  const weights = found.morphTargetInfluences ?? [];
  const out = Float32Array.from(base.array as ArrayLike<number>);
  targets.forEach((target, t) => {
    const w = weights[t] ?? 0;
    if (w === 0) return;
    const d = target.array as ArrayLike<number>;
    for (let i = 0; i < out.length; i++) out[i]! += w * d[i]!;
  });
  return out;
}
