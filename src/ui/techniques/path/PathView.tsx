import { memo, useCallback, useEffect, useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  insertPathKey, keyParameter, keyTangent, movePathKey, projectAt, setPathKeyTangent,
  type EvaluatedPath, type Id, type PathDoc, type Vec3,
} from '../../../document/index';
import { curveDescriptor } from '../../../engine/index';
import { useEditor, usePlayhead, useEvaluated, useFocus, useSession } from '../../kit/editorContext';
import { formatNumber, gridStep } from '../../kit/format';
import type { OrthoOverlayProps } from '../../kit/orthoOverlay';
import {
  clampZoom, distanceToSegmentPx, fitView, pxToWorld, verticalAxis, withViewCoordinates, worldToPx,
  type ViewAxes, type ViewTransform,
} from '../../kit/orthoView';
import { SvgPolylineCache, svgPolylineOf } from '../../kit/svgPath';
import { useElementSize } from '../../kit/useElementSize';
import { useGestureDrag } from '../../kit/useGestureDrag';
import { DRAW_TOOL, useDrawTool } from './drawTool';
import { KeyMarkGroup, keyGroups } from './KeyMarks';

/** Ticks along the path: at equal arc length (with the tangent there) and at equal u. */
export interface PathTicks {
  readonly atEqualDistance: Float64Array;
  readonly tangentsAtEqualDistance: Float64Array;
  readonly atEqualU: Float64Array | null;
}

export interface PathViewProps {
  axes: ViewAxes;
  title: string;
  path: EvaluatedPath;
  ticks: PathTicks | null;
  selectedKey: Id | null;
  onSelect: (keyId: Id | null) => void;
  /** Changing this number frames the view on the path again. */
  frameRequest: number;
}

const INSERT_DISTANCE_PX = 12;
const AXIS_NAMES = ['x', 'y', 'z'];

/**
 * One orthographic view of the path (top: x and z; front: x and y), drawn as SVG over a
 * grid with its axes. Click empty space to add a key (on the curve: inserted there; away
 * from it: appended), drag a key to move it, drag a tangent handle (Hermite and Bezier)
 * to shape it and double-click the handle to make it automatic again; drag empty space
 * to pan, wheel to zoom. Escape during a drag puts everything back. Other families draw
 * their marks here too (the camera's target), through the overlays the shell hands on.
 */
