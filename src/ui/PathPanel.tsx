import { useMemo, useRef, useState } from 'react';
import {
  CLOSABLE_KINDS, PARAMETERIZATIONS, setClosed, setParameterization, setPathKind,
  type PathDoc, type ProjectStore,
} from '../document/index';
import { arcLength, ARC_LENGTH_METHODS, CURVE_KINDS, InvalidInputError, type ArcLengthMethod, type Curve, type CurveKind } from '../engine/index';
import { CURVE_INFO } from './curveInfo';
import { KeyInspector } from './KeyInspector';
import { NumberField } from './NumberField';
import type { CurveModel } from './pathModel';
import { PathView, type CameraTarget, type PathTicks } from './PathView';
import { formatNumber } from './viewMath';
import type { ViewState } from './viewState';

export interface PathPanelProps {
  store: ProjectStore;
  path: PathDoc;
  model: CurveModel;
  objectPosition: Float64Array | null;
  selected: number | null;
  onSelect: (index: number | null) => void;
  viewState: ViewState;
  onViewState: (change: Partial<ViewState>) => void;
  /** Changing this frames both views on the path again (a new project came in). */
  frameRequest: number;
  /** The camera's target, drawn and dragged in both views (null: it looks along the path). */
  target: CameraTarget | null;
}

/**
 * The path editor: the curve kind and its options, the path in a top and a side view
 * with ticks at equal arc length (and at equal u, to compare), the length, and the
 * selected key's values.
 */
export function PathPanel(props: PathPanelProps) {
  const { store, path, model, selected, onSelect, viewState, onViewState, objectPosition } = props;
  const [framePresses, setFrameRequest] = useState(0);
  const frameRequest = framePresses + props.frameRequest;
  const ticks = useMemo(() => computeTicks(model, viewState.tickCount, viewState.showEqualU), [model, viewState.tickCount, viewState.showEqualU]);
  const parameterizations = PARAMETERIZATIONS[path.kind];
  const info = CURVE_INFO[path.kind];

  return (
    <section className="panel path-panel" aria-label="Path">
      <header className="panel-header">
        <h2>Path</h2>
        <label>
          Curve{' '}
          <select
            value={path.kind}
            data-testid="curve-kind"
            onChange={(e) => store.apply('Change curve kind', (p) => setPathKind(p, e.target.value as CurveKind))}
          >
            {CURVE_KINDS.map((kind) => <option key={kind} value={kind}>{CURVE_INFO[kind].label}</option>)}
          </select>
        </label>
        <label title={parameterizations ? 'How knots are spaced along the curve' : 'Only Catmull-Rom and blended parabolas have a knot spacing'}>
          Spacing{' '}
          <select
            value={parameterizations ? path.parameterization : ''}
            disabled={!parameterizations}
            data-testid="parameterization"
            onChange={(e) => store.apply('Change knot spacing', (p) => setParameterization(p, e.target.value as PathDoc['parameterization']))}
          >
            {!parameterizations && <option value="">—</option>}
            {parameterizations?.map((kind) => <option key={kind} value={kind}>{kind}</option>)}
          </select>
        </label>
        <label title={CLOSABLE_KINDS.has(path.kind) ? 'Join the last key back to the first' : 'Only Catmull-Rom and Kochanek-Bartels paths close'}>
          <input
            type="checkbox"
            checked={path.closed}
            disabled={!CLOSABLE_KINDS.has(path.kind)}
            data-testid="closed"
            onChange={(e) => store.apply(e.target.checked ? 'Close path' : 'Open path', (p) => setClosed(p, e.target.checked))}
          />{' '}
          Closed
        </label>
        <span className="spacer" />
        <NumberField label="Ticks" value={viewState.tickCount} step={1} min={0} max={200} digits={0} testId="tick-count"
          onChange={(v) => onViewState({ tickCount: Math.round(v) })} />
        <label>
          <input type="checkbox" checked={viewState.showEqualU} onChange={(e) => onViewState({ showEqualU: e.target.checked })} /> equal-u dots
        </label>
        <button type="button" onClick={() => setFrameRequest((n) => n + 1)} title="Frame the whole path in both views">Frame</button>
      </header>
      <p className="curve-summary">
        <strong>{info.label}.</strong> {info.summary}
      </p>
      {model.curveError && <p className="error" role="alert" data-testid="curve-error">{model.curveError}</p>}
      <div className="path-views">
        {(['xz', 'xy'] as const).map((axes) => (
          <PathView
            key={axes} axes={axes} title={axes === 'xz' ? 'Top' : 'Front'} store={store} path={path} model={model}
            ticks={ticks} selected={selected} onSelect={onSelect} frameRequest={frameRequest} objectPosition={objectPosition}
            target={props.target}
          />
        ))}
      </div>
      <div className="legend">
        <span><i className="swatch curve-swatch" /> path</span>
        {ticks && <span><i className="swatch tick-swatch" /> ticks every 1/{viewState.tickCount} of the length</span>}
        {ticks?.atEqualU && <span><i className="swatch u-swatch" /> equal steps in u: uneven where speed along the curve varies</span>}
        {props.target && <span><i className="swatch target-swatch" /> {props.target.kind === 'point' ? 'what the camera looks at' : 'the camera\'s target path'} (drag it)</span>}
        {model.arcLength && <span data-testid="path-length">length {formatNumber(model.arcLength.length, 4)}</span>}
      </div>
      <KeyInspector store={store} path={path} selected={selected} onSelect={onSelect} />
      {model.curve && <ArcLengthMethods curve={model.curve} busy={store.inGesture} />}
    </section>
  );
}

