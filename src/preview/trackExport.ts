import * as THREE from 'three';
import { trackCurve, type Project, type TrackDoc } from '../document/index';
import { trackToGltfSampler, tracksToCsv } from '../engine/index';

/** A track's property path for three.js: `f1.scaleMax`, `f1.points[12]` (PropertyBinding's node.property[index]). */
export function bindingName(track: TrackDoc): string {
  const [name, index] = track.target.field.split('.');
  return `${track.target.recordId}.${name}${index === undefined ? '' : `[${index}]`}`;
}

/**
 * The project's tracks as one three.js AnimationClip: a NumberKeyframeTrack a track, exact
 * where three can say it (constant keys as InterpolateDiscrete, linear ones as
 * InterpolateLinear: the engine's glTF sampler's STEP and LINEAR), else the curve sampled on
 * every frame and at its keys, linear between (three has no Bezier in time).
 */
export function tracksClip(project: Project, name: string): THREE.AnimationClip {
  const fps = project.fps;
  const tracks = Object.values(project.tracks).map((track) => {
    const curve = trackCurve(track);
    const sampler = trackToGltfSampler(curve, fps);
    if (sampler.interpolation !== 'CUBICSPLINE') {
      const kind = new THREE.NumberKeyframeTrack(bindingName(track), Array.from(sampler.input), Array.from(sampler.output));
      if (sampler.interpolation === 'STEP') kind.setInterpolation(THREE.InterpolateDiscrete);
      return kind;
    }
    const frames = Math.ceil((curve.endTime - curve.startTime) * fps);
    const times = [...new Set([...Array.from({ length: frames + 1 }, (_, i) => Math.min(curve.endTime, curve.startTime + i / fps)), ...curve.keys.map((k) => k.time)])].sort((a, b) => a - b);
    return new THREE.NumberKeyframeTrack(bindingName(track), times, Array.from(curve.sampleInto(times, new Float64Array(times.length))));
  });
  return new THREE.AnimationClip(name, -1, tracks);
}

/** The clip as three.js saves it (AnimationClip.toJSON), as text. */
export function clipJson(clip: THREE.AnimationClip): string {
  return JSON.stringify(THREE.AnimationClip.toJSON(clip));
}

/**
 * What an AnimationMixer plays from the saved clip at `timeSec`: the clip read back
 * (AnimationClip.parse), bound to stand-ins for the project's records (an object a record,
 * its numbers as properties, its lists as arrays), each track's value then.
 */
export function playedValues(text: string, project: Project, timeSec: number): Map<string, number> {
  const clip = THREE.AnimationClip.parse(JSON.parse(text));
  const root = new THREE.Object3D();
  const stands = new Map<string, THREE.Object3D & Record<string, unknown>>();
  for (const track of Object.values(project.tracks)) {
    const { recordId, field } = track.target;
    if (!stands.has(recordId)) {
      const node = new THREE.Object3D() as THREE.Object3D & Record<string, unknown>;
      node.name = recordId;
      root.add(node);
      stands.set(recordId, node);
    }
    const [name, index] = field.split('.');
    const node = stands.get(recordId)!;
    if (index === undefined) node[name!] = 0;
    else if (!Array.isArray(node[name!])) node[name!] = [];
  }
  const mixer = new THREE.AnimationMixer(root);
  // played once and held at its end, as the engine's tracks hold their last key (not looped)
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  mixer.setTime(timeSec);
  const out = new Map<string, number>();
  for (const track of Object.values(project.tracks)) {
    const [name, index] = track.target.field.split('.');
    const value = stands.get(track.target.recordId)![name!];
    out.set(track.id, index === undefined ? (value as number) : (value as number[])[Number(index)]!);
  }
  return out;
}

/** The tracks sampled on every frame as CSV: a time column, then one a track (named by its record and field). */
export function tracksCsv(project: Project, label: (track: TrackDoc) => string): string {
  const columns = Object.values(project.tracks).map((track) => ({ name: label(track), track: trackCurve(track) }));
  return tracksToCsv(columns, project.fps, { start: 0, end: project.durationSec });
}
