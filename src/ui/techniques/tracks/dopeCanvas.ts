import type { Lane, LaneKeyRef } from '../../../document/index';
import type { TimeAxis } from '../../kit/timeAxis';
import type { DopeRow } from './rows';

/** The dope sheet's geometry in CSS pixels: rows under a ruler that stays put while the rows scroll. */
export interface DopeLayout {
  readonly widthPx: number;
  /** The visible height (the canvas's). */
  readonly heightPx: number;
  /** How far the rows are scrolled up. */
  readonly scrollTopPx: number;
  readonly axis: TimeAxis;
}

export const ROW_PX = 18, LABEL_PX = 190, RULER_PX = 20;
/** A press this close (px) to a key's centre takes it. */
const HIT_PX = 7;

/** The y of row `index`'s centre in the canvas. */
export const rowY = (layout: DopeLayout, index: number) => RULER_PX + index * ROW_PX + ROW_PX / 2 - layout.scrollTopPx;

/** The rows on show (whole or in part), as [first, end). */
export function visibleRows(layout: DopeLayout, count: number): [number, number] {
  const first = Math.max(0, Math.floor(layout.scrollTopPx / ROW_PX));
  const end = Math.min(count, Math.ceil((layout.scrollTopPx + layout.heightPx - RULER_PX) / ROW_PX) + 1);
  return [first, end];
}

/** The row under y (canvas px), or -1 on the ruler or below the last row. */
export function rowAt(layout: DopeLayout, yInPx: number, count: number): number {
  if (yInPx < RULER_PX) return -1;
  const index = Math.floor((yInPx - RULER_PX + layout.scrollTopPx) / ROW_PX);
  return index < count ? index : -1;
}

/** A summary time's flags: some key there is selected, some key there is not. */
export const SOME_PICKED = 1, SOME_UNPICKED = 2;

/**
 * A group's summary: every time any of its lanes has a key, and whether the keys there are
 * selected, as SOME_PICKED | SOME_UNPICKED (one pass over the keys, no object a key).
 */
export function summaryOf(lanes: readonly Lane[], isPicked: (laneId: string, keyId: string) => boolean): Map<number, number> {
  const out = new Map<number, number>();
  for (const lane of lanes) {
    for (const k of lane.keys) out.set(k.timeSec, (out.get(k.timeSec) ?? 0) | (isPicked(lane.id, k.id) ? SOME_PICKED : SOME_UNPICKED));
  }
  return out;
}

/** The keys a press at x on row `row` takes: the nearest key of a track within HIT_PX, or a summary's keys there; empty between keys. */
export function keysAt(layout: DopeLayout, row: DopeRow, xInPx: number, summary: (row: Extract<DopeRow, { kind: 'group' }>) => ReadonlyMap<number, number>): LaneKeyRef[] {
  let best: LaneKeyRef[] = [], bestPx = HIT_PX;
  if (row.kind === 'lane') {
    for (const k of row.lane.keys) {
      const d = Math.abs(layout.axis.xOf(k.timeSec) - xInPx);
      if (d <= bestPx) { bestPx = d; best = [{ laneId: row.lane.id, keyId: k.id }]; }
    }
    return best;
  }
  let bestSec: number | null = null;
  for (const timeSec of summary(row).keys()) {
    const d = Math.abs(layout.axis.xOf(timeSec) - xInPx);
    if (d <= bestPx) { bestPx = d; bestSec = timeSec; }
  }
  if (bestSec === null) return best;
  for (const lane of row.lanes) for (const k of lane.keys) if (k.timeSec === bestSec) best.push({ laneId: lane.id, keyId: k.id });
  return best;
}

/** The dope sheet's colours, from the stylesheet (read once a draw: a theme change shows at the next). */
export interface DopeColours {
  background: string; grid: string; gridLabel: string; line: string; key: string; summary: string; selected: string; outline: string;
  group: string; label: string; accent: string; boxFill: string;
}

export function dopeColours(element: Element): DopeColours {
  const style = getComputedStyle(element);
  const read = (name: string, fallback: string) => style.getPropertyValue(name).trim() || fallback;
  const accent = read('--accent', '#ffa94d');
  return {
    background: '#15171b', grid: '#262a31', gridLabel: read('--muted', '#8a909c'), line: '#2c313a', key: '#c9cdd6', summary: '#8a909c',
    selected: accent, outline: '#15171b', group: read('--text', '#e6e8ec'), label: read('--muted', '#8a909c'), accent, boxFill: 'rgba(255, 169, 77, 0.12)',
  };
}

