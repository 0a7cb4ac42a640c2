import { z } from 'zod';
import { InvalidInputError, requireMeshGrid } from '../../engine/index';
import { finite, idSchema, refineUniqueIds, unit } from './common';

/** The project's own pictures to morph, drawn in code (document/morphSample.ts), served as public/samples/morph/{name}.png. */
export const MORPH_SAMPLES = ['fox', 'owl'] as const;
export type MorphSample = (typeof MORPH_SAMPLES)[number];
/** The morph's working size: its longest side at most this (a picture opened larger is scaled down to it). */
export const MAX_MORPH_SIDE = 1024;
/** The most feature-line pairs and grid cells a side. */
export const MAX_MORPH_LINES = 64;
export const MAX_MORPH_GRID = 24;
/** A picture kept in the project is at most this many characters of data URL (about 12 MB of file). */
export const MAX_IMAGE_DATA_URL = 16_000_000;
/** How the cross-dissolve runs against the warp's t (its own ease). */
export const DISSOLVE_EASES = ['linear', 'sine', 'cubic', 'late', 'early'] as const;

export const morphImageSchema = z.discriminatedUnion('kind', [
  /** One of the project's procedural pictures, by name. */
  z.object({ kind: z.literal('sample'), sample: z.enum(MORPH_SAMPLES) }),
  /** A picture the user opened, kept in the project as a data URL (so the autosave and a downloaded file hold it). */
  z.object({
    kind: z.literal('embedded'),
    fileName: z.string().max(200),
    // the head only: every edit of the morph is checked, and a picture is megabytes of base64 (a damaged body is
    // found by the browser's decoder, which says so)
    dataUrl: z.string().max(MAX_IMAGE_DATA_URL, 'is too large a picture to keep in the project')
      .refine((url) => /^data:image\/(png|jpeg);base64,[A-Za-z0-9+/]/.test(url.slice(0, 40)), 'must be a PNG or JPEG data URL'),
  }),
]);

const point = z.tuple([finite, finite]);
/** A pair of feature lines: from p to q on image A, and its partner on image B (working pixels). */
export const morphLineSchema = z.object({ id: idSchema, a: z.tuple([point, point]), b: z.tuple([point, point]) });

const side = z.number().int('must be a whole number').min(8).max(MAX_MORPH_SIDE);
const cells = z.number().int('must be a whole number').min(1).max(MAX_MORPH_GRID);

/**
 * An image morph (the chapter's "Morphing"): two pictures brought to one working size
 * (width x height pixels, A's proportions; both are scaled to it when opened), and either a
 * mesh warp (grids gridA over A and gridB over B, (cols+1)(rows+1) points each, 2 numbers a
 * point, row by row, the border points on the border) or Beier and Neely's feature lines with
 * their weights a, b, p. `t` is the warp's place between A (0) and B (1): a number to key over
 * time; the cross-dissolve follows `dissolve`'s ease of t.
 */
export const morphSchema = z.object({
  id: idSchema,
  name: z.string().max(200),
  width: side,
  height: side,
  imageA: morphImageSchema,
  imageB: morphImageSchema,
  mode: z.enum(['mesh', 'features']),
  cols: cells,
  rows: cells,
  gridA: z.array(finite),
  gridB: z.array(finite),
  lines: z.array(morphLineSchema).max(MAX_MORPH_LINES, `must have at most ${MAX_MORPH_LINES} pairs`),
  a: finite.refine((x) => x > 0, 'must be greater than 0'),
  b: finite.refine((x) => x >= 0 && x <= 4, 'must lie in [0, 4]'),
  p: finite.refine((x) => x >= 0 && x <= 2, 'must lie in [0, 2]'),
  t: unit,
  dissolve: z.enum(DISSOLVE_EASES),
}).superRefine((morph, ctx) => {
  refineUniqueIds(morph.lines, ctx, ['lines']);
  for (const name of ['gridA', 'gridB'] as const) {
    try {
      requireMeshGrid(Float64Array.from(morph[name]), [morph.cols, morph.rows], morph.width, morph.height, name);
    } catch (error) {
      if (!(error instanceof InvalidInputError)) throw error;
      ctx.addIssue({ code: 'custom', path: [name], message: error.message.replace(/^\S+\s*/, '') });
    }
  }
  morph.lines.forEach((line, i) => {
    for (const end of ['a', 'b'] as const) {
      const [p, q] = line[end];
      if (p[0] === q[0] && p[1] === q[1]) ctx.addIssue({ code: 'custom', path: ['lines', i, end], message: 'must have a length (its two ends are one point)' });
    }
  });
});

export type MorphImageSource = z.infer<typeof morphImageSchema>;
export type MorphLineDoc = z.infer<typeof morphLineSchema>;
export type MorphDoc = z.infer<typeof morphSchema>;
export type DissolveEase = (typeof DISSOLVE_EASES)[number];
