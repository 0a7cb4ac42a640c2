import { memo, useCallback, useEffect, useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  insertPathKey, keyParameter, keyTangent, movePathKey, projectAt, setPathKeyTangent,
  type EvaluatedPath, type Id, type PathDoc, type Vec3,
} from '../../../document/index';
import { curveDescriptor } from '../../../engine/index';
import { evaluatedAtPlayhead, useEditor, useEvaluatedValue, usePlayhead, useSession } from '../../kit/editorContext';
import { formatNumber, gridStep } from '../../kit/format';
import type { OrthoOverlayProps } from '../../kit/orthoOverlay';
import {
  clampZoom, distanceToSegmentPx, fitView, pxToWorld, verticalAxis, withViewCoordinates, worldToPx,
  type ViewAxes, type ViewTransform,
} from '../../kit/orthoView';
import { svgPolylineOf } from '../../kit/svgPath';
import { useElementSize } from '../../kit/useElementSize';
import { useGestureDrag } from '../../kit/useGestureDrag';
import { DRAW_TOOL, useDrawTool } from './drawTool';
import { KeyMarks } from './KeyMarks';
import { ControlPolygon, CurveLine, ObjectDot, PathTicksLayer, TangentHandles } from './PathViewParts';

export interface PathViewProps {
  axes: ViewAxes;
  title: string;
  pathId: Id;
  /** Frame ticks: intervals of equal arc length (0 for none), and whether rings at equal u are drawn too. */
  tickCount: number;
  showEqualU: boolean;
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
 * The view is drawn again when it is panned, zoomed, resized or its selection changes; what a
 * drag of a key changes (the curve, ticks, keys, the object's dot) are parts that read the
 * path themselves (PathViewParts), and the handlers read the path as it is when they run.
 */
export const PathView = memo(function PathView(props: PathViewProps) {
  const { axes, title, pathId, tickCount, showEqualU, selectedKey, onSelect, frameRequest } = props;
  const editor = useEditor();
  const { store, session } = editor;
  const kind = useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.path.kind ?? null);
  const playhead = usePlayhead();
  /** The path evaluated at the playhead as it is now (a handler's, not a render's). */
  const evaluatedPathNow = (): EvaluatedPath | undefined => evaluatedAtPlayhead(store, session).paths[pathId];
  const [container, size] = useElementSize<HTMLDivElement>();
  const [view, setView] = useState<ViewTransform | null>(null);
  const lastHandlePress = useRef<{ keyId: Id; side: number; time: number } | null>(null);
  const svg = useRef<SVGSVGElement>(null);
  const drag = useGestureDrag(store);
  const a = verticalAxis(axes);
  const drawing = useSession().tool === DRAW_TOOL;
  // a drawing done, the tool is put down and the Smooth tab shows what came of it
  const draw = useDrawTool(editor, axes, () => evaluatedPathNow()?.path ?? null, () => {
    editor.session.setTool('none');
    editor.session.setView({ 'shell.tab': 'smooth' });
  });

  // frame on first layout and on request; afterwards keep the user's pan and zoom through resizes
  const framedFor = useRef(-1);
  useEffect(() => {
    if (size[0] === 0 || size[1] === 0) return;
    if (framedFor.current !== frameRequest) {
      framedFor.current = frameRequest;
      const evaluated = evaluatedAtPlayhead(store, session);
      const now = evaluated.paths[pathId];
      const all = [...(now?.path.keys.flatMap((k) => k.position) ?? []), ...(now?.samples ?? []), ...editor.framePoints(evaluated)];
      setView(fitView(axes, all, size[0], size[1]));
    } else {
      setView((v) => (v && (v.widthPx !== size[0] || v.heightPx !== size[1]) ? { ...v, widthPx: size[0], heightPx: size[1] } : v));
    }
    // the framing reads the project as it is when asked; it is not redone on every edit
  }, [size, frameRequest, axes]);

  const descriptor = kind ? curveDescriptor(kind) : null;

  const localPx = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const toWorld = (event: PointerEvent): [number, number] => {
    const [x, y] = localPx(event);
    return pxToWorld(view!, x, y);
  };
  // the path as it is at the playhead: a drag of an animated key keys it there
  const currentPath = (): PathDoc | undefined => projectAt(store.project, playhead).paths[pathId];

  const onKeyDown = (event: PointerEvent, keyId: Id, index: number) => {
    const pressed = evaluatedPathNow()?.path.keys[index];
    if (event.button !== 0 || !view || !pressed) return;
    event.stopPropagation();
    const [wx, wy] = toWorld(event);
    const p = pressed.position;
    const offset = [p[0] - wx, p[a] - wy];
    onSelect(keyId);
    drag.start(event, `Move key ${index + 1}`, (move) => {
      const key = currentPath()?.keys.find((k) => k.id === keyId);
      if (!key) return;
      const [mx, my] = toWorld(move);
      const position = withViewCoordinates(axes, key.position, mx + offset[0]!, my + offset[1]!);
      store.updateGesture((project) => movePathKey(project, pathId, keyId, position, playhead));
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
      store.apply(`Auto tangent of key ${index + 1}`, (p) => setPathKeyTangent(p, pathId, keyId, null));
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
      store.updateGesture((project) => setPathKeyTangent(project, pathId, keyId, tangent));
    });
  };
  const handleDownNow = useRef(onHandleDown);
  handleDownNow.current = onHandleDown;
  const stableHandleDown = useCallback((event: PointerEvent, keyId: Id, index: number, side: 1 | -1) => handleDownNow.current(event, keyId, index, side), []);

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
    const now = evaluatedPathNow();
    if (!now) return;
    const path = now.path;
    const keys = path.keys;
    const hit = nearestOnCurve(view!, now.samples, x, y);
    const inserting = hit !== null && hit.distancePx <= INSERT_DISTANCE_PX && keys.length >= 2;
    // a click on the curve goes in between the keys it passes there, in curve order
    const index = inserting ? keysBefore(path, hit!.u) : keys.length;
    // the coordinate this view does not show: the curve's there, or the last key's
    const hidden = axes === 'xz' ? 1 : 2;
    const depth = inserting ? hit!.point[hidden]! : (keys[keys.length - 1]?.position[hidden] ?? 0);
    const position: Vec3 = axes === 'xz' ? [wx, depth, wy] : [wx, wy, depth];
    const result = insertPathKey(store.project, pathId, index, position);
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

  // the overlays' props change only with the view: a step of a drag does not draw them again
  const startDrag = drag.start;
  const overlayProps = useMemo((): OrthoOverlayProps | null => (view ? {
    view, axes,
    toWorld: (event) => {
      const [x, y] = localPx(event);
      return pxToWorld(view, x, y);
    },
    startDrag: (event, label, onMove) => startDrag(event, label, onMove),
  } : null), [view, axes, startDrag]);

  return (
    <div className="path-view" ref={container}>
      <div className="view-title">
        {title} <span className="muted">({AXIS_NAMES[0]} →, {AXIS_NAMES[a]} {axes === 'xz' ? '↓' : '↑'})</span>
      </div>
      {view && (
        <svg ref={svg} width={size[0]} height={size[1]} data-testid={`path-view-${axes}`} onPointerDown={onBackgroundDown} {...drag.handlers}
          className={drawing ? 'drawing' : undefined}>
          <Grid view={view} />
          {descriptor?.showsControlPolygon && <ControlPolygon pathId={pathId} view={view} />}
          <CurveLine pathId={pathId} view={view} />
          {tickCount > 0 && <PathTicksLayer pathId={pathId} view={view} count={tickCount} showEqualU={showEqualU} />}
          {draw.live && <path className="live-stroke" d={svgPolylineOf(Float64Array.from(draw.live), (p, o) => worldToPx(view, p, o))} />}
          {overlayProps && editor.orthoOverlays.map(({ id, component: Overlay }) => <Overlay key={id} {...overlayProps} />)}
          <ObjectDot pathId={pathId} view={view} />
          {descriptor?.tangentHandles && selectedKey !== null && <TangentHandles pathId={pathId} view={view} selectedKey={selectedKey} onDown={stableHandleDown} />}
          <KeyMarks pathId={pathId} view={view} selectedKey={selectedKey} onDown={stableKeyDown} />
        </svg>
      )}
    </div>
  );
});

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
