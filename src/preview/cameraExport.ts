import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { CameraMove } from '../document/index';
import { trackToGltfSampler } from '../engine/index';
import { addPointerChannel, AnimationPointerPlugin } from './gltfPointer';
import { SHOT_ASPECT } from './layers/cameraRig';

/** The camera's node name in exported files. */
export const CAMERA_NODE = 'PathCamera';

/**
 * The camera move as a three.js AnimationClip: its position and orientation sampled on
 * every frame (frame f at f / fps, the last at the end), as tracks on the node CAMERA_NODE,
 * and where the FOV is keyed, its `fov` (degrees) on every frame and at its keys.
 */
export function cameraClip(path: CameraMove, fps: number, name = 'camera move'): THREE.AnimationClip {
  const frames = Math.max(1, Math.round(path.durationSec * fps));
  const times = new Float32Array(frames + 1);
  const positions = new Float32Array((frames + 1) * 3);
  const rotations = new Float32Array((frames + 1) * 4);
  const p = new Float64Array(3), q = new Float64Array(4);
  for (let f = 0; f <= frames; f++) {
    const t = f === frames ? path.durationSec : f / fps;
    times[f] = t;
    positions.set(path.positionAt(t, p), f * 3);
    path.orientationAt(t, q);
    // q and -q are the same turn; keep each frame's sign nearer the last, so importers that
    // blend the numbers (rather than slerp the shorter way) do not swing the camera round
    if (f > 0 && q[0]! * rotations[f * 4 - 4]! + q[1]! * rotations[f * 4 - 3]! + q[2]! * rotations[f * 4 - 2]! + q[3]! * rotations[f * 4 - 1]! < 0) {
      for (let i = 0; i < 4; i++) q[i] = -q[i]!;
    }
    rotations.set(q, f * 4);
  }
  const tracks: THREE.KeyframeTrack[] = [
    new THREE.VectorKeyframeTrack(`${CAMERA_NODE}.position`, times, positions),
    new THREE.QuaternionKeyframeTrack(`${CAMERA_NODE}.quaternion`, times, rotations),
  ];
  if (path.fovTrack) {
    const fovTimes = [...new Set([...times, ...path.fovTrack.keys.map((k) => Math.fround(k.time)).filter((t) => t <= path.durationSec)])].sort((a, b) => a - b);
    tracks.push(new THREE.NumberKeyframeTrack(`${CAMERA_NODE}.fov`, fovTimes, fovTimes.map((t) => path.fovDegAt(t))));
  }
  return new THREE.AnimationClip(name, path.durationSec, tracks);
}

/** The clip as three.js's JSON (AnimationClip.toJSON), to load with AnimationClip.parse. */
export function cameraClipJson(path: CameraMove, fps: number): string {
  const clip = cameraClip(path, fps);
  clip.userData = { node: CAMERA_NODE, fovDeg: path.fovDegAt(0), fps };
  return JSON.stringify(THREE.AnimationClip.toJSON(clip), null, 1);
}

/**
 * A glTF 2.0 file (JSON, buffers embedded) with a perspective camera and its animation; a
 * keyed FOV is a KHR_animation_pointer channel on the camera's yfov, key for key where glTF
 * can hold the track exactly (STEP, LINEAR, CUBICSPLINE: trackToGltfSampler), in radians.
 */
export async function cameraGltf(path: CameraMove, fps: number): Promise<string> {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(path.fovDegAt(0), SHOT_ASPECT, 0.05, 400);
  camera.name = CAMERA_NODE;
  const p = path.positionAt(0, new Float64Array(3)), q = path.orientationAt(0, new Float64Array(4));
  camera.position.set(p[0]!, p[1]!, p[2]!);
  camera.quaternion.set(q[0]!, q[1]!, q[2]!, q[3]!);
  scene.add(camera);
  // the pose only: the exporter writes no camera property's animation (the FOV goes in by pointer)
  const pose = cameraClip({ ...path, fovTrack: null }, fps);
  const result = await new GLTFExporter().parseAsync(scene, { animations: [pose], binary: false }) as unknown as Parameters<typeof addPointerChannel>[0];
  if (path.fovTrack) addPointerChannel(result, '/cameras/0/perspective/yfov', trackToGltfSampler(path.fovTrack, fps), Math.PI / 180);
  return JSON.stringify(result);
}

