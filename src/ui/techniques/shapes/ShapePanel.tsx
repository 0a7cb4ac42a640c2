import { useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  addShape, evaluateShape, keyOutline, removeShapeKey, setShapeKeyTime, setShapeOptions,
  type Project, type ShapeDoc,
} from '../../../document/index';
import { goToTime, useEditor, usePlayhead, useProject, useSession } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { NumberField } from '../../kit/NumberField';
import { fitView, pxToWorld, worldToPx, type ViewTransform } from '../../kit/orthoView';
import { useElementSize } from '../../kit/useElementSize';

/** The tool that draws a key outline at the playhead in the shape view. */
export const OUTLINE_TOOL = 'draw-outline';

/** 2 numbers a point as the 3-number points the view's transform reads (z = 0). */
const as3 = (p: ArrayLike<number>) => { const out = new Float64Array((p.length / 2) * 3); for (let i = 0; i < p.length / 2; i++) { out[3 * i] = p[2 * i]!; out[3 * i + 1] = p[2 * i + 1]!; } return out; };

function svgOutline(view: ViewTransform, p: ArrayLike<number>, closed: boolean): string {
  let d = '';
  for (let i = 0; i < p.length / 2; i++) {
    const [x, y] = worldToPx(view, [p[2 * i]!, p[2 * i + 1]!, 0]);
    d += `${i ? 'L' : 'M'}${x.toFixed(1)} ${y.toFixed(1)}`;
  }
  return closed && d ? `${d}Z` : d;
}

/**
 * 2D shape keys (the chapter's keyframed curves): the shape's key outlines, the in-betweens
 * as onion skin every other frame, and the outline now; Draw outline (D) keys what is drawn
 * at the playhead (any number of points; one undo step), the keys listed with typed frames.
 */
