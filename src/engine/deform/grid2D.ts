/**
 * 2D grid deformation (Burtnyk and Wein; the chapter's "2D grid-based deforming"): a grid,
 * at rest aligned with the axes, is laid over the object; the user moves the grid's points;
 * each vertex of the object is relocated in the distorted grid by bilinear interpolation
 * relative to the cell of the grid it lies in.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireOut } from '../mesh';
import { requireFinite, requireInteger } from '../validate';

/** The largest number of cells a side (a grid is for hand editing). */
const MAX_DIVISIONS = 4096;
/**
 * How far past the grid's edge (in cells) a point still counts as on it: a point computed as
 * origin + size lands an ulp outside as often as inside, and belongs to the edge cell.
 */
const EDGE = 1e-9;

/**
 * A grid of nx by ny cells over [origin, origin + size]; restPoints holds its (nx+1)(ny+1)
 * points at rest, 2 numbers each, point (i, j) at index j (nx + 1) + i, i along x.
 */
export interface Grid2D {
  readonly origin: readonly [number, number];
  readonly size: readonly [number, number];
  readonly divisions: readonly [nx: number, ny: number];
  readonly restPoints: Float64Array;
}

export interface Grid2DOptions {
  origin: [number, number];
  size: [number, number];
  divisions: [number, number];
}

function requirePair(value: unknown, field: string): readonly [number, number] {
  if (!Array.isArray(value) || value.length !== 2) throw new InvalidInputError(field, 'must be 2 numbers [x, y]');
  return [requireFinite(value[0], `${field}[0]`), requireFinite(value[1], `${field}[1]`)];
}

/**
 * A rest grid: point (i, j) at origin + (i size_x / nx, j size_y / ny). Both sizes must be
 * positive (a cell of zero width has no inside to interpolate in), both divisions whole
 * numbers from 1 to 4096.
 */
export function createGrid2D(options: Grid2DOptions): Grid2D {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { origin, size, divisions }');
  const origin = requirePair(options.origin, 'origin');
  const size = requirePair(options.size, 'size');
  for (let a = 0; a < 2; a++) {
    if (!(size[a]! > 0)) throw new InvalidInputError(`size[${a}]`, `must be greater than 0, got ${size[a]}`, 'zero-length');
  }
  if (!Array.isArray(options.divisions) || options.divisions.length !== 2) {
    throw new InvalidInputError('divisions', 'must be 2 whole numbers [nx, ny]');
  }
  const nx = requireInteger(options.divisions[0], 1, MAX_DIVISIONS, 'divisions[0]');
  const ny = requireInteger(options.divisions[1], 1, MAX_DIVISIONS, 'divisions[1]');
  const restPoints = new Float64Array((nx + 1) * (ny + 1) * 2);
  for (let j = 0; j <= ny; j++) {
    for (let i = 0; i <= nx; i++) {
      const o = 2 * (j * (nx + 1) + i);
      // the last point of a row lands exactly on origin + size
      restPoints[o] = origin[0]! + (size[0]! * i) / nx;
      restPoints[o + 1] = origin[1]! + (size[1]! * j) / ny;
    }
  }
  return { origin, size, divisions: [nx, ny], restPoints };
}

function requireGrid(grid: Grid2D): void {
  if (!grid || typeof grid !== 'object' || !Array.isArray(grid.divisions) || !(grid.restPoints instanceof Float64Array)) {
    throw new InvalidInputError('grid', 'must be a grid made by createGrid2D');
  }
  const [nx, ny] = grid.divisions;
  if (grid.restPoints.length !== (nx + 1) * (ny + 1) * 2 || !(grid.size[0] > 0 && grid.size[1] > 0)) {
    throw new InvalidInputError('grid', 'must be a grid made by createGrid2D (its sizes positive, (nx+1)(ny+1) rest points)');
  }
}

function requireGridPoints(grid: Grid2D, gridPoints: Float64Array): void {
  const count = requireFlatPoints(gridPoints, 2, 'gridPoints');
  if (count * 2 !== grid.restPoints.length) {
    throw new InvalidInputError('gridPoints', `must have the grid's ${grid.restPoints.length / 2} points, got ${count}`);
  }
}

/**
 * The grid step on points stored `stride` numbers apart (2: 2D points; 3: x, y of 3D points,
 * z left as it is). Reads each point before writing it, so out may be src.
 */
export function deformByGridInto(grid: Grid2D, gridPoints: Float64Array, src: Float64Array, stride: number, out: Float64Array): Float64Array {
  const [nx, ny] = grid.divisions;
  const ox = grid.origin[0], oy = grid.origin[1];
  // cells a unit of x and of y: u = (x - ox) nx / size_x runs 0..nx over the grid
  const ux = nx / grid.size[0], vy = ny / grid.size[1];
  const row = 2 * (nx + 1);
  const g = gridPoints;
  for (let o = 0; o < src.length; o += stride) {
    const x = src[o]!, y = src[o + 1]!;
    const u = (x - ox) * ux, v = (y - oy) * vy;
    if (u >= -EDGE && u <= nx + EDGE && v >= -EDGE && v <= ny + EDGE) {
      // the cell: i = floor(u) (u | 0, which takes the -EDGE slack to 0 as well), except on
      // the far edge, which belongs to the last cell
      const i = u < nx ? u | 0 : nx - 1;
      const j = v < ny ? v | 0 : ny - 1;
      const s = u - i, t = v - j;
      const c = 2 * j * (nx + 1) + 2 * i;   // corner (i, j); (i+1, j) at c + 2, (i, j+1) at c + row
      // bilinear in the moved cell: (1-s)(1-t) P_ij + s (1-t) P_i+1,j + (1-s) t P_i,j+1 + s t P_i+1,j+1
      const w00 = (1 - s) * (1 - t), w10 = s * (1 - t), w01 = (1 - s) * t, w11 = s * t;
      out[o] = w00 * g[c]! + w10 * g[c + 2]! + w01 * g[c + row]! + w11 * g[c + row + 2]!;
      out[o + 1] = w00 * g[c + 1]! + w10 * g[c + 3]! + w01 * g[c + row + 1]! + w11 * g[c + row + 3]!;
    } else {
      out[o] = x;
      out[o + 1] = y;
    }
    if (stride === 3) out[o + 2] = src[o + 2]!;
  }
  return out;
}

/**
 * Each point (2 numbers) relocated by the moved grid: bilinear coordinates (s, t) in its
 * rest cell, then the same (s, t) in the same cell of `gridPoints` (the moved grid, laid out
 * as restPoints). Points on the grid's outer edge are inside (to 1e-9 of a cell, for
 * rounding); points outside the grid stay where they are. out may be points.
 */
export function deformByGrid2D(grid: Grid2D, gridPoints: Float64Array, points: Float64Array, out: Float64Array): Float64Array {
  requireGrid(grid);
  requireGridPoints(grid, gridPoints);
  requireFlatPoints(points, 2, 'points');
  requireOut(out, points.length);
  return deformByGridInto(grid, gridPoints, points, 2, out);
}

/** Checks for the 3D adapter (deformer.ts): the grid and its moved points. */
export function requireGridAndPoints(grid: Grid2D, gridPoints: Float64Array): void {
  requireGrid(grid);
  requireGridPoints(grid, gridPoints);
}