function computeTicks(model: CurveModel, count: number, showEqualU: boolean): PathTicks | null {
  const { curve, arcLength } = model;
  if (!curve || !arcLength || count <= 0) return null;
  const atEqualDistance = new Float64Array((count + 1) * 3);
  const tangents = new Float64Array((count + 1) * 3);
  const tangent = new Float64Array(3);
  for (let i = 0; i <= count; i++) {
    const u = arcLength.parameterAt((arcLength.length * i) / count);
    curve.point(u, atEqualDistance.subarray(i * 3, i * 3 + 3));
    curve.derivative(u, tangent);
    tangents.set(tangent, i * 3);
  }
  const atEqualU = showEqualU ? curve.pointsInto(new Float64Array(count + 1).map((_, i) => i / count), new Float64Array((count + 1) * 3)) : null;
  return { atEqualDistance, tangentsAtEqualDistance: tangents, atEqualU };
}

const METHOD_LABELS: Record<ArcLengthMethod, string> = {
  analytic: 'Analytic',
  'forward-differencing': 'Forward differencing (1000 steps: the supersampling points, by additions)',
  supersampling: 'Supersampling (1000 samples)',
  adaptive: 'Adaptive subdivision (chords)',
  gauss: 'Gauss-Legendre (16 points per segment)',
  'adaptive-gauss': 'Adaptive Gauss (default)',
};

/** The chapter's six arc-length methods on this path, side by side, with their error. */
function ArcLengthMethods({ curve: live, busy }: { curve: Curve; busy: boolean }) {
  const [open, setOpen] = useState(false);
  // measured again when a drag ends, not on every step of it
  const settled = useRef(live);
  if (!busy) settled.current = live;
  const curve = settled.current;
  const rows = useMemo(() => {
    if (!open) return [];
    const reference = arcLength(curve);
    return ARC_LENGTH_METHODS.map((method) => {
      const started = performance.now();
      try {
        const value = arcLength(curve, { method });
        return { method, value, error: Math.abs(value - reference) / reference, ms: performance.now() - started, note: null };
      } catch (error) {
        if (!(error instanceof InvalidInputError)) throw error;
        return { method, value: NaN, error: NaN, ms: 0, note: method === 'analytic' ? 'only for straight segments (a polyline)' : error.message };
      }
    });
  }, [curve, open]);
  return (
    <details className="methods" onToggle={(e) => setOpen((e.target as HTMLDetailsElement).open)}>
      <summary>Arc length by each method</summary>
      {open && (
        <table>
          <thead><tr><th>method</th><th>length</th><th>relative error</th><th>time</th></tr></thead>
          <tbody>
            {rows.map((row) => (
              <tr key={row.method}>
                <td>{METHOD_LABELS[row.method]}</td>
                {row.note ? <td colSpan={3} className="muted">{row.note}</td> : (
                  <>
                    <td>{row.value.toFixed(9)}</td>
                    <td>{row.method === 'adaptive-gauss' ? 'reference' : row.error.toExponential(1)}</td>
                    <td>{row.ms >= 0.1 ? `${row.ms.toFixed(1)} ms` : "< 0.1 ms"}</td>
                  </>
                )}
              </tr>
            ))}
          </tbody>
        </table>
      )}
    </details>
  );
}
