import { useEffect, useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  insertKey, keyTangent, moveKey, setKeyTangent, setLookAt, TANGENT_KINDS,
  type PathDoc, type Project, type ProjectStore, type Vec3,
} from '../document/index';
import { releaseFocus } from './focus';
import { useElementSize } from './useElementSize';
import type { CurveModel } from './pathModel';
import {
  distanceToSegmentPx, fitView, formatNumber, gridStep, pxToWorld, verticalAxis, withViewCoordinates, worldToPx,
  type ViewAxes, type ViewTransform,
} from './viewMath';

/** Ticks along the path: at equal arc length (with the tangent there) and at equal u. */
export interface PathTicks {
  readonly atEqualDistance: Float64Array;
  readonly tangentsAtEqualDistance: Float64Array;
  readonly atEqualU: Float64Array | null;
}

export interface PathViewProps {
  axes: ViewAxes;
  title: string;
  store: ProjectStore;
  path: PathDoc;
  model: CurveModel;
  ticks: PathTicks | null;
  /** Where the object is now, drawn as a dot. */
  objectPosition: Float64Array | null;
  selected: number | null;
  onSelect: (index: number | null) => void;
  /** Changing this number frames the view on the path again. */
  frameRequest: number;
  /** What the camera looks at, when it looks at a point or a second path: its keys to drag, and that path drawn (flat xyz). */
  target: CameraTarget | null;
}

export interface CameraTarget {
  readonly kind: 'point' | 'path';
  readonly keys: readonly Vec3[];
  readonly line: Float64Array | null;
}

/** The project with target key `index` of the camera moved to `position`. */
function moveTarget(project: Project, index: number, position: Vec3): Project {
  const look = project.camera.lookAt;
  return look.kind === 'point'
    ? setLookAt(project, { point: position })
    : setLookAt(project, { path: look.path.map((k, i) => (i === index ? position : k)) });
}

/** The camera's target keys as they are in the project now (mid-drag, the store's). */
function targetKeys(project: Project): readonly Vec3[] {
  const look = project.camera.lookAt;
  return look.kind === 'point' ? [look.point] : look.path;
}

type Drag =
  | { kind: 'key'; index: number; offset: [number, number] }
  | { kind: 'target'; index: number; offset: [number, number] }
  | { kind: 'handle'; index: number; side: 1 | -1 }
  | { kind: 'background'; startPx: [number, number]; startCenter: readonly [number, number]; moved: boolean };

const INSERT_DISTANCE_PX = 12;
const AXIS_NAMES = ['x', 'y', 'z'];

/**
 * One orthographic view of the path (top: x and z; side: x and y), drawn as SVG over a
 * grid with its axes. Click empty space to add a key (on the curve: inserted there; away
 * from it: appended), drag a key to move it, drag a tangent handle (Hermite and Bezier)
 * to shape it and double-click the handle to make it automatic again; drag empty space
 * to pan, wheel to zoom. The camera's target (a point, or the keys of the path it moves
 * on) is drawn in cyan and dragged the same way.
 */
