/**
 * A uniform grid over a mesh's triangles for casting many rays (the radial and axial
 * resamplings cast thousands): each triangle listed in every cell its bounding box touches
 * (compressed rows: cell c's triangles are items[start[c] .. start[c + 1])), and a ray walked
 * cell by cell by the 3D DDA of Amanatides and Woo ("A fast voxel traversal algorithm for ray
 * tracing", Eurographics 1987): per axis the t of the next cell boundary (tMax) and the t
 * between boundaries (tDelta), always stepping along the axis whose boundary is nearest.
 * A triangle in several cells is tested in each and its hits merge (castRay's merging), so
 * the crossings found are the brute force's.
 */
import { castRay, HIT_COUNTS, insertHit, intersectTriangle } from './rays';

export interface TriangleGrid {
  readonly triangles: Float64Array;   // prepareTriangles' layout
  readonly min: Float64Array;         // the box's low corner
  readonly size: Float64Array;        // a cell's edge along x, y, z
  readonly resolution: Uint32Array;   // cells along x, y, z
  readonly start: Uint32Array;
  readonly items: Uint32Array;
}

/** Cells along the box's longest side: 2 cbrt(triangles), 1 to 128 (about a few triangles a surface cell). */
function cellsAlong(count: number): number {
  return Math.max(1, Math.min(128, Math.round(2 * Math.cbrt(count))));
}

export function buildTriangleGrid(triangles: Float64Array): TriangleGrid {
  const count = triangles.length / 9;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let o = 0; o < triangles.length; o += 9) {
    for (let d = 0; d < 3; d++) {
      const a = triangles[o + d]!, b = a + triangles[o + 3 + d]!, c = a + triangles[o + 6 + d]!;
      lo[d] = Math.min(lo[d]!, a, b, c); hi[d] = Math.max(hi[d]!, a, b, c);
    }
  }
  if (count === 0) { lo.fill(0); hi.fill(0); }
  const extent = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!, 1e-300);
  const along = cellsAlong(count);
  const min = new Float64Array(3), size = new Float64Array(3), resolution = new Uint32Array(3);
  for (let d = 0; d < 3; d++) {
    // a margin of 1e-9 of the extent so that points on the box's faces fall inside a cell
    const pad = 1e-9 * extent, span = hi[d]! - lo[d]! + 2 * pad;
    resolution[d] = Math.max(1, Math.min(along, Math.round((along * span) / extent)));
    min[d] = lo[d]! - pad;
    size[d] = span / resolution[d]!;
  }
  const rx = resolution[0]!, ry = resolution[1]!, rz = resolution[2]!;
  // a triangle's box widened by 1e-9 of the extent: one touching a cell boundary is listed on both sides,
  // so a ray that rounding walks past the corner of a cell still meets it in the neighbour
  const slack = 1e-9 * extent;
  const cellOf = (v: number, d: number) => Math.max(0, Math.min(resolution[d]! - 1, Math.floor((v - min[d]!) / size[d]!)));
  const ranges = new Int32Array(count * 6);
  const start = new Uint32Array(rx * ry * rz + 1);
  for (let t = 0; t < count; t++) {
    const o = 9 * t;
    for (let d = 0; d < 3; d++) {
      const a = triangles[o + d]!, b = a + triangles[o + 3 + d]!, c = a + triangles[o + 6 + d]!;
      ranges[6 * t + d] = cellOf(Math.min(a, b, c) - slack, d);
      ranges[6 * t + 3 + d] = cellOf(Math.max(a, b, c) + slack, d);
    }
    for (let z = ranges[6 * t + 2]!; z <= ranges[6 * t + 5]!; z++) for (let y = ranges[6 * t + 1]!; y <= ranges[6 * t + 4]!; y++) {
      for (let x = ranges[6 * t]!; x <= ranges[6 * t + 3]!; x++) start[(z * ry + y) * rx + x + 1]++;
    }
  }
  for (let c = 1; c < start.length; c++) start[c] += start[c - 1]!;
  const items = new Uint32Array(start[start.length - 1]!);
  const fill = start.slice(0, start.length - 1);
  for (let t = 0; t < count; t++) {
    for (let z = ranges[6 * t + 2]!; z <= ranges[6 * t + 5]!; z++) for (let y = ranges[6 * t + 1]!; y <= ranges[6 * t + 4]!; y++) {
      for (let x = ranges[6 * t]!; x <= ranges[6 * t + 3]!; x++) items[fill[(z * ry + y) * rx + x]!++] = t;
    }
  }
  return { triangles, min, size, resolution, start, items };
}

/**
 * castRay through the grid: the same crossings (distinct t > minT, hits within `merge` one)
 * found by testing only the triangles of the cells the ray passes through. The ray is clipped
 * to the grid's box by the slab method (Kay and Kajiya 1986) first.
 */