export interface DopeScene {
  readonly rows: readonly DopeRow[];
  /** Each group's summary (summaryOf its lanes): its key times, each with SOME_PICKED | SOME_UNPICKED. */
  readonly summary: (row: Extract<DopeRow, { kind: 'group' }>) => ReadonlyMap<number, number>;
  readonly isPicked: (laneId: string, keyId: string) => boolean;
  readonly box: { x0: number; y0: number; x1: number; y1: number } | null;
}

/** A key's diamond drawn once (at the canvas's pixel ratio), then stamped for every key: a blit, where a path a key costs ten times more. */
interface Sprite { readonly image: HTMLCanvasElement; readonly halfPx: number }
const sprites = new Map<string, Sprite>();
function sprite(fill: string, outline: string, radiusPx: number, dpr: number): Sprite {
  const name = `${fill}/${outline}/${radiusPx}/${dpr}`;
  let made = sprites.get(name);
  if (!made) {
    const half = radiusPx + 1, image = document.createElement('canvas');
    image.width = image.height = Math.ceil(2 * half * dpr);
    // kept on the CPU like the sheet's canvas: a GPU sprite stamped on a CPU canvas is read back at every stamp
    const ctx = image.getContext('2d', { willReadFrequently: true })!;
    ctx.scale(dpr, dpr);
    ctx.beginPath();
    ctx.moveTo(half, half - radiusPx);
    ctx.lineTo(half + radiusPx, half);
    ctx.lineTo(half, half + radiusPx);
    ctx.lineTo(half - radiusPx, half);
    ctx.closePath();
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.strokeStyle = outline;
    ctx.lineWidth = 1;
    ctx.stroke();
    sprites.set(name, (made = { image, halfPx: half }));
  }
  return made;
}

/** The four key sprites at the canvas's pixel ratio. */
function keySprites(ctx: CanvasRenderingContext2D, colours: DopeColours) {
  const dpr = ctx.getTransform().a || 1;
  return {
    plain: sprite(colours.key, colours.outline, 5, dpr), picked: sprite(colours.selected, colours.outline, 5, dpr),
    summary: sprite(colours.summary, colours.outline, 6, dpr), summaryPicked: sprite(colours.selected, colours.outline, 6, dpr),
  };
}

/** A sprite stamped centred on (x, y) in whole pixels: a blit, not a resampling. */
const stamp = (ctx: CanvasRenderingContext2D, s: Sprite, x: number, y: number) =>
  ctx.drawImage(s.image, Math.round(x - s.halfPx), Math.round(y - s.halfPx), 2 * s.halfPx, 2 * s.halfPx);

/**
 * Draws the rows on show only (so 10 000 keys cost what the visible few hundred do), each
 * key a stamped sprite, then the ruler over them (the playhead is an element over the canvas). `withoutPicked`
 * leaves the selected keys out (a drag draws them on a layer of their own: drawPickedKeys).
 */