export function PathView(props: PathViewProps) {
  const { axes, title, store, path, model, ticks, selected, onSelect, frameRequest, objectPosition, target } = props;
  const [container, size] = useElementSize<HTMLDivElement>();
  const [view, setView] = useState<ViewTransform | null>(null);
  const drag = useRef<Drag | null>(null);
  const lastHandlePress = useRef<{ index: number; side: number; time: number } | null>(null);
  const svg = useRef<SVGSVGElement>(null);
  const a = verticalAxis(axes);


  const keyPoints = useMemo(() => Float64Array.from(path.keys.flatMap((k) => k.position)), [path.keys]);

  // frame on first layout and on request; afterwards keep the user's pan and zoom through resizes
  const framedFor = useRef(-1);
  useEffect(() => {
    if (size[0] === 0 || size[1] === 0) return;
    if (framedFor.current !== frameRequest) {
      framedFor.current = frameRequest;
      // the path and what the camera looks at
      const all = Float64Array.from([...keyPoints, ...(model.samples ?? []), ...(target?.keys.flat() ?? [])]);
      setView(fitView(axes, all, size[0], size[1]));
    } else {
      setView((v) => (v && (v.widthPx !== size[0] || v.heightPx !== size[1]) ? { ...v, widthPx: size[0], heightPx: size[1] } : v));
    }
  }, [size, frameRequest, axes, keyPoints, model.samples, target]);

  const tangents = TANGENT_KINDS.has(path.kind) ? path.keys.map((_, i) => keyTangent(path, i)) : null;

  const toWorld = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return pxToWorld(view!, event.clientX - box.left, event.clientY - box.top);
  };
  const localPx = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };

  const onKeyDown = (event: PointerEvent, index: number) => {
    releaseFocus();
    if (event.button !== 0 || !view) return;
    event.stopPropagation();
    (event.currentTarget as Element).closest('svg')!.setPointerCapture(event.pointerId);
    const [wx, wy] = toWorld(event);
    const p = path.keys[index]!.position;
    drag.current = { kind: 'key', index, offset: [p[0] - wx, p[a] - wy] };
    onSelect(index);
    store.beginGesture(`Move key ${index + 1}`);
  };

  const onTargetDown = (event: PointerEvent, index: number) => {
    releaseFocus();
    if (event.button !== 0 || !view || !target) return;
    event.stopPropagation();
    (event.currentTarget as Element).closest('svg')!.setPointerCapture(event.pointerId);
    const [wx, wy] = toWorld(event);
    const p = target.keys[index]!;
    drag.current = { kind: 'target', index, offset: [p[0] - wx, p[a] - wy] };
    store.beginGesture(target.kind === 'point' ? 'Move the look-at point' : `Move target key ${index + 1}`);
  };

  const onHandleDown = (event: PointerEvent, index: number, side: 1 | -1) => {
    releaseFocus();
    if (event.button !== 0 || !view) return;
    event.stopPropagation();
    // a second press on the same handle soon after: the double-click that makes it automatic
    // (pointer capture sends the browser's own dblclick to the svg, not to the handle)
    const now = event.timeStamp;
    const last = lastHandlePress.current;
    lastHandlePress.current = { index, side, time: now };
    if (last && last.index === index && last.side === side && now - last.time < 400) {
      lastHandlePress.current = null;
      store.apply(`Auto tangent of key ${index + 1}`, (p) => setKeyTangent(p, index, null));
      return;
    }
    (event.currentTarget as Element).closest('svg')!.setPointerCapture(event.pointerId);
    drag.current = { kind: 'handle', index, side };
    onSelect(index);
    store.beginGesture(`Shape tangent of key ${index + 1}`);
  };

  const onBackgroundDown = (event: PointerEvent<SVGSVGElement>) => {
    releaseFocus();
    if (event.button !== 0 || !view) return;
    event.currentTarget.setPointerCapture(event.pointerId);
    drag.current = { kind: 'background', startPx: localPx(event), startCenter: view.centerInWorld, moved: false };
  };

  const onMove = (event: PointerEvent<SVGSVGElement>) => {
    const d = drag.current;
    if (!d || !view) return;
    // an undo or an edit in the middle of the drag ended its gesture: the drag ends with it
    if (d.kind !== 'background' && !store.inGesture) {
      drag.current = null;
      return;
    }
    if (d.kind === 'key') {
      const [wx, wy] = toWorld(event);
      const p = store.project.path.keys[d.index]!.position;
      const position = withViewCoordinates(axes, p, wx + d.offset[0], wy + d.offset[1]);
      store.updateGesture((project) => moveKey(project, d.index, position));
    } else if (d.kind === 'target') {
      const [wx, wy] = toWorld(event);
      const p = targetKeys(store.project)[d.index];
      if (!p) return;
      const position = withViewCoordinates(axes, p, wx + d.offset[0], wy + d.offset[1]);
      store.updateGesture((project) => moveTarget(project, d.index, position));
    } else if (d.kind === 'handle') {
      const [wx, wy] = toWorld(event);
      const current = store.project.path;
      const key = current.keys[d.index]!.position;
      const t = keyTangent(current, d.index);
      // handles sit at K +- T/3 (the Bezier control points), so T = +-3 (H - K)
      const handle = withViewCoordinates(axes, [key[0] + (d.side * t[0]) / 3, key[1] + (d.side * t[1]) / 3, key[2] + (d.side * t[2]) / 3], wx, wy);
      const tangent = [0, 1, 2].map((i) => 3 * d.side * (handle[i]! - key[i]!)) as Vec3;
      store.updateGesture((project) => setKeyTangent(project, d.index, tangent));
    } else {
      const [x, y] = localPx(event);
      if (!d.moved && Math.hypot(x - d.startPx[0], y - d.startPx[1]) < 4) return;
      d.moved = true;
      const sign = axes === 'xz' ? 1 : -1;
      setView({
        ...view,
        centerInWorld: [
          d.startCenter[0] - (x - d.startPx[0]) / view.pxPerUnit,
          d.startCenter[1] - (sign * (y - d.startPx[1])) / view.pxPerUnit,
        ],
      });
    }
  };

  const onUp = (event: PointerEvent<SVGSVGElement>) => {
    const d = drag.current;
    drag.current = null;
    if (!d || !view) return;
    if (d.kind === 'background') {
      if (!d.moved && event.type === 'pointerup') addKeyAt(localPx(event), toWorld(event));
      return;
    }
    store.endGesture();
  };

  const addKeyAt = ([x, y]: [number, number], [wx, wy]: [number, number]) => {
    const keys = path.keys;
    const hit = nearestOnCurve(view!, model.samples, x, y);
    const inserting = hit !== null && hit.distancePx <= INSERT_DISTANCE_PX && keys.length >= 2;
    // a click on the curve goes in between the keys it passes there, in curve order
    const index = inserting ? keysBefore(path, hit!.u) : keys.length;
    // the coordinate this view does not show: the curve's there, or the last key's
    const hidden = axes === 'xz' ? 1 : 2;
    const depth = inserting ? hit!.point[hidden]! : (keys[keys.length - 1]?.position[hidden] ?? 0);
    const position: Vec3 = axes === 'xz' ? [wx, depth, wy] : [wx, wy, depth];
    store.apply(`Add key ${index + 1}`, (project) => insertKey(project, index, position));
    onSelect(index);
  };

  // wheel zooms about the pointer; a native non-passive listener, so the page does not scroll too
  useEffect(() => {
    const element = svg.current;
    if (!element) return;
    const onWheel = (event: globalThis.WheelEvent) => {
      event.preventDefault();
      const box = element.getBoundingClientRect();
      const x = event.clientX - box.left, y = event.clientY - box.top;
      const factor = Math.min(1.25, Math.max(0.8, Math.exp(-event.deltaY * 0.0015)));
      setView((current) => {
        if (!current) return current;
        const [wx, wy] = pxToWorld(current, x, y);
        const pxPerUnit = Math.min(2000, Math.max(2, current.pxPerUnit * factor));
        const sign = axes === 'xz' ? 1 : -1;
        return {
          ...current,
          pxPerUnit,
          centerInWorld: [wx - (x - current.widthPx / 2) / pxPerUnit, wy - (sign * (y - current.heightPx / 2)) / pxPerUnit],
        };
      });
    };
    element.addEventListener('wheel', onWheel, { passive: false });
    return () => element.removeEventListener('wheel', onWheel);
  }, [axes, view !== null]);

  const curveD = useMemo(() => {
    if (!view || !model.samples) return '';
    let d = '';
    for (let i = 0; i < model.samples.length; i += 3) {
      const [x, y] = worldToPx(view, model.samples, i);
      d += `${i === 0 ? 'M' : 'L'}${x.toFixed(1)},${y.toFixed(1)}`;
    }
    return d;
  }, [view, model.samples]);

  return (
    <div className="path-view" ref={container}>
      <div className="view-title">
        {title} <span className="muted">({AXIS_NAMES[0]} →, {AXIS_NAMES[a]} {axes === 'xz' ? '↓' : '↑'})</span>
      </div>
      {view && (
        <svg
          ref={svg}
          width={size[0]}
          height={size[1]}
          data-testid={`path-view-${axes}`}
          onPointerDown={onBackgroundDown}
          onPointerMove={onMove}
          onPointerUp={onUp}
          onPointerCancel={onUp}
        >
          <Grid view={view} />
          {path.kind === 'b-spline' || path.kind === 'lagrange' || path.kind === 'four-point' ? (
            <polyline className="control-polygon" points={path.keys.map((k) => worldToPx(view, k.position).join(',')).join(' ')} />
          ) : null}
          <path className="curve" d={curveD} data-testid={`curve-${axes}`} />
          {ticks && <Ticks view={view} ticks={ticks} />}
          {target && <TargetMarks view={view} target={target} axes={axes} onDown={onTargetDown} />}
          {objectPosition && model.curve && (() => {
            const [x, y] = worldToPx(view, objectPosition);
            return <circle className="object-dot" cx={x} cy={y} r={5} />;
          })()}
          {tangents && path.keys.map((key, i) => {
            if (i !== selected) return null;
            const t = tangents[i]!;
            const [kx, ky] = worldToPx(view, key.position);
            return [1, -1].map((side) => {
              if ((side === -1 && i === 0) || (side === 1 && i === path.keys.length - 1)) return null;
              const h: Vec3 = [key.position[0] + (side * t[0]) / 3, key.position[1] + (side * t[1]) / 3, key.position[2] + (side * t[2]) / 3];
              const [hx, hy] = worldToPx(view, h);
              return (
                <g key={`h${i}${side}`} className={`handle${key.tangent ? ' free' : ''}`}>
                  <line x1={kx} y1={ky} x2={hx} y2={hy} />
                  <rect
                    x={hx - 4} y={hy - 4} width={8} height={8}
                    data-testid={`handle-${axes}-${i}-${side === 1 ? 'out' : 'in'}`}
                    onPointerDown={(e) => onHandleDown(e, i, side as 1 | -1)}
                  >
                    <title>{key.tangent ? 'Tangent handle (double-click for automatic)' : 'Automatic tangent: drag to set it'}</title>
                  </rect>
                </g>
              );
            });
          })}
          {path.keys.map((key, i) => {
            const [x, y] = worldToPx(view, key.position);
            return (
              <g key={i} className={`key${i === selected ? ' selected' : ''}`}>
                <circle
                  cx={x} cy={y} r={i === selected ? 7 : 6}
                  data-testid={`key-${axes}-${i}`}
                  onPointerDown={(e) => onKeyDown(e, i)}
                >
                  <title>{`Key ${i + 1}: (${key.position.map((c) => formatNumber(c, 2)).join(', ')})`}</title>
                </circle>
                <text x={x + 9} y={y - 8}>{i + 1}</text>
              </g>
            );
          })}
        </svg>
      )}
    </div>
  );
}

