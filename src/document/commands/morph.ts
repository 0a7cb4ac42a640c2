import { uniformMeshGrid } from '../../engine/index';
import { nextId, type Id } from '../ids';
import { morphSchema, type MorphDoc, type MorphImageSource, type Project } from '../schema/index';
import { editChecked, orKeep, type CheckedEdit } from './records';

/**
 * Edits of image morphs. Every edit is checked by the schema; a refused one is said in words
 * and leaves the project as it was. Grid points and line ends are in the morph's working
 * pixels (width x height).
 */
export type MorphResult = CheckedEdit;

/** Which picture: A (t = 0) or B (t = 1). */
export type MorphSide = 'a' | 'b';

/** The least gap kept between neighbouring grid points (pixels), so a grid never folds. */
export const GRID_GAP = 2;

function checked(project: Project, morph: MorphDoc): MorphResult {
  const result = morphSchema.safeParse(morph);
  if (!result.success) {
    const issue = result.error.issues[0]!;
    const [first, index, end] = issue.path;
    const where = first === 'lines' && typeof index === 'number' ? `line pair ${index + 1}${end === 'a' ? ' on A' : end === 'b' ? ' on B' : ''}` : issue.path.map(String).join('.') || 'morph';
    return { refusal: `${where} ${issue.message}` };
  }
  return { project: { ...project, morphs: { ...project.morphs, [morph.id]: result.data } } };
}

const edit = (project: Project, id: Id, change: (m: MorphDoc) => MorphDoc): MorphResult => editChecked(project, 'morphs', id, 'morph', change, checked);

export interface NewMorph {
  name: string;
  width: number;
  height: number;
  imageA: MorphImageSource;
  imageB: MorphImageSource;
  mode: MorphDoc['mode'];
  cols: number;
  rows: number;
  gridA: number[];
  gridB: number[];
  lines: Array<Pick<MorphDoc['lines'][number], 'a' | 'b'>>;
  /** Key t from 0 at the start to 1 at the end (a morph that plays); else t stays at 1/2. */
  keyT: boolean;
}

/** Adds a morph (ids m1, m2, ...); with keyT, a track keys its t 0 -> 1 over the project's duration. */
export function addMorph(project: Project, spec: NewMorph): { project: Project; morphId: Id } {
  const morphId = nextId('m', Object.keys(project.morphs));
  const lines = spec.lines.map((l, i) => ({ id: `l${i + 1}`, a: l.a, b: l.b }));
  const morph: MorphDoc = {
    id: morphId, name: spec.name, width: spec.width, height: spec.height, imageA: spec.imageA, imageB: spec.imageB, mode: spec.mode,
    cols: spec.cols, rows: spec.rows, gridA: spec.gridA, gridB: spec.gridB, lines, a: 4, b: 1.5, p: 0.5, t: 0.5, dissolve: 'linear',
  };
  const result = checked(project, morph);
  if ('refusal' in result) throw new Error(`addMorph: ${result.refusal}`);
  let next = result.project;
  if (spec.keyT) {
    const trackId = nextId('a', Object.keys(next.tracks));
    const key = (id: string, timeSec: number, value: number) => ({ id, timeSec, value, interpolation: 'linear' as const, handleType: 'vector' as const, inHandle: null, outHandle: null });
    next = { ...next, tracks: { ...next.tracks, [trackId]: { id: trackId, target: { collection: 'morphs', recordId: morphId, field: 't' }, keys: [key('a1', 0, 0), key('a2', next.durationSec, 1)] } } };
  }
  return { project: next, morphId };
}

const scaled = (values: readonly number[], sx: number, sy: number) => values.map((v, k) => (k % 2 === 0 ? v * sx : v * sy));

/**
 * Puts `source` as picture A or B. A new A of other proportions changes the working size to
 * `size` (A's, fitted in MAX_MORPH_SIDE), and grids and lines are scaled with it, so they stay
 * over the same parts of the pictures.
 */
export function setMorphImage(project: Project, id: Id, side: MorphSide, source: MorphImageSource, size?: readonly [number, number]): MorphResult {
  return edit(project, id, (m) => {
    const next = side === 'a' ? { ...m, imageA: source } : { ...m, imageB: source };
    if (!size || (size[0] === m.width && size[1] === m.height)) return next;
    const sx = size[0] / m.width, sy = size[1] / m.height;
    // the border stays exactly on the border (scaling could round it off)
    const fit = (g: number[]) => scaled(g, sx, sy).map((v, k) => {
      const old = g[k]!, whole = k % 2 === 0 ? m.width : m.height, now = k % 2 === 0 ? size[0] : size[1];
      return old === 0 ? 0 : old === whole ? now : v;
    });
    const line = (l: MorphDoc['lines'][number]['a']) => [[l[0][0] * sx, l[0][1] * sy], [l[1][0] * sx, l[1][1] * sy]] as typeof l;
    return {
      ...next, width: size[0], height: size[1], gridA: fit(m.gridA), gridB: fit(m.gridB),
      lines: m.lines.map((l) => ({ ...l, a: line(l.a), b: line(l.b) })), a: m.a * Math.sqrt(sx * sy),
    };
  });
}

/** Mesh or feature lines. */
export function setMorphMode(project: Project, id: Id, mode: MorphDoc['mode']): MorphResult {
  return edit(project, id, (m) => (m.mode === mode ? m : { ...m, mode }));
}

