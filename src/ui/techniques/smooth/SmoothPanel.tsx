import {
  evaluateStroke, focusOf, SMOOTHING_KERNELS, SMOOTHING_METHODS, strokeOfPath, updateStroke,
  type EvaluatedStroke, type SmoothingDoc, type SmoothingMethod, type StrokeDoc,
} from '../../../document/index';
import { useEditor, useProject } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { NumberField } from '../../kit/NumberField';
import { fitView, worldToPx } from '../../kit/orthoView';
import { svgPolylineOf } from '../../kit/svgPath';
import { useElementSize } from '../../kit/useElementSize';

const METHOD_LABELS: Record<SmoothingMethod, string> = {
  none: 'none (as drawn)',
  average: 'average with neighbours (¼, ½, ¼)',
  cubic: 'cubic estimate from four neighbours',
  convolution: 'convolution (area weights)',
};

/**
 * The path drawn by hand, smoothed: the chapter's smoothers with their settings, the drawing
 * as drawn and as smoothed one over the other with the keys fitted to it, and what came of
 * it (points, keys, largest distance, wiggles before and after). Every change fits the
 * path's keys again: one undo step.
 */
export function SmoothPanel() {
  const { store, notify } = useEditor();
  const project = useProject();
  const { pathId } = focusOf(project);
  const stroke = pathId ? strokeOfPath(project, pathId) : null;
  const path = pathId ? project.paths[pathId] : undefined;
  if (!stroke || !path) {
    return <EmptyPanel className="smooth-panel" label="Smooth" text="No drawn path yet: press Draw (D) in the Path panel and drag in its Top or Front view. The drawing comes here to be smoothed and fitted with keys." />;
  }
  const result = evaluateStroke(stroke, path.kind, path.parameterization);
  const change = (label: string, edit: Parameters<typeof updateStroke>[2]): string | void => {
    const next = updateStroke(store.project, stroke.id, edit);
    if ('refusal' in next) {
      notify({ kind: 'error', text: `${label}: ${next.refusal}. The path was not changed.` });
      return next.refusal;
    }
    store.apply(label, () => next.project);
  };
  const smoothing = (field: keyof SmoothingDoc, value: SmoothingDoc[keyof SmoothingDoc]) => change(`Smoothing ${field}`, { smoothing: { [field]: value } });
  const s = stroke.smoothing;
  return (
    <section className="panel smooth-panel" aria-label="Smooth">
      <header className="panel-header">
        <h2>Smooth</h2>
        <label>Method{' '}
          <select data-testid="smooth-method" value={s.method} onChange={(e) => smoothing('method', e.target.value as SmoothingMethod)}>
            {SMOOTHING_METHODS.map((m) => <option key={m} value={m}>{METHOD_LABELS[m]}</option>)}
          </select>
        </label>
        {s.method === 'convolution' && (
          <>
            <label>Kernel{' '}
              <select data-testid="smooth-kernel" value={s.kernel} onChange={(e) => smoothing('kernel', e.target.value as SmoothingDoc['kernel'])}>
                {SMOOTHING_KERNELS.map((k) => <option key={k} value={k}>{k}</option>)}
              </select>
            </label>
            <NumberField label="width" value={s.width} step={0.05} digits={3} min={0} testId="smooth-width" onChange={(v) => smoothing('width', v)} />
          </>
        )}
        {s.method === 'cubic' && (
          <label>Ends{' '}
            <select data-testid="smooth-ends" value={s.ends} onChange={(e) => smoothing('ends', e.target.value as SmoothingDoc['ends'])}>
              <option value="parabolic">parabolic (the chapter's)</option>
              <option value="fixed">fixed</option>
            </select>
          </label>
        )}
        {s.method !== 'none' && <NumberField label="passes" value={s.iterations} step={1} digits={0} min={1} max={50} testId="smooth-iterations" onChange={(v) => smoothing('iterations', Math.round(v))} />}
        <NumberField label="tolerance" value={stroke.tolerance} step={0.01} digits={3} min={0} testId="smooth-tolerance"
          onChange={(v) => change('Fit tolerance', { tolerance: v })} />
        <label title="Each key takes the time the pen passed it (scaled to the shot), and the path's object moves by key times">
          <input type="checkbox" data-testid="smooth-speed" checked={stroke.speedFromDrawing} onChange={(e) => change(e.target.checked ? 'Speed from the drawing' : 'Speed not from the drawing', { speedFromDrawing: e.target.checked })} />
          {' '}speed from the drawing
        </label>
      </header>
      <Summary stroke={stroke} result={result} />
      <StrokePicture result={result} />
    </section>
  );
}

function Summary({ stroke, result }: { stroke: StrokeDoc; result: EvaluatedStroke }) {
  const seconds = result.timesSec[result.timesSec.length - 1] ?? 0;
  if (result.error) return <p className="status-line error" role="alert" data-testid="smooth-error">{result.error}</p>;
  const fit = result.fit!;
  return (
    <p className="status-line" data-testid="smooth-summary">
      {result.raw.length / 3} points drawn in {formatNumber(seconds, 2)} s · wiggles <span data-testid="wiggles-raw">{result.wiggles.raw}</span> as drawn,{' '}
      <span data-testid="wiggles-smoothed">{result.wiggles.smoothed}</span> smoothed · <span data-testid="fitted-keys">{fit.keys.length}</span> {result.kind} keys within{' '}
      {formatNumber(fit.maxError, 3)} (tolerance {formatNumber(stroke.tolerance, 3)})
    </p>
  );
}

/** The drawing as drawn (grey), smoothed (orange), and the fitted keys on their curve (blue), in the view it was drawn in. */
function StrokePicture({ result }: { result: EvaluatedStroke }) {
  const [holder, [width, height]] = useElementSize<HTMLDivElement>();
  const view = width > 0 && height > 0 ? fitView(result.plane, result.raw, width, height) : null;
  const line = (points: ArrayLike<number>) => (view ? svgPolylineOf(points, (p, o) => worldToPx(view, p, o)) : '');
  const curve = result.fit ? sampleCurve(result) : null;
  return (
    <div className="smooth-picture" ref={holder}>
      {view && (
        <svg width={width} height={height} data-testid="smooth-picture">
          <path className="stroke-raw" d={line(result.raw)} />
          {result.smoothed && <path className="stroke-smoothed" d={line(result.smoothed)} />}
          {curve && <path className="stroke-fit" d={line(curve)} />}
          {result.fit?.keys.map((k, i) => {
            const [x, y] = worldToPx(view, k);
            return <circle key={i} className="stroke-key" cx={x} cy={y} r={4} />;
          })}
        </svg>
      )}
      <p className="smooth-legend muted">grey: as drawn · orange: smoothed · blue: the path through its {result.fit?.keys.length ?? 0} fitted keys ({result.plane === 'xz' ? 'Top' : 'Front'} view)</p>
    </div>
  );
}

/** The fitted curve at 400 parameters, to draw. */
function sampleCurve(result: EvaluatedStroke): Float64Array {
  return result.fit!.curve.pointsInto(Array.from({ length: 401 }, (_, i) => i / 400), new Float64Array(3 * 401));
}
