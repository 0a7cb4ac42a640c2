import { useEffect, useMemo, useRef, type PointerEvent } from 'react';
import {
  gridRestPoints, meshFocusOf, planeAxes, tryDeformerNumber, updateDeformer, type DeformerDoc, type DeformedMesh,
} from '../../../document/index';
import { useEditor, useEvaluated, usePlayhead, useSession, useViewSetting } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { KeyButton } from '../../kit/KeyButton';
import { NumberField } from '../../kit/NumberField';
import { fitView, pxToWorld, worldToPx, type ViewTransform } from '../../kit/orthoView';
import { useElementSize } from '../../kit/useElementSize';
import { useGestureDrag } from '../../kit/useGestureDrag';

type Planar = Extract<DeformerDoc, { kind: 'grid' | 'polyline' }>;
const AXIS = 'xyz';

/** The plane's 2D coordinates on screen, y up: the kit's front-view transform, with (x, y) as its (x, y). */
const toPx = (view: ViewTransform, x: number, y: number): [number, number] => worldToPx(view, [x, y, 0]);

/**
 * The 2D deformations on their plane: the mesh as the stack leaves it, seen along the
 * plane's normal (filled triangles on a canvas), and over it the selected grid or skeleton,
 * at rest (dashed) and as moved (solid), its points to drag; the mesh follows live in both
 * views. The selected point's coordinates can be typed and keyed.
 */
export function Deform2DPanel() {
  const evaluated = useEvaluated();
  const playhead = usePlayhead();
  const selection = useSession().selection;
  const meshId = meshFocusOf(evaluated.project);
  const model = meshId ? evaluated.meshes[meshId] : undefined;
  if (!model) return <EmptyPanel className="deform-2d-panel" label="2D view" text="This project has no mesh." />;
  const selectedId = selection?.family === 'deform' ? selection.recordId : null;
  const planar = model.deformersAt(playhead).filter((d): d is Planar => d.kind === 'grid' || d.kind === 'polyline');
  const deformer = planar.find((d) => d.id === selectedId) ?? planar[0];
  if (!deformer) {
    return <EmptyPanel className="deform-2d-panel" label="2D view" text="Add a 2D grid or a polyline (skeleton) deformer to the stack: its points are dragged here, over the mesh seen on its plane." />;
  }
  return <PlaneView deformer={deformer} shape={model.deformedAt(playhead)} restMesh={model.base.positions} key={deformer.id} />;
}