/** A new grid size: both grids start again evenly spaced (the points dragged so far go, and their keys; undo brings them back). */
export function setMorphGridSize(project: Project, id: Id, cols: number, rows: number): MorphResult {
  const m = project.morphs[id];
  if (m && (m.cols !== cols || m.rows !== rows)) project = dropMorphTracks(project, id, (f) => /^grid[AB]\./.test(f));
  return edit(project, id, (m) => {
    if (!Number.isInteger(cols) || !Number.isInteger(rows) || cols < 1 || rows < 1) return { ...m, cols, rows };
    if (m.cols === cols && m.rows === rows) return m;
    const grid = Array.from(uniformMeshGrid([cols, rows], m.width, m.height));
    return { ...m, cols, rows, gridA: grid, gridB: grid.slice() };
  });
}

/**
 * Where grid point (i, j) of picture `side` goes when moved towards (x, y): a border point
 * slides along its border (a corner stays), and every point stays GRID_GAP inside its
 * neighbours along its row and its column, so the grid stays one the warp takes. Null when
 * there is no such point or it stays where it is.
 */
export function clampMorphGridPoint(m: MorphDoc, side: MorphSide, i: number, j: number, x: number, y: number): [number, number] | null {
  if (i < 0 || j < 0 || i > m.cols || j > m.rows || !Number.isFinite(x) || !Number.isFinite(y)) return null;
  const grid = side === 'a' ? m.gridA : m.gridB, nx = m.cols + 1, k = 2 * (j * nx + i);
  const xOf = (ii: number) => grid[2 * (j * nx + ii)]!, yOf = (jj: number) => grid[2 * (jj * nx + i) + 1]!;
  const nx0 = i === 0 ? 0 : i === m.cols ? m.width : Math.min(xOf(i + 1) - GRID_GAP, Math.max(xOf(i - 1) + GRID_GAP, x));
  const ny0 = j === 0 ? 0 : j === m.rows ? m.height : Math.min(yOf(j + 1) - GRID_GAP, Math.max(yOf(j - 1) + GRID_GAP, y));
  return grid[k] === nx0 && grid[k + 1] === ny0 ? null : [nx0, ny0];
}

/** Grid point (i, j) of picture `side` moved towards (x, y) as clampMorphGridPoint has it; the project (unchanged when there is no such point). */
export function moveMorphGridPoint(project: Project, id: Id, side: MorphSide, i: number, j: number, x: number, y: number): Project {
  const m = project.morphs[id];
  const moved = m ? clampMorphGridPoint(m, side, i, j, x, y) : null;
  if (!m || !moved) return project;
  const grid = (side === 'a' ? m.gridA : m.gridB).slice(), k = 2 * (j * (m.cols + 1) + i);
  grid[k] = moved[0]; grid[k + 1] = moved[1];
  return orKeep(project, edit(project, id, (mm) => (side === 'a' ? { ...mm, gridA: grid } : { ...mm, gridB: grid })));
}

/** The project without the morph's tracks whose field `keep` refuses (its grid's when the grid starts again, a line pair's when it goes). */
export function dropMorphTracks(project: Project, id: Id, gone: (field: string) => boolean): Project {
  const ids = Object.values(project.tracks).filter((t) => t.target.collection === 'morphs' && t.target.recordId === id && gone(t.target.field)).map((t) => t.id);
  if (ids.length === 0) return project;
  const tracks = { ...project.tracks };
  for (const t of ids) delete tracks[t];
  return { ...project, tracks };
}

type Segment = MorphDoc['lines'][number]['a'];

/** Adds a pair of feature lines, on A and its partner on B; refused in words (a line of no length, too many). */
export function addMorphLinePair(project: Project, id: Id, a: Segment, b: Segment): MorphResult & { lineId?: Id } {
  const m = project.morphs[id];
  if (!m) return { refusal: `there is no morph "${id}"` };
  const lineId = nextId('l', m.lines.map((l) => l.id));
  const result = edit(project, id, (mm) => ({ ...mm, lines: [...mm.lines, { id: lineId, a, b }] }));
  return 'project' in result ? { ...result, lineId } : result;
}

/** An end (p = 0, q = 1) of a line pair's line on `side` moved to `point`; a step that would give the line no length is not taken. */
export function moveMorphLineEnd(project: Project, id: Id, lineId: Id, side: MorphSide, end: 0 | 1, point: readonly [number, number]): Project {
  const m = project.morphs[id];
  const line = m?.lines.find((l) => l.id === lineId);
  if (!m || !line || !Number.isFinite(point[0]) || !Number.isFinite(point[1])) return project;
  const clamp = (v: number, hi: number) => Math.min(hi, Math.max(0, v));
  const segment = line[side].slice() as Segment;
  segment[end] = [clamp(point[0], m.width), clamp(point[1], m.height)];
  return orKeep(project, edit(project, id, (mm) => ({ ...mm, lines: mm.lines.map((l) => (l.id === lineId ? { ...l, [side]: segment } : l)) })));
}

/** Removes a line pair (both its lines, and the keys of their ends). */
export function removeMorphLinePair(project: Project, id: Id, lineId: Id): Project {
  if (!project.morphs[id]?.lines.some((l) => l.id === lineId)) return project;
  const without = dropMorphTracks(project, id, (f) => f.startsWith(`lines.${lineId}.`));
  return orKeep(project, edit(without, id, (m) => ({ ...m, lines: m.lines.filter((l) => l.id !== lineId) })));
}

/** Beier and Neely's a, b, p, the cross-dissolve's ease, the name; refused in words when out of range. */
export function setMorphOptions(project: Project, id: Id, change: Partial<Pick<MorphDoc, 'a' | 'b' | 'p' | 'dissolve' | 'name' | 't'>>): MorphResult {
  return edit(project, id, (m) => ({ ...m, ...change }));
}
