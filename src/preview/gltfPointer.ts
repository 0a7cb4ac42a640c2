import * as THREE from 'three';
import type { GLTFLoaderPlugin, GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { GltfSampler } from '../engine/index';

/**
 * KHR_animation_pointer (Khronos, ratified 2024): an animation channel that targets any
 * animatable property of the glTF object model by a JSON pointer, such as a camera's
 * `/cameras/0/perspective/yfov`. three's GLTFLoader leaves these channels out (it points to
 * a plugin of Needle's), so here are the two halves the editor needs: writing a scalar
 * channel into a glTF the exporter made, and a loader plugin that reads yfov channels back as
 * a `fov` track (degrees, as PerspectiveCamera has it) on the camera's node.
 */
export const ANIMATION_POINTER = 'KHR_animation_pointer';

interface GltfJson {
  buffers: Array<{ uri?: string; byteLength: number }>;
  bufferViews: Array<{ buffer: number; byteOffset: number; byteLength: number }>;
  accessors: Array<Record<string, unknown>>;
  animations?: Array<{ name?: string; samplers: Array<Record<string, unknown>>; channels: Array<Record<string, unknown>> }>;
  extensionsUsed?: string[];
}

const DATA_URI = /^data:application\/(octet-stream|gltf-buffer);base64,/;

/**
 * Adds a channel animating the number at `pointer` with `sampler` (its output multiplied by
 * `scale`: degrees to radians) to animation 0 of `gltf`, whose one buffer is embedded as a
 * data URI (as GLTFExporter writes it); returns `gltf`.
 */
export function addPointerChannel(gltf: GltfJson, pointer: string, sampler: GltfSampler, scale = 1): GltfJson {
  const buffer = gltf.buffers[0];
  if (!buffer?.uri || !DATA_URI.test(buffer.uri)) throw new Error('the glTF has no embedded buffer to add the animation to');
  const old = Uint8Array.from(atob(buffer.uri.replace(DATA_URI, '')), (c) => c.charCodeAt(0));
  const start = Math.ceil(old.length / 4) * 4;
  const output = Float32Array.from(sampler.output, (v) => v * scale);
  const bytes = new Uint8Array(start + sampler.input.byteLength + output.byteLength);
  bytes.set(old);
  bytes.set(new Uint8Array(sampler.input.buffer, sampler.input.byteOffset, sampler.input.byteLength), start);
  bytes.set(new Uint8Array(output.buffer), start + sampler.input.byteLength);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  buffer.uri = `data:application/octet-stream;base64,${btoa(binary)}`;
  buffer.byteLength = bytes.length;
  const view = (byteOffset: number, byteLength: number) => gltf.bufferViews.push({ buffer: 0, byteOffset, byteLength }) - 1;
  const inputView = view(start, sampler.input.byteLength), outputView = view(start + sampler.input.byteLength, output.byteLength);
  const input = gltf.accessors.push({
    bufferView: inputView, componentType: 5126, count: sampler.input.length, type: 'SCALAR',
    min: [sampler.input[0]], max: [sampler.input[sampler.input.length - 1]],
  }) - 1;
  const values = gltf.accessors.push({ bufferView: outputView, componentType: 5126, count: output.length, type: 'SCALAR' }) - 1;
  gltf.animations ??= [];
  const animation = gltf.animations[0] ?? (gltf.animations[0] = { name: 'animation', samplers: [], channels: [] });
  const index = animation.samplers.push({ input, output: values, interpolation: sampler.interpolation }) - 1;
  animation.channels.push({ sampler: index, target: { path: 'pointer', extensions: { [ANIMATION_POINTER]: { pointer } } } });
  gltf.extensionsUsed = [...new Set([...(gltf.extensionsUsed ?? []), ANIMATION_POINTER])];
  return gltf;
}

/**
 * glTF's cubic spline (specification, Appendix C) of a scalar over [in-tangent, value,
 * out-tangent] a key, tangents in value per second; at and beyond the keys, the key's value.
 */
class CubicSplineInterpolant extends THREE.Interpolant {
  override copySampleValue_(index: number): THREE.TypedArray {
    this.resultBuffer[0] = this.sampleValues[index * 3 + 1]!;
    return this.resultBuffer;
  }

  override interpolate_(i1: number, t0: number, t: number, t1: number): THREE.TypedArray {
    const out = this.resultBuffer, values = this.sampleValues;
    const td = t1 - t0, s = (t - t0) / td, s2 = s * s, s3 = s2 * s;
    const v0 = values[(i1 - 1) * 3 + 1]!, b0 = values[(i1 - 1) * 3 + 2]!, a1 = values[i1 * 3]!, v1 = values[i1 * 3 + 1]!;
    out[0] = (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 + td * (s3 - s2) * a1;
    return out;
  }
}

/** A track of glTF's CUBICSPLINE layout (three values a key), played by the cubic above, as GLTFLoader makes its own. */
function cubicSplineTrack(name: string, times: Float32Array, values: Float32Array): THREE.NumberKeyframeTrack {
  const track = new THREE.NumberKeyframeTrack(name, times, values);
  const factory = Object.assign(
    (result?: THREE.TypedArray) => new CubicSplineInterpolant(track.times, track.values, 1, result ?? new Float32Array(1)),
    { isInterpolantFactoryMethodGLTFCubicSpline: true },
  );
  (track as unknown as { createInterpolant: typeof factory }).createInterpolant = factory;
  return track;
}

/** The loader plugin: yfov pointer channels become `fov` tracks on their camera's node, in degrees. */
export class AnimationPointerPlugin implements GLTFLoaderPlugin {
  readonly name = ANIMATION_POINTER;
  constructor(private readonly parser: GLTFParser) {}

  async loadAnimation(index: number): Promise<THREE.AnimationClip> {
    const parser = this.parser;
    // the channels on nodes as three reads them, then ours
    const clip = await (Object.getPrototypeOf(parser) as { loadAnimation(i: number): Promise<THREE.AnimationClip> }).loadAnimation.call(parser, index);
    const def = parser.json.animations[index] as NonNullable<GltfJson['animations']>[number];
    for (const channel of def.channels) {
      const target = channel.target as { path?: string; extensions?: Record<string, { pointer?: string }> };
      const match = target.path === 'pointer' ? /^\/cameras\/(\d+)\/perspective\/yfov$/.exec(target.extensions?.[ANIMATION_POINTER]?.pointer ?? '') : null;
      if (!match) continue;
      const cameraIndex = Number(match[1]);
      const nodeIndex = (parser.json.nodes as Array<{ camera?: number }>).findIndex((n) => n.camera === cameraIndex);
      if (nodeIndex < 0) continue;
      const sampler = def.samplers[channel.sampler as number] as { input: number; output: number; interpolation?: string };
      const [node, input, output] = await Promise.all([
        parser.getDependency('node', nodeIndex) as Promise<THREE.Object3D>,
        parser.getDependency('accessor', sampler.input) as Promise<THREE.BufferAttribute>,
        parser.getDependency('accessor', sampler.output) as Promise<THREE.BufferAttribute>,
      ]);
      const degrees = Float32Array.from(output.array as Float32Array, (v) => THREE.MathUtils.radToDeg(v));
      const times = Float32Array.from(input.array as Float32Array);
      const name = `${node.uuid}.fov`;
      if (sampler.interpolation === 'CUBICSPLINE') {
        clip.tracks.push(cubicSplineTrack(name, times, degrees));
      } else {
        const track = new THREE.NumberKeyframeTrack(name, times, degrees);
        if (sampler.interpolation === 'STEP') track.setInterpolation(THREE.InterpolateDiscrete);
        clip.tracks.push(track);
      }
    }
    clip.resetDuration();
    return clip;
  }
}