export function drawDopeSheet(ctx: CanvasRenderingContext2D, layout: DopeLayout, scene: DopeScene, colours: DopeColours, withoutPicked = false): void {
  const { widthPx, heightPx, axis } = layout;
  const { rows } = scene;
  ctx.fillStyle = colours.background;
  ctx.fillRect(0, 0, widthPx, heightPx);
  const xStart = axis.xOf(0), xEnd = axis.xOf(axis.durationSec);
  ctx.save();
  ctx.beginPath();
  ctx.rect(0, RULER_PX, widthPx, heightPx - RULER_PX);
  ctx.clip();
  ctx.strokeStyle = colours.grid;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const t of axis.ticks) { ctx.moveTo(Math.round(t.xInPx) + 0.5, RULER_PX); ctx.lineTo(Math.round(t.xInPx) + 0.5, heightPx); }
  ctx.stroke();
  const [first, end] = visibleRows(layout, rows.length);
  ctx.font = '11px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  const lines = new Path2D();
  // keys left of the label column or past the axis are not drawn (a zoomed axis)
  const left = LABEL_PX, right = widthPx;
  // first the labels and the rows' lines, then the keys over them: two passes, nothing kept between
  for (let i = first; i < end; i++) {
    const row = rows[i]!, y = rowY(layout, i);
    if (row.kind === 'group') {
      ctx.fillStyle = colours.group;
      ctx.font = '600 11px system-ui, sans-serif';
      ctx.fillText(row.label, 6, y, LABEL_PX - 10);
      continue;
    }
    ctx.fillStyle = colours.label;
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillText(row.label, 16, y, LABEL_PX - 20);
    lines.moveTo(Math.max(left, xStart), Math.round(y) + 0.5);
    lines.lineTo(Math.min(right, xEnd), Math.round(y) + 0.5);
  }
  ctx.strokeStyle = colours.line;
  ctx.stroke(lines);
  stampKeys(ctx, layout, scene, colours, withoutPicked ? 'unpicked' : 'all', LABEL_PX, widthPx, 0, 0);
  ctx.restore();
  // the ruler
  ctx.fillStyle = colours.background;
  ctx.fillRect(0, 0, widthPx, RULER_PX);
  ctx.fillStyle = colours.gridLabel;
  ctx.font = '10px system-ui, sans-serif';
  ctx.textBaseline = 'alphabetic';
  ctx.strokeStyle = colours.grid;
  ctx.beginPath();
  for (const t of axis.ticks) {
    if (t.xInPx < LABEL_PX - 2) continue;
    ctx.fillText(t.label, t.xInPx + 2, 12);
    ctx.moveTo(Math.round(t.xInPx) + 0.5, RULER_PX - 4);
    ctx.lineTo(Math.round(t.xInPx) + 0.5, RULER_PX);
  }
  ctx.stroke();
  const box = scene.box;
  if (box) {
    const x = Math.min(box.x0, box.x1), y = Math.min(box.y0, box.y1), w = Math.abs(box.x1 - box.x0), h = Math.abs(box.y1 - box.y0);
    ctx.fillStyle = colours.boxFill;
    ctx.fillRect(x, y, w, h);
    ctx.setLineDash([3, 3]);
    ctx.strokeStyle = colours.accent;
    ctx.strokeRect(x + 0.5, y + 0.5, w, h);
    ctx.setLineDash([]);
  }
}

/**
 * The selected keys alone (and the group summaries' selected times), for the layer a drag
 * slides: drawn on a transparent canvas whose left edge is the sheet's x `originXPx` and
 * whose top is the ruler's foot, the keys out to `widthPx` from there (past the view, so
 * keys from either side slide into it).
 */
export function drawPickedKeys(ctx: CanvasRenderingContext2D, layout: DopeLayout, scene: DopeScene, colours: DopeColours, originXPx: number, widthPx: number): void {
  ctx.clearRect(0, 0, widthPx, layout.heightPx);
  stampKeys(ctx, layout, scene, colours, 'picked', originXPx, originXPx + widthPx, originXPx, RULER_PX);
}

/**
 * The keys of the rows on show whose x is in [fromXPx, toXPx] (half a diamond more), `which`
 * of them: every key, the unselected or the selected only (a summary's time counts as
 * selected where some key there is, as unselected where some key is not); each stamped at
 * its sheet position less (dxPx, dyPx).
 */
function stampKeys(ctx: CanvasRenderingContext2D, layout: DopeLayout, scene: DopeScene, colours: DopeColours,
  which: 'all' | 'unpicked' | 'picked', fromXPx: number, toXPx: number, dxPx: number, dyPx: number): void {
  const { rows } = scene, { axis } = layout;
  const { plain, picked, summary, summaryPicked } = keySprites(ctx, colours);
  const [first, end] = visibleRows(layout, rows.length);
  for (let i = first; i < end; i++) {
    const row = rows[i]!, y = rowY(layout, i) - dyPx;
    if (row.kind === 'group') {
      for (const [timeSec, flags] of scene.summary(row)) {
        const x = axis.xOf(timeSec);
        if (x < fromXPx - 6 || x > toXPx + 6) continue;
        if (which === 'all') stamp(ctx, flags === SOME_PICKED ? summaryPicked : summary, x - dxPx, y);
        else if (which === 'picked' ? flags & SOME_PICKED : flags & SOME_UNPICKED) stamp(ctx, which === 'picked' ? summaryPicked : summary, x - dxPx, y);
      }
      continue;
    }
    for (const k of row.lane.keys) {
      const x = axis.xOf(k.timeSec);
      if (x < fromXPx - 5 || x > toXPx + 5) continue;
      const on = scene.isPicked(row.lane.id, k.id);
      if (which === 'all' || on === (which === 'picked')) stamp(ctx, on ? picked : plain, x - dxPx, y);
    }
  }
}