export function castRayGrid(grid: TriangleGrid, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number,
  minT: number, merge: number, hits: Float64Array): number {
  const { min, size, resolution, start, items, triangles } = grid;
  const rx = resolution[0]!, ry = resolution[1]!, rz = resolution[2]!;
  // the slab method: t where the ray enters and leaves the box, per axis then overall
  const span = SLAB;
  span[0] = 0; span[1] = Infinity;
  if (!slab(ox, dx, min[0]!, min[0]! + size[0]! * rx, span) || !slab(oy, dy, min[1]!, min[1]! + size[1]! * ry, span)
    || !slab(oz, dz, min[2]!, min[2]! + size[2]! * rz, span)) return 0;
  const t0 = span[0]!;
  HIT_COUNTS[0] = 0; HIT_COUNTS[1] = 0;
  // the cell the ray starts in, and per axis the step, the t of the next boundary, the t between boundaries
  const px = ox + t0 * dx, py = oy + t0 * dy, pz = oz + t0 * dz;
  let x = Math.max(0, Math.min(rx - 1, Math.floor((px - min[0]!) / size[0]!)));
  let y = Math.max(0, Math.min(ry - 1, Math.floor((py - min[1]!) / size[1]!)));
  let z = Math.max(0, Math.min(rz - 1, Math.floor((pz - min[2]!) / size[2]!)));
  const sx = dx > 0 ? 1 : dx < 0 ? -1 : 0, sy = dy > 0 ? 1 : dy < 0 ? -1 : 0, sz = dz > 0 ? 1 : dz < 0 ? -1 : 0;
  let mx = sx === 0 ? Infinity : (min[0]! + (x + (sx > 0 ? 1 : 0)) * size[0]! - ox) / dx;
  let my = sy === 0 ? Infinity : (min[1]! + (y + (sy > 0 ? 1 : 0)) * size[1]! - oy) / dy;
  let mz = sz === 0 ? Infinity : (min[2]! + (z + (sz > 0 ? 1 : 0)) * size[2]! - oz) / dz;
  const ddx = sx === 0 ? Infinity : size[0]! / Math.abs(dx), ddy = sy === 0 ? Infinity : size[1]! / Math.abs(dy);
  const ddz = sz === 0 ? Infinity : size[2]! / Math.abs(dz);
  for (;;) {
    const c = (z * ry + y) * rx + x;
    for (let i = start[c]!, end = start[c + 1]!; i < end; i++) {
      const t = intersectTriangle(triangles, 9 * items[i]!, ox, oy, oz, dx, dy, dz);
      if (t > minT) insertHit(hits, t, merge, HIT_COUNTS);
    }
    if (mx <= my && mx <= mz) { x += sx; mx += ddx; if (x < 0 || x >= rx) break; }
    else if (my <= mz) { y += sy; my += ddy; if (y < 0 || y >= ry) break; }
    else { z += sz; mz += ddz; if (z < 0 || z >= rz) break; }
  }
  return HIT_COUNTS[0]! + HIT_COUNTS[1]!;
}

/** Scratch for the slab method's [t enter, t leave] (one ray at a time). */
const SLAB = new Float64Array(2);

/** Narrows span to where o + t d lies in [lo, hi] along one axis; false when that is empty. */
function slab(o: number, d: number, lo: number, hi: number, span: Float64Array): boolean {
  if (d === 0) return o >= lo && o <= hi;
  let ta = (lo - o) / d, tb = (hi - o) / d;
  if (ta > tb) { const s = ta; ta = tb; tb = s; }
  if (ta > span[0]!) span[0] = ta;
  if (tb < span[1]!) span[1] = tb;
  return span[0]! <= span[1]!;
}

/**
 * The crossings of one ray from (ox, oy, oz) along (dx, dy, dz), through `grid` when there is
 * one, else against every triangle, into `hits` (hits at one distance, to 1e-9 of the mesh's
 * `scale`, are one); their count. What both resamplers cast.
 */
export function castOnce(grid: TriangleGrid | null, triangles: Float64Array, ox: number, oy: number, oz: number,
  dx: number, dy: number, dz: number, scale: number, hits: Float64Array): number {
  return grid ? castRayGrid(grid, ox, oy, oz, dx, dy, dz, 1e-12 * scale, 1e-9 * scale, hits)
    : castRay(triangles, ox, oy, oz, dx, dy, dz, 1e-12 * scale, 1e-9 * scale, hits);
}

/** How a ray that does not cross the surface once meets it, in words (the resamplers' refusals). */
export function crossingsInWords(count: number, hits: Float64Array): string {
  if (count === 0) return 'does not reach the surface';
  const at = Array.from(hits.subarray(0, Math.min(count, 4)), (t) => Number(t.toPrecision(6))).join(', ');
  return `crosses the surface ${count} times (at distances ${at}${count > 4 ? ', ...' : ''})`;
}