export function PathView(props: PathViewProps) {
  const { axes, title, path: evaluatedPath, ticks, selectedKey, onSelect, frameRequest } = props;
  const editor = useEditor();
  const { store } = editor;
  const evaluated = useEvaluated();
  const focus = useFocus();
  const playhead = usePlayhead();
  const path = evaluatedPath.path;
  const [container, size] = useElementSize<HTMLDivElement>();
  const [view, setView] = useState<ViewTransform | null>(null);
  const lastHandlePress = useRef<{ keyId: Id; side: number; time: number } | null>(null);
  const svg = useRef<SVGSVGElement>(null);
  const drag = useGestureDrag(store);
  const a = verticalAxis(axes);
  const drawing = useSession().tool === DRAW_TOOL;
  // a drawing done, the tool is put down and the Smooth tab shows what came of it
  const draw = useDrawTool(editor, axes, path, () => {
    editor.session.setTool('none');
    editor.session.setView({ 'shell.tab': 'smooth' });
  });

  const objectPosition = focus.objectId ? evaluated.objects[focus.objectId]?.positionAt(playhead) ?? null : null;

  // frame on first layout and on request; afterwards keep the user's pan and zoom through resizes
  const framedFor = useRef(-1);
  useEffect(() => {
    if (size[0] === 0 || size[1] === 0) return;
    if (framedFor.current !== frameRequest) {
      framedFor.current = frameRequest;
      const all = [...path.keys.flatMap((k) => k.position), ...(evaluatedPath.samples ?? []), ...editor.framePoints(evaluated)];
      setView(fitView(axes, all, size[0], size[1]));
    } else {
      setView((v) => (v && (v.widthPx !== size[0] || v.heightPx !== size[1]) ? { ...v, widthPx: size[0], heightPx: size[1] } : v));
    }
    // the framing reads the project as it is when asked; it is not redone on every edit
  }, [size, frameRequest, axes]);

  const descriptor = curveDescriptor(path.kind);
  const tangents = descriptor.tangentHandles ? path.keys.map((_, i) => keyTangent(path, i)) : null;

  const localPx = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const toWorld = (event: PointerEvent): [number, number] => {
    const [x, y] = localPx(event);
    return pxToWorld(view!, x, y);
  };
  // the path as it is at the playhead: a drag of an animated key keys it there
  const currentPath = (): PathDoc | undefined => projectAt(store.project, playhead).paths[path.id];

  const onKeyDown = (event: PointerEvent, keyId: Id, index: number) => {
    if (event.button !== 0 || !view) return;
    event.stopPropagation();
    const [wx, wy] = toWorld(event);
    const p = path.keys[index]!.position;
    const offset = [p[0] - wx, p[a] - wy];
    onSelect(keyId);
    drag.start(event, `Move key ${index + 1}`, (move) => {
      const key = currentPath()?.keys.find((k) => k.id === keyId);
      if (!key) return;
      const [mx, my] = toWorld(move);
      const position = withViewCoordinates(axes, key.position, mx + offset[0]!, my + offset[1]!);
      store.updateGesture((project) => movePathKey(project, path.id, keyId, position, playhead));
    });
  };

  // one handler for every key, the same across renders, so a drag redraws only the key it moves
  const keyDownNow = useRef(onKeyDown);
  keyDownNow.current = onKeyDown;
  const stableKeyDown = useCallback((event: PointerEvent, keyId: Id, index: number) => keyDownNow.current(event, keyId, index), []);

  const onHandleDown = (event: PointerEvent, keyId: Id, index: number, side: 1 | -1) => {
    if (event.button !== 0 || !view) return;
    event.stopPropagation();
    // a second press on the same handle soon after: the double-click that makes it automatic
    // (pointer capture sends the browser's own dblclick to the svg, not to the handle)
    const now = event.timeStamp;
    const last = lastHandlePress.current;
    lastHandlePress.current = { keyId, side, time: now };
    if (last && last.keyId === keyId && last.side === side && now - last.time < 400) {
      lastHandlePress.current = null;
      store.apply(`Auto tangent of key ${index + 1}`, (p) => setPathKeyTangent(p, path.id, keyId, null));
      return;
    }
    onSelect(keyId);
    drag.start(event, `Shape tangent of key ${index + 1}`, (move) => {
      const current = currentPath();
      const at = current?.keys.findIndex((k) => k.id === keyId) ?? -1;
      if (!current || at < 0) return;
      const [wx, wy] = toWorld(move);
      const key = current.keys[at]!.position;
      const t = keyTangent(current, at);
      // handles sit at K +- T/3 (the Bezier control points), so T = +-3 (H - K)
      const handle = withViewCoordinates(axes, [key[0] + (side * t[0]) / 3, key[1] + (side * t[1]) / 3, key[2] + (side * t[2]) / 3], wx, wy);
      const tangent = [0, 1, 2].map((i) => 3 * side * (handle[i]! - key[i]!)) as Vec3;
      store.updateGesture((project) => setPathKeyTangent(project, path.id, keyId, tangent));
    });
  };

  const onBackgroundDown = (event: PointerEvent<SVGSVGElement>) => {
    if (event.button !== 0 || !view) return;
    if (drawing) {
      draw.begin(event, toWorld, localPx, (e, label, onMove, onEnd) => drag.start(e, label, onMove, onEnd));
      return;
    }
    const startPx = localPx(event);
    const startCenter = view.centerInWorld;
    const startWorld = toWorld(event);
    let moved = false;
    drag.start(event, null, (move) => {
      const [x, y] = localPx(move);
      if (!moved && Math.hypot(x - startPx[0], y - startPx[1]) < 4) return;
      moved = true;
      const sign = axes === 'xz' ? 1 : -1;
      setView((v) => v && {
        ...v,
        centerInWorld: [startCenter[0] - (x - startPx[0]) / v.pxPerUnit, startCenter[1] - (sign * (y - startPx[1])) / v.pxPerUnit],
      });
    }, (cancelled) => {
      if (!moved && !cancelled) addKeyAt(startPx, startWorld);
    });
  };

  const addKeyAt = ([x, y]: [number, number], [wx, wy]: [number, number]) => {
    const keys = path.keys;
    const hit = nearestOnCurve(view!, evaluatedPath.samples, x, y);
    const inserting = hit !== null && hit.distancePx <= INSERT_DISTANCE_PX && keys.length >= 2;
    // a click on the curve goes in between the keys it passes there, in curve order
    const index = inserting ? keysBefore(path, hit!.u) : keys.length;
    // the coordinate this view does not show: the curve's there, or the last key's
    const hidden = axes === 'xz' ? 1 : 2;
    const depth = inserting ? hit!.point[hidden]! : (keys[keys.length - 1]?.position[hidden] ?? 0);
    const position: Vec3 = axes === 'xz' ? [wx, depth, wy] : [wx, wy, depth];
    const result = insertPathKey(store.project, path.id, index, position);
    if (!result.keyId) return;
    store.apply(`Add key ${index + 1}`, () => result.project);
    onSelect(result.keyId);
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
        const pxPerUnit = clampZoom(current.pxPerUnit * factor);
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

  // the curve's text made again only where a drag moved it (in the view it is drawn in)
  const [curveText] = useState(() => new SvgPolylineCache());
  const curveD = useMemo(() => (view && evaluatedPath.samples ? curveText.of(evaluatedPath.samples, view, (p, o) => worldToPx(view, p, o)) : ''), [view, evaluatedPath.samples]);

  const overlayProps: OrthoOverlayProps | null = view ? {
    view, axes, toWorld,
    startDrag: (event, label, onMove) => drag.start(event, label, onMove),
  } : null;

  return (
    <div className="path-view" ref={container}>
      <div className="view-title">
        {title} <span className="muted">({AXIS_NAMES[0]} →, {AXIS_NAMES[a]} {axes === 'xz' ? '↓' : '↑'})</span>
      </div>
      {view && (
        <svg ref={svg} width={size[0]} height={size[1]} data-testid={`path-view-${axes}`} onPointerDown={onBackgroundDown} {...drag.handlers}
          className={drawing ? 'drawing' : undefined}>
          <Grid view={view} />
          {descriptor.showsControlPolygon && (
            <polyline className="control-polygon" points={path.keys.map((k) => worldToPx(view, k.position).join(',')).join(' ')} />
          )}
          <path className="curve" d={curveD} data-testid={`curve-${axes}`} />
          {ticks && <Ticks view={view} ticks={ticks} />}
          {draw.live && <path className="live-stroke" d={svgPolylineOf(Float64Array.from(draw.live), (p, o) => worldToPx(view, p, o))} />}
          {overlayProps && editor.orthoOverlays.map(({ id, component: Overlay }) => <Overlay key={id} {...overlayProps} />)}
          {objectPosition && evaluatedPath.curve && (() => {
            const [x, y] = worldToPx(view, objectPosition);
            return <circle className="object-dot" cx={x} cy={y} r={5} />;
          })()}
          {tangents && path.keys.map((key, i) => {
            if (key.id !== selectedKey) return null;
            const t = tangents[i]!;
            const [kx, ky] = worldToPx(view, key.position);
            return [1, -1].map((side) => {
              if ((side === -1 && i === 0) || (side === 1 && i === path.keys.length - 1)) return null;
              const h: Vec3 = [key.position[0] + (side * t[0]) / 3, key.position[1] + (side * t[1]) / 3, key.position[2] + (side * t[2]) / 3];
              const [hx, hy] = worldToPx(view, h);
              return (
                <g key={`h${key.id}${side}`} className={`handle${key.tangent ? ' free' : ''}`}>
                  <line x1={kx} y1={ky} x2={hx} y2={hy} />
                  <rect x={hx - 4} y={hy - 4} width={8} height={8} data-testid={`handle-${axes}-${i}-${side === 1 ? 'out' : 'in'}`}
                    onPointerDown={(e) => onHandleDown(e, key.id, i, side as 1 | -1)}>
                    <title>{key.tangent ? 'Tangent handle (double-click for automatic)' : 'Automatic tangent: drag to set it'}</title>
                  </rect>
                </g>
              );
            });
          })}
          {keyGroups(path.keys.length).map(([start, end]) => (
            <KeyMarkGroup key={start} keys={path.keys} start={start} end={end} view={view} axes={axes} selectedKey={selectedKey} onDown={stableKeyDown} />
          ))}
        </svg>
      )}
    </div>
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

/** How many keys come before curve parameter u: those whose place in u (the curve descriptor's) is before it. */
function keysBefore(path: PathDoc, u: number): number {
  let index = 0;
  while (index < path.keys.length && keyParameter(path, index) < u) index++;
  return Math.max(1, index);
}

const Grid = memo(function Grid({ view }: { view: ViewTransform }) {
  const step = gridStep(view.pxPerUnit);
  const [left, top] = pxToWorld(view, 0, 0);
  const [right, bottom] = pxToWorld(view, view.widthPx, view.heightPx);
  const lines = [];
  const xs = [Math.min(left, right), Math.max(left, right)];
  const ys = [Math.min(top, bottom), Math.max(top, bottom)];
  const digits = Math.max(0, Math.min(6, Math.ceil(-Math.log10(step) + 1e-9)));
  // counted loops: far from the origin, x += step could round back to x and never end
  const firstX = Math.ceil(xs[0]! / step);
  for (let k = 0; k < 400 && (firstX + k) * step <= xs[1]!; k++) {
    const x = (firstX + k) * step;
    const [px] = worldToPx(view, [x, 0, 0]);
    lines.push(<line key={`x${k}`} className={Math.abs(x) < step / 2 ? 'axis' : 'grid'} x1={px} y1={0} x2={px} y2={view.heightPx} />);
    if (px > 28) lines.push(<text key={`tx${k}`} className="grid-label" x={px + 3} y={view.heightPx - 4}>{formatNumber(x, digits)}</text>);
  }
  const firstY = Math.ceil(ys[0]! / step);
  for (let k = 0; k < 400 && (firstY + k) * step <= ys[1]!; k++) {
    const y = (firstY + k) * step;
    const [, py] = worldToPx(view, view.axes === 'xz' ? [0, 0, y] : [0, y, 0]);
    lines.push(<line key={`y${k}`} className={Math.abs(y) < step / 2 ? 'axis' : 'grid'} x1={0} y1={py} x2={view.widthPx} y2={py} />);
    if (py < view.heightPx - 18 && py > 26) lines.push(<text key={`ty${k}`} className="grid-label" x={3} y={py - 3}>{formatNumber(y, digits)}</text>);
  }
  return <g>{lines}</g>;
});

/**
 * The frame ticks: one path of short cross lines at equal distance and one of small rings at
 * equal u, so a drag that moves every tick sets two attributes, not four per tick.
 */
function Ticks({ view, ticks }: { view: ViewTransform; ticks: PathTicks }) {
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
}