function PlaneView({ deformer, shape, restMesh }: { deformer: Planar; shape: DeformedMesh; restMesh: Float64Array }) {
  const { store } = useEditor();
  const playhead = usePlayhead();
  const [container, [widthPx, heightPx]] = useElementSize<HTMLDivElement>();
  const canvas = useRef<HTMLCanvasElement>(null);
  const drag = useGestureDrag(store);
  const [picked, setPicked] = useViewSetting<number>(`deform.point.${deformer.id}`, 0);
  const [u, v] = planeAxes(deformer.plane);
  const rest = useMemo(() => (deformer.kind === 'grid' ? gridRestPoints(deformer.origin, deformer.size, deformer.divisions) : deformer.rest),
    // the rest layout's own arrays: an edit of the points keeps them (and the view) as they are
    deformer.kind === 'grid' ? [deformer.origin, deformer.size, deformer.divisions] : [deformer.rest, null, null]);
  const moved = deformer.points;
  const count = moved.length / 2;
  const point = Math.min(count - 1, Math.max(0, picked));

  // fitted to the rest layout and the rest mesh on the plane, so the view holds still while points are dragged
  const view = useMemo(() => {
    const extent: number[] = [];
    for (let i = 0; i < rest.length; i += 2) extent.push(rest[i]!, rest[i + 1]!, 0);
    for (let i = 0; i < restMesh.length; i += 3) extent.push(restMesh[i + u]!, restMesh[i + v]!, 0);
    return fitView('xy', extent, widthPx, heightPx);
  }, [rest, restMesh, u, v, widthPx, heightPx]);

  useEffect(() => {
    const element = canvas.current;
    // a CPU canvas: thousands of small fills are cheap in software and slow through a (software) GPU
    const context = element?.getContext('2d', { willReadFrequently: true });
    if (!element || !context || widthPx === 0) return;
    const ratio = globalThis.devicePixelRatio ?? 1;
    element.width = Math.round(widthPx * ratio);
    element.height = Math.round(heightPx * ratio);
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.clearRect(0, 0, widthPx, heightPx);
    // opaque triangles one at a time (a convex path each, which the rasterizer fills fast; one
    // path of thousands of subpaths took it about a second), then the whole drawing at half
    // opacity, so overlapping faces do not darken
    context.globalAlpha = 1;
    context.fillStyle = 'rgb(201, 178, 143)';
    const p = shape.positions, f = shape.indices;
    for (let t = 0; t < f.length; t += 3) {
      const a = 3 * f[t]!, b = 3 * f[t + 1]!, c = 3 * f[t + 2]!;
      context.beginPath();
      context.moveTo(...toPx(view, p[a + u]!, p[a + v]!));
      context.lineTo(...toPx(view, p[b + u]!, p[b + v]!));
      context.lineTo(...toPx(view, p[c + u]!, p[c + v]!));
      context.fill();
    }
  });

  const field = (i: number, axis: 0 | 1) => `points.${2 * i + axis}`;
  const setPoint = (i: number, x: number, y: number) => {
    store.updateGesture((p) => {
      let next = p;
      for (const [axis, value] of [[0, x], [1, y]] as const) {
        const result = tryDeformerNumber(next, deformer.id, field(i, axis), value, playhead);
        if ('refusal' in result) return p;
        next = result.project;
      }
      return next;
    });
  };
  const onPointDown = (event: PointerEvent, i: number) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    setPicked(i);
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    drag.start(event, `Move point ${i + 1} of ${deformer.name}`, (move) => {
      const [x, y] = pxToWorld(view, move.clientX - box.left, move.clientY - box.top);
      setPoint(i, x, y);
    });
  };
  const typed = (axis: 0 | 1, value: number): string | void => {
    const result = tryDeformerNumber(store.project, deformer.id, field(point, axis), value, playhead);
    if ('refusal' in result) return result.refusal;
    store.apply(`Set point ${point + 1} of ${deformer.name}`, () => result.project);
  };
  const reset = () => store.apply(`Reset ${deformer.name}`, (p) => updateDeformer(p, deformer.id, (d) => (d.kind === 'grid' || d.kind === 'polyline' ? { ...d, points: [...(d.kind === 'grid' ? gridRestPoints(d.origin, d.size, d.divisions) : d.rest)] } : d)));

  const lines = (points: readonly number[]): string => {
    if (deformer.kind === 'polyline') return points.reduce((d, _, i) => (i % 2 ? d : `${d}${i ? 'L' : 'M'}${toPx(view, points[i]!, points[i + 1]!).map((c) => c.toFixed(1)).join(',')}`), '');
    const [nx, ny] = deformer.divisions;
    let d = '';
    const at = (i: number, j: number) => toPx(view, points[2 * (j * (nx + 1) + i)]!, points[2 * (j * (nx + 1) + i) + 1]!).map((c) => c.toFixed(1)).join(',');
    for (let j = 0; j <= ny; j++) for (let i = 0; i <= nx; i++) d += `${i ? 'L' : 'M'}${at(i, j)}`;
    for (let i = 0; i <= nx; i++) for (let j = 0; j <= ny; j++) d += `${j ? 'L' : 'M'}${at(i, j)}`;
    return d;
  };
  return (
    <section className="panel deform-2d-panel" aria-label="2D view">
      <div className="inspector-row deform-2d-bar">
        <strong>{deformer.name}</strong>
        <span className="muted">on the {AXIS[u]}{AXIS[v]} plane ({AXIS[u]} →, {AXIS[v]} ↑); drag a point, the mesh follows</span>
        <span className="keyed-field">
          <span>point {point + 1}</span>
          {([0, 1] as const).map((axis) => (
            <span key={axis} className="keyed-field">
              <KeyButton target={{ collection: 'deformers', recordId: deformer.id, field: field(point, axis) }} value={moved[2 * point + axis]!} label={`point ${point + 1} ${AXIS[axis ? v : u]}`} />
              <NumberField label={AXIS[axis ? v : u]!} value={moved[2 * point + axis]!} digits={3} step={0.01} testId={`plane-point-${axis ? 'y' : 'x'}`} onChange={(value) => typed(axis, value)} />
            </span>
          ))}
        </span>
        <button type="button" onClick={reset} data-testid="plane-reset" title="Put every point back where it rests">Reset</button>
      </div>
      <div className="plane-view" ref={container}>
        <canvas ref={canvas} style={{ width: widthPx, height: heightPx }} aria-hidden="true" />
        {widthPx > 0 && (
          <svg width={widthPx} height={heightPx} data-testid="plane-view" {...drag.handlers}>
            <path className="plane-rest" d={lines(rest)} />
            <path className="plane-moved" d={lines(moved)} data-testid="plane-lines" />
            {Array.from({ length: count }, (_, i) => {
              const [x, y] = toPx(view, moved[2 * i]!, moved[2 * i + 1]!);
              return (
                <circle key={i} cx={x} cy={y} r={i === point ? 7 : 5.5} className={`plane-point${i === point ? ' selected' : ''}`} data-testid={`plane-point-${i}`}
                  onPointerDown={(e) => onPointDown(e, i)}>
                  <title>{`Point ${i + 1}: (${formatNumber(moved[2 * i]!, 3)}, ${formatNumber(moved[2 * i + 1]!, 3)})`}</title>
                </circle>
              );
            })}
          </svg>
        )}
      </div>
    </section>
  );
}
