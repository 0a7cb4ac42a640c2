import type { Vec3 } from '../../document/index';

/** Which two world axes a 2D view shows: top (x right, z down) or side (x right, y up). */
export type ViewAxes = 'xz' | 'xy';

export interface ViewTransform {
  readonly axes: ViewAxes;
  /** World coordinates at the centre of the view. */
  readonly centerInWorld: readonly [number, number];
  readonly pxPerUnit: number;
  readonly widthPx: number;
  readonly heightPx: number;
}

/** The index of the world axis drawn vertically: z in the top view, y in the side view. */
export function verticalAxis(axes: ViewAxes): 1 | 2 {
  return axes === 'xz' ? 2 : 1;
}

/** Screen y grows downward; the top view shows +z downward (towards the viewer), the side view +y upward. */
function verticalSign(axes: ViewAxes): number {
  return axes === 'xz' ? 1 : -1;
}

export function worldToPx(view: ViewTransform, p: ArrayLike<number>, offset = 0): [number, number] {
  const a = verticalAxis(view.axes);
  const xInPx = view.widthPx / 2 + (p[offset]! - view.centerInWorld[0]) * view.pxPerUnit;
  const yInPx = view.heightPx / 2 + verticalSign(view.axes) * (p[offset + a]! - view.centerInWorld[1]) * view.pxPerUnit;
  return [xInPx, yInPx];
}

/** The two world coordinates under a point of the view. */
export function pxToWorld(view: ViewTransform, xInPx: number, yInPx: number): [number, number] {
  return [
    view.centerInWorld[0] + (xInPx - view.widthPx / 2) / view.pxPerUnit,
    view.centerInWorld[1] + (verticalSign(view.axes) * (yInPx - view.heightPx / 2)) / view.pxPerUnit,
  ];
}

/** Replaces the two coordinates a view shows, keeping the third. */
export function withViewCoordinates(axes: ViewAxes, p: Vec3, a: number, b: number): Vec3 {
  return axes === 'xz' ? [a, p[1], b] : [a, b, p[2]];
}

/**
 * How far a view zooms: out to 2e-5 px a unit (a path a few million units across, beyond
 * the project's 1e6 limit, fits a view) and in to 2000 px a unit.
 */
export const ZOOM_LIMITS = { minPxPerUnit: 2e-5, maxPxPerUnit: 2000 } as const;

export function clampZoom(pxPerUnit: number): number {
  return Math.min(ZOOM_LIMITS.maxPxPerUnit, Math.max(ZOOM_LIMITS.minPxPerUnit, pxPerUnit));
}

/** A view that shows `points` (flat, stride 3) with a margin. */
export function fitView(axes: ViewAxes, points: ArrayLike<number>, widthPx: number, heightPx: number): ViewTransform {
  const a = verticalAxis(axes);
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (let i = 0; i + 2 < points.length; i += 3) {
    minX = Math.min(minX, points[i]!); maxX = Math.max(maxX, points[i]!);
    minY = Math.min(minY, points[i + a]!); maxY = Math.max(maxY, points[i + a]!);
  }
  if (!Number.isFinite(minX)) {
    minX = -5; maxX = 5; minY = -5; maxY = 5;
  }
  const spanX = Math.max(maxX - minX, 2), spanY = Math.max(maxY - minY, 2);
  const pxPerUnit = clampZoom(Math.min((widthPx * 0.8) / spanX, (heightPx * 0.8) / spanY));
  return { axes, centerInWorld: [(minX + maxX) / 2, (minY + maxY) / 2], pxPerUnit, widthPx, heightPx };
}

/** Distance in px from (x, y) to the segment (x0, y0)-(x1, y1). */
export function distanceToSegmentPx(x: number, y: number, x0: number, y0: number, x1: number, y1: number): { distance: number; along: number } {
  const dx = x1 - x0, dy = y1 - y0;
  const lengthSquared = dx * dx + dy * dy;
  const along = lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - x0) * dx + (y - y0) * dy) / lengthSquared)) : 0;
  return { distance: Math.hypot(x - (x0 + along * dx), y - (y0 + along * dy)), along };
}