/** The camera's target: its path dashed, its keys as diamonds to drag. */
function TargetMarks({ view, target, axes, onDown }: {
  view: ViewTransform; target: CameraTarget; axes: ViewAxes; onDown: (event: PointerEvent, index: number) => void;
}) {
  let d = '';
  if (target.line) {
    for (let i = 0; i < target.line.length; i += 3) {
      const [x, y] = worldToPx(view, target.line, i);
      d += `${i === 0 ? 'M' : 'L'}${x.toFixed(1)},${y.toFixed(1)}`;
    }
  }
  return (
    <g className="camera-target">
      {d && <path className="target-line" d={d} />}
      {target.keys.map((key, i) => {
        const [x, y] = worldToPx(view, key);
        const name = target.kind === 'point' ? 'Camera looks at' : `Camera target key ${i + 1}`;
        return (
          <g key={i}>
            <path d={`M${x},${y - 7}L${x + 7},${y}L${x},${y + 7}L${x - 7},${y}Z`} data-testid={`target-${axes}-${i}`} onPointerDown={(e) => onDown(e, i)}>
              <title>{`${name}: (${key.map((c) => formatNumber(c, 2)).join(', ')}); drag to move`}</title>
            </path>
            {target.kind === 'path' && <text x={x + 9} y={y + 14}>{`t${i + 1}`}</text>}
          </g>
        );
      })}
    </g>
  );
}