export interface LoadedCameraMove {
  readonly frames: number;
  readonly durationSec: number;
  readonly first: { position: number[]; quaternion: number[] };
  readonly last: { position: number[]; quaternion: number[] };
  /** The FOV (degrees) an AnimationMixer playing the file gives the camera at a time, or null where it has no FOV animation. */
  fovDegAt(timeSec: number): number | null;
  /** How the file keeps the FOV: its glTF sampler's interpolation, 'sampled' in a clip, or null. */
  readonly fovInterpolation: string | null;
}

/** Reads an exported glTF back with three's GLTFLoader: what a three.js app will get. */
export async function loadCameraGltf(text: string): Promise<LoadedCameraMove> {
  const gltf = await new GLTFLoader().register((parser) => new AnimationPointerPlugin(parser)).parseAsync(text, '');
  const clip = gltf.animations[0];
  if (!clip) throw new Error('the file has no animation');
  const json = JSON.parse(text) as { animations?: Array<{ samplers: Array<{ interpolation?: string }>; channels: Array<{ sampler: number; target: { path: string } }> }> };
  const pointer = json.animations?.[0]?.channels.find((c) => c.target.path === 'pointer');
  const camera = gltf.cameras[0];
  return summarize(clip, pointer ? json.animations![0]!.samplers[pointer.sampler]!.interpolation ?? 'LINEAR' : null,
    camera instanceof THREE.PerspectiveCamera ? { root: gltf.scene, camera } : null);
}

/** Reads an exported AnimationClip JSON back with AnimationClip.parse. */
export function loadCameraClipJson(text: string): LoadedCameraMove {
  const clip = THREE.AnimationClip.parse(JSON.parse(text));
  const camera = new THREE.PerspectiveCamera();
  camera.name = CAMERA_NODE;
  const root = new THREE.Group().add(camera);
  return summarize(clip, clip.tracks.some((t) => t.name.endsWith('.fov')) ? 'sampled' : null, { root, camera });
}

/** What an AnimationMixer makes of the clip on `root`: the camera's fov at a time (played once, held at its end). */
function mixedFov(clip: THREE.AnimationClip, { root, camera }: { root: THREE.Object3D; camera: THREE.PerspectiveCamera }): (timeSec: number) => number {
  const mixer = new THREE.AnimationMixer(root);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  return (timeSec) => {
    mixer.setTime(timeSec);
    return camera.fov;
  };
}

function summarize(clip: THREE.AnimationClip, fovInterpolation: string | null, player: { root: THREE.Object3D; camera: THREE.PerspectiveCamera } | null): LoadedCameraMove {
  const position = clip.tracks.find((t) => t.name.endsWith('.position'));
  const quaternion = clip.tracks.find((t) => t.name.endsWith('.quaternion'));
  if (!position || !quaternion) throw new Error('the animation has no position and quaternion tracks');
  const n = position.times.length;
  const at = (track: THREE.KeyframeTrack, i: number, size: number) => Array.from(track.values.slice(i * size, i * size + size));
  const fovAt = clip.tracks.some((t) => t.name.endsWith('.fov')) && player ? mixedFov(clip, player) : null;
  // read before the mixer moves anything
  const first = { position: at(position, 0, 3), quaternion: at(quaternion, 0, 4) }, last = { position: at(position, n - 1, 3), quaternion: at(quaternion, n - 1, 4) };
  return {
    frames: n,
    durationSec: clip.duration,
    fovDegAt: (timeSec) => (fovAt ? fovAt(timeSec) : null),
    fovInterpolation, first, last,
  };
}
