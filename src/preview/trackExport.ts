import * as THREE from 'three';
import { trackCurve, type Project, type TrackDoc } from '../document/index';
import { trackToGltfSampler, tracksToCsv } from '../engine/index';

/**
 * Where a track's number sits on its record's stand-in for three.js: a property, with an index
 * for a list's number (PropertyBinding's `property[index]`: `points[12]`), or a property named
 * by the whole field path (`keys_k3_position_1`) for a number deeper in the record, as
 * PropertyBinding reaches no further.
 */
function propertyOf(field: string): { name: string; index: number | null } {
  const parts = field.split('.');
  if (parts.length === 1) return { name: parts[0]!, index: null };
  if (parts.length === 2 && /^\d+$/.test(parts[1]!)) return { name: parts[0]!, index: Number(parts[1]) };
  return { name: parts.join('_'), index: null };
}

/** The stand-in node of a track's record: its collection and id (`deformers_f1`), as ids are unique within a collection only. */
const nodeOf = (target: TrackDoc['target']) => `${target.collection}_${target.recordId}`;

/** A track's property path for three.js: `deformers_f1.scaleMax`, `deformers_f1.points[12]`, `paths_p1.keys_k3_position_1`. */
export function bindingName(track: TrackDoc): string {
  const { name, index } = propertyOf(track.target.field);
  return `${nodeOf(track.target)}.${name}${index === null ? '' : `[${index}]`}`;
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
    const nodeName = nodeOf(track.target);
    if (!stands.has(nodeName)) {
      const node = new THREE.Object3D() as THREE.Object3D & Record<string, unknown>;
      node.name = nodeName;
      root.add(node);
      stands.set(nodeName, node);
    }
    const { name, index } = propertyOf(track.target.field);
    const node = stands.get(nodeName)!;
    if (index === null) node[name] = 0;
    else if (!Array.isArray(node[name])) node[name] = [];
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
    const { name, index } = propertyOf(track.target.field);
    const value = stands.get(nodeOf(track.target))![name];
    out.set(track.id, index === null ? (value as number) : (value as number[])[index]!);
  }
  return out;
}

/** The tracks sampled on every frame as CSV: a time column, then one a track (named by its record and field). */
export function tracksCsv(project: Project, label: (track: TrackDoc) => string): string {
  const columns = Object.values(project.tracks).map((track) => ({ name: label(track), track: trackCurve(track) }));
  return tracksToCsv(columns, project.fps, { start: 0, end: project.durationSec });
}
