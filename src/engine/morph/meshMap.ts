/**
 * Where warpImageByMesh takes each point of its output from: the two passes' maps composed
 * and inverted at any continuous point, not only on pixel boundaries. The y pass's column at x
 * maps output y to the intermediate image's y' (the horizontal curves' crossings with the
 * column, joined by the uniform Catmull-Rom curve through them, as pass() does for a scan
 * line); the x pass's row at y' maps x to the input's x''. So (x'', y') is the point whose
 * content the warp puts at (x, y). A renderer that samples the image there (the GPU's textured
 * mesh, morphGl.ts) draws the same warp as the CPU's passes wherever the map is locally a
 * translation; where it scales, the passes average by area and a point sample does not.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints } from '../mesh';
import { crCoefficients, crossLine, cubicAt, passCurves, requireGridSize, requireMeshGrid, solveCubic } from './mesh';

/** Scratch for one line's crossings (input and output, interleaved), its curves, the segment search (grown as needed). */
let cross = new Float64Array(0), lc = new Float64Array(8), seg = new Int32Array(0);

/**
 * One line of one pass at `at` (a coordinate across the lines): where each of the C curves
 * (E segments each, as passCurves lays them) crosses it (crossLine), then the input position
 * of output position `value` along it.
 */
function lineMap(curves: Float64Array, C: number, E: number, at: number, value: number): number {
  seg.fill(0, 0, C);
  crossLine(curves, C, E, at, seg, cross, 0);
  // the segment whose output span holds value (the last one whose start is at or before it, as pass() walks)
  let k = 0;
  while (k < C - 2 && cross[2 * k + 3]! <= value) k++;
  crCoefficients(cross, 1, 2, C - 1, k, lc, 0);
  crCoefficients(cross, 0, 2, C - 1, k, lc, 4);
  return cubicAt(lc, 4, solveCubic(lc, 0, value));
}

/**
 * For each output point (x, y) of `points` (2 numbers a point), the point of the input that
 * warpImageByMesh(image, from, to, grid) moves there, written to `out` (same length; may be
 * `points`) and returned. Grids as requireMeshGrid checks them over a width x height image.
 */
export function meshSourcePoints(from: Float64Array, to: Float64Array, grid: [cols: number, rows: number], width: number, height: number,
                                 points: Float64Array, out: Float64Array): Float64Array {
  const [cols, rows] = requireGridSize(grid);
  requireMeshGrid(from, grid, width, height, 'from');
  requireMeshGrid(to, grid, width, height, 'to');
  requireFlatPoints(points, 2, 'points');
  if (!(out instanceof Float64Array) || out.length !== points.length) throw new InvalidInputError('out', `must be a Float64Array of ${points.length} numbers`);
  const C = Math.max(cols, rows) + 1;
  if (seg.length < C) { cross = new Float64Array(2 * C); seg = new Int32Array(C); }
  const { v, h } = passCurves(from, to, cols, rows);
  for (let k = 0; k < points.length; k += 2) {
    const x = points[k]!, y = points[k + 1]!;
    // the y pass's column at x (curves across it: the horizontal ones), then the x pass's row at y'
    const yMid = lineMap(h, rows + 1, cols, x, y);
    out[k] = lineMap(v, cols + 1, rows, yMid, x);
    out[k + 1] = yMid;
  }
  return out;
}