/** The sample of the drawn curve nearest (x, y) in the view: its u, distance and 3D point. */
function nearestOnCurve(view: ViewTransform, samples: Float64Array | null, x: number, y: number): { u: number; distancePx: number; point: Vec3 } | null {
  if (!samples || samples.length < 6) return null;
  const count = samples.length / 3;
  let best: { u: number; distancePx: number; point: Vec3 } | null = null;
  let [x0, y0] = worldToPx(view, samples, 0);
  for (let i = 1; i < count; i++) {
    const [x1, y1] = worldToPx(view, samples, i * 3);
    const hit = distanceToSegmentPx(x, y, x0, y0, x1, y1);
    if (!best || hit.distance < best.distancePx) {
      const a = (i - 1) * 3, b = i * 3;
      const point = [0, 1, 2].map((d) => samples[a + d]! + hit.along * (samples[b + d]! - samples[a + d]!)) as Vec3;
      best = { u: (i - 1 + hit.along) / (count - 1), distancePx: hit.distance, point };
    }
    x0 = x1;
    y0 = y1;
  }
  return best;
}

/**
 * How many keys come before curve parameter u. Interpolating paths pass key i at
 * u = i / (N - 1) (i / N when closed); a B-spline's key i pulls hardest at about
 * u = (i - 1) / (N - 3).
 */
