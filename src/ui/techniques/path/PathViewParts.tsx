import { memo, useMemo, useState, type PointerEvent } from 'react';
import { keyTangent, type EvaluatedPath, type Id, type PathDoc, type Vec3 } from '../../../document/index';
import { useEvaluatedValue, useFocus, usePlayhead } from '../../kit/editorContext';
import { verticalAxis, worldToPx, type ViewTransform } from '../../kit/orthoView';
import { SvgPolylineCache } from '../../kit/svgPath';

/*
 * The parts of a path view that a drag of a key changes, each a component of its own that
 * reads the path itself: a step of the drag draws these again and not the view around them
 * (its grid, its handlers, the other families' overlays), as tldraw's shapes each follow their
 * own record (issue 16, defect 10).
 */

const NO_KEYS: PathDoc['keys'] = [];

/** The path's keys as evaluated at the playhead (none while the path is gone). */
export function usePathKeys(pathId: Id): PathDoc['keys'] {
  return useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.path.keys ?? NO_KEYS);
}

/** The drawn curve, its text made again only where a drag moved it (in the view it is drawn in). */
export function CurveLine({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const samples = useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.samples ?? null);
  const [text] = useState(() => new SvgPolylineCache());
  const d = useMemo(() => (samples ? text.of(samples, view, (p, o) => worldToPx(view, p, o)) : ''), [samples, view]);
  return <path className="curve" d={d} data-testid={`curve-${view.axes}`} />;
}

/** The dashed polygon through the keys, for the kinds the curve does not pass through them all. */
export function ControlPolygon({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const keys = usePathKeys(pathId);
  return <polyline className="control-polygon" points={keys.map((k) => worldToPx(view, k.position).join(',')).join(' ')} />;
}

/** Where the object is at the playhead, while the path works. */
export function ObjectDot({ pathId, view }: { pathId: Id; view: ViewTransform }) {
  const { objectId } = useFocus();
  const playhead = usePlayhead();
  const object = useEvaluatedValue((evaluated) => (objectId && evaluated.paths[pathId]?.curve ? evaluated.objects[objectId] ?? null : null));
  const position = object?.positionAt(playhead) ?? null;
  if (!position) return null;
  const [x, y] = worldToPx(view, position);
  return <circle className="object-dot" cx={x} cy={y} r={5} />;
}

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

/** The path's frame ticks in a view: `count` intervals of equal arc length, and of equal u when shown. */
export function PathTicksLayer({ pathId, view, count, showEqualU }: { pathId: Id; view: ViewTransform; count: number; showEqualU: boolean }) {
  const evaluated = useEvaluatedValue((e) => e.paths[pathId] ?? null);
  const ticks = evaluated ? ticksOf(evaluated, count, showEqualU) : null;
  return ticks && <Ticks view={view} ticks={ticks} />;
}

/**
 * The frame ticks: one path of short cross lines at equal distance and one of small rings at
 * equal u, so a drag that moves every tick sets two attributes, not four per tick.
 */
const Ticks = memo(function Ticks({ view, ticks }: { view: ViewTransform; ticks: PathTicks }) {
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
  let rings = '';
  if (ticks.atEqualU) {
    for (let i = 0; i < ticks.atEqualU.length; i += 3) {
      const [x, y] = worldToPx(view, ticks.atEqualU, i);
      rings += `M${(x - 3).toFixed(1)} ${y.toFixed(1)}a3 3 0 1 0 6 0a3 3 0 1 0 -6 0`;
    }
  }
  return (
    <g data-testid={`ticks-${view.axes}`} data-distance-ticks={p.length / 3} data-u-ticks={ticks.atEqualU ? ticks.atEqualU.length / 3 : 0}>
      <path className="tick-distance" d={across} />
      {rings && <path className="tick-u" d={rings} />}
    </g>
  );
});
