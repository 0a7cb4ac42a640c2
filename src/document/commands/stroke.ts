import { evaluateStroke } from '../evaluate/stroke';
import { nextId, type Id } from '../ids';
import { pathKeys } from '../sample';
import { strokeSchema, type Project, type SmoothingDoc, type StrokeDoc, type Vec3 } from '../schema/index';
import { MIN_KEY_TIME_GAP_SEC } from './path';
import { updateRecord } from './records';

/** What a new drawing is smoothed with: four passes of the chapter's (1/4, 1/2, 1/4) averaging. */
export const DEFAULT_SMOOTHING: SmoothingDoc = { method: 'average', kernel: 'gaussian', width: 0.5, iterations: 4, ends: 'parabolic' };

/** The project with a stroke's change, or the reason it is refused (in words, naming the field). */
export type StrokeResult = { project: Project; strokeId: Id } | { refusal: string };

/** The newest stroke drawn for path `pathId`, if any. */
export function strokeOfPath(project: Project, pathId: Id): StrokeDoc | null {
  const strokes = Object.values(project.strokes).filter((s) => s.pathId === pathId);
  return strokes.sort((a, b) => Number(a.id.slice(1)) - Number(b.id.slice(1)))[strokes.length - 1] ?? null;
}

/**
 * A path drawn by hand for path `pathId`: the pointer's points (3 numbers each) and times,
 * kept as drawn (a drawing before it for the same path is let go), smoothed as a new
 * drawing is (DEFAULT_SMOOTHING, a tolerance of 1 % of its size, the smoothing a thirtieth
 * of its length wide) and the path's keys fitted to it.
 */
export function drawPath(project: Project, pathId: Id, points: readonly number[], timesSec: readonly number[]): StrokeResult {
  if (!project.paths[pathId]) return { refusal: `there is no path "${pathId}" to draw` };
  let length = 0, size = 0;
  for (let i = 3; i < points.length; i += 3) length += Math.hypot(points[i]! - points[i - 3]!, points[i + 1]! - points[i - 2]!, points[i + 2]! - points[i - 1]!);
  for (let c = 0; c < 3; c++) {
    const xs = points.filter((_, i) => i % 3 === c);
    size = Math.max(size, Math.max(...xs) - Math.min(...xs));
  }
  if (!(length > 0)) return { refusal: 'the drawing has no length: drag across the view to draw' };
  const strokeId = nextId('s', Object.keys(project.strokes));
  const round = (x: number) => Math.round(x * 1e4) / 1e4;
  const stroke: StrokeDoc = {
    id: strokeId, name: 'Drawn path', pathId, points: points.map((x) => Math.round(x * 1e6) / 1e6), timesSec: timesSec.map((t) => Math.round(t * 1e4) / 1e4),
    smoothing: { ...DEFAULT_SMOOTHING, width: round(Math.max(1e-3, length / 30)) }, tolerance: round(Math.max(1e-3, size / 100)), speedFromDrawing: false,
  };
  const checked = strokeSchema.safeParse(stroke);
  if (!checked.success) return { refusal: refusalOf(checked.error.issues) };
  const others = Object.fromEntries(Object.entries(project.strokes).filter(([, s]) => s.pathId !== pathId));
  return applyStroke({ ...project, strokes: { ...others, [strokeId]: checked.data } }, strokeId);
}

/**
 * Changes how stroke `strokeId` is smoothed and fitted (its smoothing, tolerance, or whether
 * its keys take the drawing's times) and fits its path again: one change of both.
 */
export function updateStroke(project: Project, strokeId: Id, change: { smoothing?: Partial<SmoothingDoc>; tolerance?: number; speedFromDrawing?: boolean }): StrokeResult {
  const stroke = project.strokes[strokeId];
  if (!stroke) return { refusal: `there is no drawn path "${strokeId}"` };
  const next = { ...stroke, ...change, smoothing: { ...stroke.smoothing, ...change.smoothing } };
  const checked = strokeSchema.safeParse(next);
  if (!checked.success) return { refusal: refusalOf(checked.error.issues) };
  return applyStroke(updateRecord(project, 'strokes', strokeId, () => checked.data), strokeId);
}

/**
 * The stroke's path made of the keys fitted to its smoothed points (new keys, open, of the
 * fitted kind: the path's own where the engine fits it, else Catmull-Rom). With the speed
 * from the drawing, each key takes the time the pen passed it, scaled to the shot, and the
 * objects on the path move by key times.
 */
export function applyStroke(project: Project, strokeId: Id): StrokeResult {
  const stroke = project.strokes[strokeId];
  const path = stroke ? project.paths[stroke.pathId] : undefined;
  if (!stroke || !path) return { refusal: `there is no drawn path "${strokeId}"` };
  const result = evaluateStroke(stroke, path.kind, path.parameterization);
  if (!result.fit) return { refusal: result.error ?? 'the drawing could not be fitted' };
  const fit = result.fit;
  const keys = pathKeys(fit.keys.map((k) => [k[0]!, k[1]!, k[2]!].map((x) => Math.round(x * 1e6) / 1e6) as Vec3));
  if (stroke.speedFromDrawing && fit.keyTimes) {
    const last = fit.keyTimes[fit.keyTimes.length - 1]!;
    let previous = -Infinity;
    keys.forEach((key, j) => {
      // the pen's time at the key, scaled to the shot; never closer than the editor's smallest gap
      const at = last > 0 ? (fit.keyTimes![j]! / last) * project.durationSec : (j / Math.max(1, keys.length - 1)) * project.durationSec;
      key.timeSec = Math.max(Math.round(at * 1e4) / 1e4, previous + MIN_KEY_TIME_GAP_SEC);
      previous = key.timeSec;
    });
  }
  let next = updateRecord(project, 'paths', path.id, (p) => ({ ...p, kind: result.kind, closed: false, keys }));
  if (stroke.speedFromDrawing) {
    for (const object of Object.values(next.objects)) {
      if (object.pathId === path.id && object.timing.mode !== 'key-times') next = updateRecord(next, 'objects', object.id, (o) => ({ ...o, timing: { ...o.timing, mode: 'key-times' } }));
    }
  }
  return { project: next, strokeId };
}

/** The first issue as the Smooth panel names its fields (width, passes, tolerance), not the schema's paths. */
function refusalOf(issues: ReadonlyArray<{ path: PropertyKey[]; message: string }>): string {
  const issue = issues[0]!;
  const names: Record<string, string> = { iterations: 'passes', timesSec: 'the drawing\'s times', points: 'the drawing' };
  const field = issue.path.filter((p) => p !== 'smoothing' && typeof p !== 'number').map(String).pop() ?? 'value';
  return `${names[field] ?? field} ${issue.message}`;
}
