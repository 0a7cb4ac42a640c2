// first: zod's code generation is off before any schema is made (see noEval.ts)
import './noEval';
import { z } from 'zod';

export const finite = z.number().refine(Number.isFinite, 'must be a finite number');
/** Scene coordinates stay within a million units: far beyond any shot, far below overflow. */
export const MAX_COORDINATE = 1e6;
export const coordinate = finite.refine((x) => Math.abs(x) <= MAX_COORDINATE, `must lie within ±${MAX_COORDINATE}`);
export const vec3 = z.tuple([coordinate, coordinate, coordinate]);
export const nonZeroVec3 = vec3.refine((v) => Math.hypot(...v) > 0, 'must not be the zero vector');
export const unit = finite.refine((x) => x >= 0 && x <= 1, 'must lie in [0, 1]');
/** A stable id: letters, digits, '-' and '_', at most 64 characters. */
export const idSchema = z.string().regex(/^[A-Za-z0-9_-]{1,64}$/, 'must be an id of letters, digits, - or _');

/** Adds an issue at `path` for each id that appears twice among `items`. */
export function refineUniqueIds(items: ReadonlyArray<{ id: string }>, ctx: z.RefinementCtx, path: (string | number)[]): void {
  const seen = new Set<string>();
  items.forEach((item, i) => {
    if (seen.has(item.id)) ctx.addIssue({ code: 'custom', path: [...path, i, 'id'], message: `repeats the id "${item.id}"` });
    seen.add(item.id);
  });
}

/**
 * A record collection: an object keyed by id whose every value carries that same id
 * (`{ flight: { id: 'flight', ... } }`), so a record can be found by id and still knows it.
 */
export function recordsOf<T extends z.ZodType<{ id: string }>>(record: T) {
  return z.record(idSchema, record).superRefine((records, ctx) => {
    for (const [key, value] of Object.entries(records)) {
      if ((value as { id: string }).id !== key) ctx.addIssue({ code: 'custom', path: [key, 'id'], message: `must equal its key "${key}"` });
    }
  });
}

export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];