function keysBefore(path: PathDoc, u: number): number {
  const n = path.keys.length;
  const keyU = (i: number) => path.kind === 'b-spline' ? (i - 1) / Math.max(1, n - 3) : path.closed ? i / n : i / (n - 1);
  let index = 0;
  while (index < n && keyU(index) < u) index++;
  return Math.max(1, index);
}

function Grid({ view }: { view: ViewTransform }) {
  const step = gridStep(view.pxPerUnit);
  const [left, top] = pxToWorld(view, 0, 0);
  const [right, bottom] = pxToWorld(view, view.widthPx, view.heightPx);
  const lines = [];
  const xs = [Math.min(left, right), Math.max(left, right)];
  const ys = [Math.min(top, bottom), Math.max(top, bottom)];
  // counted loops: far from the origin, x += step could round back to x and never end
  const firstX = Math.ceil(xs[0]! / step);
  for (let k = 0; k < 400 && (firstX + k) * step <= xs[1]!; k++) {
    const x = (firstX + k) * step;
    const [px] = worldToPx(view, view.axes === 'xz' ? [x, 0, 0] : [x, 0, 0]);
    lines.push(<line key={`x${x}`} className={Math.abs(x) < step / 2 ? 'axis' : 'grid'} x1={px} y1={0} x2={px} y2={view.heightPx} />);
    if (px > 28) lines.push(<text key={`tx${x}`} className="grid-label" x={px + 3} y={view.heightPx - 4}>{formatNumber(x, 2)}</text>);
  }
  const firstY = Math.ceil(ys[0]! / step);
  for (let k = 0; k < 400 && (firstY + k) * step <= ys[1]!; k++) {
    const y = (firstY + k) * step;
    const [, py] = worldToPx(view, view.axes === 'xz' ? [0, 0, y] : [0, y, 0]);
    lines.push(<line key={`y${y}`} className={Math.abs(y) < step / 2 ? 'axis' : 'grid'} x1={0} y1={py} x2={view.widthPx} y2={py} />);
    if (py < view.heightPx - 18 && py > 26) lines.push(<text key={`ty${y}`} className="grid-label" x={3} y={py - 3}>{formatNumber(y, 2)}</text>);
  }
  return <g>{lines}</g>;
}

function Ticks({ view, ticks }: { view: ViewTransform; ticks: PathTicks }) {
  const a = verticalAxis(view.axes);
  const sign = view.axes === 'xz' ? 1 : -1;
  const marks = [];
  const p = ticks.atEqualDistance, t = ticks.tangentsAtEqualDistance;
  for (let i = 0; i < p.length; i += 3) {
    const [x, y] = worldToPx(view, p, i);
    const tx = t[i]!, ty = sign * t[i + a]!;
    const norm = Math.hypot(tx, ty) || 1;
    const nx = (-ty / norm) * 7, ny = (tx / norm) * 7;
    marks.push(<line key={`s${i}`} className="tick-distance" x1={x - nx} y1={y - ny} x2={x + nx} y2={y + ny} />);
  }
  if (ticks.atEqualU) {
    for (let i = 0; i < ticks.atEqualU.length; i += 3) {
      const [x, y] = worldToPx(view, ticks.atEqualU, i);
      marks.push(<circle key={`u${i}`} className="tick-u" cx={x} cy={y} r={3} />);
    }
  }
  return <g data-testid={`ticks-${view.axes}`}>{marks}</g>;
}