export function ShapePanel() {
  const { store, session, notify } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const tool = useSession().tool;
  const [holder, [width, height]] = useElementSize<HTMLDivElement>();
  const [live, setLive] = useState<number[] | null>(null);
  const [frameRequest, setFrameRequest] = useState(0);
  const recording = useRef<{ points: number[]; lastPx: [number, number] } | null>(null);
  const shape: ShapeDoc | undefined = Object.values(project.shapes)[0];
  const evaluated = shape ? evaluateShape(shape) : null;
  const drawing = tool === OUTLINE_TOOL;
  const view = useMemo(() => {
    if (width === 0 || height === 0) return null;
    const all = shape ? shape.keys.flatMap((k) => Array.from(as3(k.points))) : [];
    return fitView('xy', all.length ? all : [-3, -1, 0, 3, 4, 0], width, height);
    // framed on the keys when the panel opens, a key is added or removed, or Frame is pressed
  }, [width, height, shape?.keys.length, frameRequest]);
  const fps = project.fps;
  const now = evaluated?.at(playhead) ?? null;
  const onion = useMemo(() => {
    if (!evaluated?.keys) return [];
    const { startTime, endTime } = evaluated.keys;
    const out: Float64Array[] = [];
    for (let f = Math.ceil(startTime * fps); f <= endTime * fps; f += 2) out.push(evaluated.at(f / fps)!);
    return out;
  }, [evaluated, fps]);

  const local = (e: PointerEvent) => { const r = (e.currentTarget as Element).getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top] as [number, number]; };
  const onDown = (e: PointerEvent) => {
    if (!drawing || !view || e.button !== 0) return;
    (e.currentTarget as Element).setPointerCapture(e.pointerId);
    const px = local(e);
    recording.current = { points: [...pxToWorld(view, px[0], px[1])], lastPx: px };
    setLive(recording.current.points.slice());
  };
  const onMove = (e: PointerEvent) => {
    const r = recording.current;
    if (!r || !view) return;
    const px = local(e);
    if (Math.hypot(px[0] - r.lastPx[0], px[1] - r.lastPx[1]) < 2) return;
    r.lastPx = px;
    r.points.push(...pxToWorld(view, px[0], px[1]));
    setLive(r.points.slice());
  };
  const onUp = () => {
    const r = recording.current;
    recording.current = null;
    setLive(null);
    if (!r) return;
    let base = store.project, id = shape?.id;
    if (!id) { const made = addShape(base, 'Shape', true); base = made.project; id = made.shapeId; }
    const result = keyOutline(base, id, playhead, r.points);
    if ('refusal' in result) {
      notify({ kind: 'error', text: `The outline was not keyed: ${result.refusal} (drag a longer line). Nothing was changed.` });
      return;
    }
    store.apply(`Key the outline at frame ${Math.round(playhead * fps)}`, () => result.project);
  };
  const apply = (label: string, change: (p: Project) => Project) => store.apply(label, change);
  return (
    <section className="panel shape-panel" aria-label="Shape keys">
      <header className="panel-header">
        <h2>Shape keys</h2>
        <button type="button" data-testid="outline-tool" className={drawing ? 'active' : ''} aria-pressed={drawing}
          onClick={() => session.setTool(drawing ? 'none' : OUTLINE_TOOL)} title="Draw an outline here: it is keyed at the playhead (D)">{drawing ? 'Drawing…' : 'Draw outline'}</button>
        {shape && (
          <>
            <label><input type="checkbox" data-testid="shape-closed" checked={shape.closed} onChange={(e) => apply(e.target.checked ? 'Close the outlines' : 'Open the outlines', (p) => setShapeOptions(p, shape.id, { closed: e.target.checked }))} /> closed</label>
            <label>In time{' '}
              <select data-testid="shape-temporal" value={shape.temporal} onChange={(e) => apply('Change the in-betweens', (p) => setShapeOptions(p, shape.id, { temporal: e.target.value as ShapeDoc['temporal'] }))}>
                <option value="linear">linear</option><option value="catmull-rom">Catmull-Rom</option>
              </select>
            </label>
          </>
        )}
        <span className="spacer" />
        <button type="button" onClick={() => setFrameRequest((n) => n + 1)} title="Frame every key outline">Frame</button>
      </header>
      <p className={evaluated?.error ? 'status-line error' : 'status-line muted'} data-testid="shape-status">
        {evaluated?.error ?? (shape
          ? `${shape.keys.length} key outlines (${shape.keys.map((k) => k.points.length / 2).join(', ')} points), in correspondence by arc length${evaluated?.keys ? `: ${evaluated.keys.samples} points each` : ''}`
          : 'No shape yet: Draw outline, then drag an outline here; move the playhead and draw the next.')}
      </p>
      <div className="shape-view" ref={holder}>
        {view && (
          <svg width={width} height={height} data-testid="shape-view" className={drawing ? 'drawing' : undefined} onPointerDown={onDown} onPointerMove={onMove} onPointerUp={onUp}>
            <line className="shape-floor" x1={0} x2={width} y1={worldToPx(view, [0, 0, 0])[1]} y2={worldToPx(view, [0, 0, 0])[1]} />
            {onion.map((p, i) => <path key={i} className="shape-onion" d={svgOutline(view, p, shape!.closed)} />)}
            {shape?.keys.map((k) => <path key={k.id} className="shape-key-outline" d={svgOutline(view, k.points, shape.closed)} />)}
            {now && <path className="shape-now" data-testid="shape-now" d={svgOutline(view, now, shape!.closed)} />}
            {live && <path className="live-stroke" d={svgOutline(view, live, false)} />}
          </svg>
        )}
      </div>
      {shape && shape.keys.length > 0 && (
        <ol className="shape-keys" data-testid="shape-keys">
          {shape.keys.map((k, i) => (
            <li key={k.id}>
              <button type="button" className="link" onClick={() => goToTime(store, session, k.timeSec)}>key {i + 1}</button>
              <NumberField label="frame" value={k.timeSec * fps} step={1} digits={1} min={0} testId={`shape-key-frame-${i}`}
                onChange={(v) => { const r = setShapeKeyTime(store.project, shape.id, k.id, v / fps); if ('refusal' in r) return r.refusal; apply('Move a shape key', () => r.project); }} />
              <span className="muted">{k.points.length / 2} points · {formatNumber(k.timeSec, 2)} s</span>
              <button type="button" aria-label={`Remove key ${i + 1}`} onClick={() => apply('Remove a shape key', (p) => removeShapeKey(p, shape.id, k.id))}>×</button>
            </li>
          ))}
        </ol>
      )}
    </section>
  );
}
