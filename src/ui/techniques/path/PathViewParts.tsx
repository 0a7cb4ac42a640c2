import { useRef, useState, type PointerEvent } from 'react';
import { keyTangent, type EvaluatedPath, type Id, type PathDoc, type Vec3 } from '../../../document/index';
import { useEvaluatedValue, useFocus, usePlayhead } from '../../kit/editorContext';
import { setChanged, useLiveDraw } from '../../kit/liveDraw';
import { verticalAxis, worldToPx, type ViewTransform } from '../../kit/orthoView';
import { SvgPolylineCache } from '../../kit/svgPath';

/*
 * The parts of a path view that a drag of a key changes, each a component of its own that
 * reads the path itself: a step of the drag draws these and not the view around them (its
 * grid, its handlers, the other families' overlays). The curve, the ticks and the keys' marks
 * are drawn outside React (useLiveDraw): a step sets their attributes and renders nothing
 * (issue 16, defect 10).
 */

const NO_KEYS: PathDoc['keys'] = [];

/** The path's keys as evaluated at the playhead (none while the path is gone). */
export function usePathKeys(pathId: Id): PathDoc['keys'] {
  return useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.path.keys ?? NO_KEYS);
}

/** The drawn curve, its text made again only where a drag moved it (in the view it is drawn in). */
export function CurveLine({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const line = useRef<SVGPathElement>(null);
  const [text] = useState(() => new SvgPolylineCache());
  useLiveDraw((evaluated) => {
    const samples = evaluated.paths[pathId]?.samples ?? null;
    setChanged(line.current, 'd', samples ? text.of(samples, view, (p, o) => worldToPx(view, p, o)) : '');
  }, [pathId, view]);
  return <path ref={line} className="curve" data-testid={`curve-${view.axes}`} />;
}

/** The dashed polygon through the keys, for the kinds the curve does not pass through them all. */
export function ControlPolygon({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const keys = usePathKeys(pathId);
  return <polyline className="control-polygon" points={keys.map((k) => worldToPx(view, k.position).join(',')).join(' ')} />;
}

/** Where the object is at the playhead, while the path works; drawn again only when it moves (not on every step of a drag that leaves it). */
export function ObjectDot({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const { objectId } = useFocus();
  const playhead = usePlayhead();
  // the place as text, so an edit that leaves it where it was draws nothing again
  const at = useEvaluatedValue((evaluated) => {
    const position = objectId && evaluated.paths[pathId]?.curve ? evaluated.objects[objectId]?.positionAt(playhead, DOT_AT) : null;
    return position ? `${position[0]} ${position[1]} ${position[2]}` : null;
  });
  if (at === null) return null;
  const [x, y] = worldToPx(view, at.split(' ').map(Number));
  return <circle className="object-dot" cx={x} cy={y} r={5} />;
}
const DOT_AT = new Float64Array(3);

/** The selected key's tangent handles (Hermite and Bezier): K +- T/3, the Bezier control points. */
export function TangentHandles({ pathId, view, selectedKey, onDown }: {
  pathId: Id; view: ViewTransform; selectedKey: Id; onDown: (event: PointerEvent, keyId: Id, index: number, side: 1 | -1) => void;
}) {
  const path = useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.path ?? null);
  const i = path ? path.keys.findIndex((k) => k.id === selectedKey) : -1;
  if (!path || i < 0) return null;
  const key = path.keys[i]!;
  const t = keyTangent(path, i);
  const [kx, ky] = worldToPx(view, key.position);
  return (
    <>
      {([1, -1] as const).map((side) => {
        if ((side === -1 && i === 0) || (side === 1 && i === path.keys.length - 1)) return null;
        const h: Vec3 = [key.position[0] + (side * t[0]) / 3, key.position[1] + (side * t[1]) / 3, key.position[2] + (side * t[2]) / 3];
        const [hx, hy] = worldToPx(view, h);
        return (
          <g key={`h${key.id}${side}`} className={`handle${key.tangent ? ' free' : ''}`}>
            <line x1={kx} y1={ky} x2={hx} y2={hy} />
            <rect x={hx - 4} y={hy - 4} width={8} height={8} data-testid={`handle-${view.axes}-${i}-${side === 1 ? 'out' : 'in'}`}
              onPointerDown={(e) => onDown(e, key.id, i, side)}>
              <title>{key.tangent ? 'Tangent handle (double-click for automatic)' : 'Automatic tangent: drag to set it'}</title>
            </rect>
          </g>
        );
      })}
    </>
  );
}

/** Ticks along the path: at equal arc length (with the tangent there) and at equal u. */
export interface PathTicks {
  readonly atEqualDistance: Float64Array;
  readonly tangentsAtEqualDistance: Float64Array;
  readonly atEqualU: Float64Array | null;
}

const ticksMade = new WeakMap<EvaluatedPath, { count: number; showEqualU: boolean; ticks: PathTicks | null }>();

/** The ticks of an evaluated path, made once for both views (kept for the last count and setting asked). */
export function ticksOf(evaluated: EvaluatedPath, count: number, showEqualU: boolean): PathTicks | null {
  const made = ticksMade.get(evaluated);
  if (made && made.count === count && made.showEqualU === showEqualU) return made.ticks;
  const ticks = computeTicks(evaluated, count, showEqualU);
  ticksMade.set(evaluated, { count, showEqualU, ticks });
  return ticks;
}

function computeTicks(evaluated: EvaluatedPath, count: number, showEqualU: boolean): PathTicks | null {
  const { curve, arcLength: byLength } = evaluated;
  if (!curve || !byLength || count <= 0) return null;
  const atEqualDistance = new Float64Array((count + 1) * 3);
  const tangents = new Float64Array((count + 1) * 3);
  const tangent = new Float64Array(3);
  for (let i = 0; i <= count; i++) {
    const u = byLength.parameterAt((byLength.length * i) / count);
    curve.point(u, atEqualDistance.subarray(i * 3, i * 3 + 3));
    curve.derivative(u, tangent);
    tangents.set(tangent, i * 3);
  }
  const atEqualU = showEqualU ? curve.pointsInto(new Float64Array(count + 1).map((_, i) => i / count), new Float64Array((count + 1) * 3)) : null;
  return { atEqualDistance, tangentsAtEqualDistance: tangents, atEqualU };
}

/**
 * The path's frame ticks in a view, `count` intervals of equal arc length and of equal u when
 * shown: one path of short cross lines at equal distance and one of small rings at equal u,
 * so a drag that moves every tick sets two attributes, not four per tick.
 */
export function PathTicksLayer({ pathId, view, count, showEqualU }: { pathId: Id; view: ViewTransform; count: number; showEqualU: boolean }) {
  const measured = useEvaluatedValue((evaluated) => {
    const path = evaluated.paths[pathId];
    return Boolean(path?.curve && path.arcLength);
  });
  const group = useRef<SVGGElement>(null), across = useRef<SVGPathElement>(null), rings = useRef<SVGPathElement>(null);
  useLiveDraw((evaluated) => {
    const path = evaluated.paths[pathId];
    const ticks = path ? ticksOf(path, count, showEqualU) : null;
    if (!ticks) return;
    setChanged(group.current, 'data-distance-ticks', String(ticks.atEqualDistance.length / 3));
    setChanged(group.current, 'data-u-ticks', String(ticks.atEqualU ? ticks.atEqualU.length / 3 : 0));
    setChanged(across.current, 'd', acrossText(view, ticks));
    if (ticks.atEqualU) setChanged(rings.current, 'd', ringsText(view, ticks.atEqualU));
  }, [pathId, view, count, showEqualU, measured]);
  if (!measured || count <= 0) return null;
  return (
    <g ref={group} data-testid={`ticks-${view.axes}`}>
      <path ref={across} className="tick-distance" />
      {showEqualU && <path ref={rings} className="tick-u" />}
    </g>
  );
}

/** The cross lines at equal distance, across the curve's tangent there. */
function acrossText(view: ViewTransform, ticks: PathTicks): string {
  const a = verticalAxis(view.axes);
  const sign = view.axes === 'xz' ? 1 : -1;
  const p = ticks.atEqualDistance, t = ticks.tangentsAtEqualDistance;
  let across = '';
  for (let i = 0; i < p.length; i += 3) {
    const [x, y] = worldToPx(view, p, i);
    const tx = t[i]!, ty = sign * t[i + a]!;
    const norm = Math.hypot(tx, ty) || 1;
    const nx = (-ty / norm) * 7, ny = (tx / norm) * 7;
    across += `M${(x - nx).toFixed(1)} ${(y - ny).toFixed(1)}L${(x + nx).toFixed(1)} ${(y + ny).toFixed(1)}`;
  }
  return across;
}

/** The rings at equal u. */
function ringsText(view: ViewTransform, atEqualU: Float64Array): string {
  let rings = '';
  for (let i = 0; i < atEqualU.length; i += 3) {
    const [x, y] = worldToPx(view, atEqualU, i);
    rings += `M${(x - 3).toFixed(1)} ${y.toFixed(1)}a3 3 0 1 0 6 0a3 3 0 1 0 -6 0`;
  }
  return rings;
}
