import { easeCubic, easeLinear, easeSine, type Ease, type FeatureLine, type MorphSetup } from '../../engine/index';
import { withFieldValues } from '../schema/fields';
import type { DissolveEase, MorphDoc, Project } from '../schema/index';
import { trackCurve, tracksOfRecord } from './track';

/**
 * The cross-dissolve's ease of the warp's t (its own curve, the "the cross-dissolve
 * curve its own ease"): linear, sine and cubic ease in and out (the engine's eases), late
 * (t^2: the colours change after the shapes) and early (1 - (1 - t)^2: before them).
 */
export function dissolveEase(name: DissolveEase): Ease {
  switch (name) {
    case 'linear': return easeLinear();
    case 'sine': return easeSine();
    case 'cubic': return easeCubic();
    case 'late': return (t) => t * t;
    case 'early': return (t) => 1 - (1 - t) * (1 - t);
  }
}

/** The morph's record at `timeSec`: every keyed number (t, a, b, p, a grid point's coordinate) as its track has it then. */
export function morphAt(project: Project, morph: MorphDoc, timeSec: number): MorphDoc {
  const tracks = tracksOfRecord(project.tracks, 'morphs', morph.id);
  if (tracks.size === 0) return morph;
  const keyed = withFieldValues(morph, [...tracks].map(([field, track]) => [field, trackCurve(track).evaluate(timeSec)] as const));
  // a curve between keys may overshoot: t stays in [0, 1]
  return keyed.t >= 0 && keyed.t <= 1 ? keyed : { ...keyed, t: Math.min(1, Math.max(0, keyed.t)) };
}

const segment = (s: MorphDoc['lines'][number]['a']): FeatureLine => ({ p: [s[0][0], s[0][1]], q: [s[1][0], s[1][1]] });

/** The engine's setup of a morph record (its mode's grids or lines, in working pixels). */
export function morphSetup(morph: MorphDoc): MorphSetup {
  if (morph.mode === 'mesh') {
    return { kind: 'mesh', grid: [morph.cols, morph.rows], gridA: Float64Array.from(morph.gridA), gridB: Float64Array.from(morph.gridB) };
  }
  return { kind: 'features', linesA: morph.lines.map((l) => segment(l.a)), linesB: morph.lines.map((l) => segment(l.b)), a: morph.a, b: morph.b, p: morph.p };
}

/** What to draw of a morph at a time: the setup, the warp's t and the dissolve's weight of B. */
export interface MorphFrame {
  readonly morph: MorphDoc;
  readonly setup: MorphSetup;
  readonly t: number;
  readonly dissolve: number;
}

/** The morph at `timeSec` (its tracks applied), ready for morphImages(a, b, setup, t, out, { dissolve }) or the GPU. */
export function morphFrameAt(project: Project, morph: MorphDoc, timeSec: number): MorphFrame {
  const now = morphAt(project, morph, timeSec);
  return { morph: now, setup: morphSetup(now), t: now.t, dissolve: Math.min(1, Math.max(0, dissolveEase(now.dissolve)(now.t))) };
}

/** The first morph of the project (the workspace edits one), or undefined. */
export function firstMorph(project: Project): MorphDoc | undefined {
  return Object.values(project.morphs)[0];
}
