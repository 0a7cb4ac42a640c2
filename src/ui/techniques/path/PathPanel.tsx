import { memo, useCallback, useMemo, useState, useSyncExternalStore } from 'react';
import {
  effectiveParameterization, isClosed, setClosed, setParameterization, setPathKind,
  type Id, type PathDoc,
} from '../../../document/index';
import { arcLength, ARC_LENGTH_METHODS, CURVE_KINDS, curveDescriptor, InvalidInputError, type ArcLengthMethod, type CurveKind } from '../../../engine/index';
import { useEditor, useEvaluatedValue, useFocus, useSettledValue, useViewSetting } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { DrawToggle } from './DrawToggle';
import { formatNumber } from '../../kit/format';
import { describeCurveProblem } from '../../kit/messages';
import { NumberField } from '../../kit/NumberField';
import { CURVE_INFO } from './curveInfo';
import { KeyInspector } from './KeyInspector';
import { PathView } from './PathView';

/**
 * The path editor: the curve kind and its options, the path in a top and a front view
 * with ticks at equal arc length (and at equal u, to compare), the length, and the
 * selected key's values.
 */
export function PathPanel() {
  const { pathId } = useFocus();
  const exists = useEvaluatedValue((evaluated) => pathId !== null && evaluated.paths[pathId] !== undefined);
  if (!pathId || !exists) {
    return <EmptyPanel className="path-panel" label="Path" text="This project has no path to edit." />;
  }
  return <PathEditor pathId={pathId} />;
}

/**
 * Drawn again when what it shows of the path changes (its kind, spacing, closed, why it does
 * not work), not on every step of a key's drag: the views' parts that the drag moves read the
 * path themselves, and the readouts (the key's numbers, the length, the six methods) follow
 * the drag when it rests or ends (issue 16, defect 10).
 */
function PathEditor({ pathId }: { pathId: Id }) {
  const editor = useEditor();
  const { session } = editor;
  const kind = useEvaluatedValue((evaluated) => evaluated.paths[pathId]?.path.kind ?? 'catmull-rom');
  const parameterization = useEvaluatedValue((evaluated) => {
    const path = evaluated.paths[pathId]?.path;
    return path ? effectiveParameterization(path) ?? null : null;
  });
  const closed = useEvaluatedValue((evaluated) => {
    const path = evaluated.paths[pathId]?.path;
    return path ? isClosed(path) : false;
  });
  const problem = useEvaluatedValue((evaluated) => {
    const path = evaluated.paths[pathId];
    return path?.error ? describeCurveProblem(path.path, path.error) : null;
  });
  const selectedKey = useSelectedPathKey(pathId);
  const onSelect = useCallback((keyId: Id | null) => session.select(keyId === null ? null : { family: 'path', recordId: pathId, keyId }), [session, pathId]);
  const [tickCount, setTickCount] = useViewSetting('path.ticks', 20);
  const [showEqualU, setShowEqualU] = useViewSetting('path.equalU', true);
  const [framePresses, setFramePresses] = useState(0);
  const frameRequest = framePresses + editor.frameRequest;
  const frame = useCallback(() => setFramePresses((n) => n + 1), []);
  const info = CURVE_INFO[kind];

  return (
    <section className="panel path-panel" aria-label="Path">
      <PathHeader pathId={pathId} kind={kind} parameterization={parameterization} closed={closed} onFrame={frame} />
      <p className="curve-summary">
        <strong>{info.label}.</strong> {info.summary}
      </p>
      {/* the line is always there, so a message coming or going never moves the views */}
      <p className={problem ? 'error status-line' : 'status-line'} role={problem ? 'alert' : undefined} title={problem ?? undefined} data-testid={problem ? 'curve-error' : undefined}>{problem ?? '\u00a0'}</p>
      <div className="path-views">
        {(['xz', 'xy'] as const).map((axes) => (
          <PathView key={axes} axes={axes} title={axes === 'xz' ? 'Top' : 'Front'} pathId={pathId} tickCount={Math.max(0, tickCount)} showEqualU={showEqualU}
            selectedKey={selectedKey} onSelect={onSelect} frameRequest={frameRequest} />
        ))}
      </div>
      <div className="legend">
        <span><i className="swatch curve-swatch" /> path</span>
        <span><i className="swatch tick-swatch" />{' '}
          <NumberField label="Ticks" value={tickCount} step={1} min={0} max={200} digits={0} testId="tick-count" onChange={(v) => setTickCount(Math.round(v))} />
          {' '}at equal arc length</span>
        <EqualUToggle checked={showEqualU} onChange={setShowEqualU} />
        {editor.orthoOverlays.map(({ id, legend: Legend }) => (Legend ? <Legend key={id} /> : null))}
        <PathLength pathId={pathId} />
      </div>
      <KeyInspector pathId={pathId} selectedKey={selectedKey} onSelect={onSelect} />
      <ArcLengthMethods pathId={pathId} />
    </section>
  );
}

/** The selected key of this path, or null. */
function useSelectedPathKey(pathId: Id): Id | null {
  const { session } = useEditor();
  return useSyncExternalStore(session.subscribe, () => {
    const selection = session.getSnapshot().selection;
    return selection?.family === 'path' && selection.recordId === pathId ? selection.keyId : null;
  });
}

/** The path's length, a readout: it follows a drag when the drag rests or ends. */
function PathLength({ pathId }: { pathId: Id }) {
  const length = useSettledValue((evaluated) => evaluated.paths[pathId]?.arcLength?.length ?? null);
  return length !== null && <span data-testid="path-length">length {formatNumber(length, 4)}</span>;
}

/**
 * The panel's header (the curve kind, its spacing, closed, Draw, Frame): its own component,
 * drawn again only when one of those changes, not on every step of a key's drag (issue 16,
 * defect 10).
 */
const PathHeader = memo(function PathHeader({ pathId, kind, parameterization, closed, onFrame }: {
  pathId: Id; kind: CurveKind; parameterization: PathDoc['parameterization'] | null; closed: boolean; onFrame: () => void;
}) {
  const { store } = useEditor();
  const descriptor = curveDescriptor(kind);
  const parameterizations = descriptor.parameterizations;
  return (
    <header className="panel-header">
      <h2>Path</h2>
      <label>
        Curve{' '}
        <select value={kind} data-testid="curve-kind" onChange={(e) => store.apply('Change curve kind', (p) => setPathKind(p, pathId, e.target.value as CurveKind))}>
          {CURVE_KINDS.map((kind) => <option key={kind} value={kind}>{CURVE_INFO[kind].label}</option>)}
        </select>
      </label>
      <label title={parameterizations ? 'How knots are spaced along the curve' : 'Only Catmull-Rom and blended parabolas have a knot spacing'}>
        Spacing{' '}
        <select value={parameterization ?? ''} disabled={!parameterizations} data-testid="parameterization"
          onChange={(e) => store.apply('Change knot spacing', (p) => setParameterization(p, pathId, e.target.value as PathDoc['parameterization']))}>
          {!parameterizations && <option value="">—</option>}
          {parameterizations?.map((kind) => <option key={kind} value={kind}>{kind}</option>)}
        </select>
      </label>
      <ClosedToggle pathId={pathId} closed={closed} closable={descriptor.closable} />
      <span className="spacer" />
      <DrawToggle />
      <button type="button" data-testid="path-frame" onClick={onFrame} title="Frame the whole path in both views">Frame</button>
    </header>
  );
});

/*
 * The panel's checkboxes as components of their own, drawn again only when their value
 * changes: React sets an input's name and type again on every update it commits (and the
 * browser restyles it), and the panel is drawn on every step of a key's drag.
 */
const ClosedToggle = memo(function ClosedToggle({ pathId, closed, closable }: { pathId: Id; closed: boolean; closable: boolean }) {
  const { store } = useEditor();
  return (
    <label title={closable ? 'Join the last key back to the first' : 'Only Catmull-Rom and Kochanek-Bartels paths close'}>
      <input type="checkbox" checked={closed} disabled={!closable} data-testid="closed"
        onChange={(e) => store.apply(e.target.checked ? 'Close path' : 'Open path', (p) => setClosed(p, pathId, e.target.checked))} />{' '}
      Closed
    </label>
  );
});

const EqualUToggle = memo(function EqualUToggle({ checked, onChange }: { checked: boolean; onChange: (checked: boolean) => void }) {
  return (
    <label title="Dots at equal steps in the curve parameter u: uneven where the speed along the curve varies, which is why motion is reparameterized by arc length">
      <input type="checkbox" checked={checked} onChange={(e) => onChange(e.target.checked)} /> <i className="swatch u-swatch" /> equal steps in u
    </label>
  );
});

const METHOD_LABELS: Record<ArcLengthMethod, string> = {
  analytic: 'Analytic',
  'forward-differencing': 'Forward differencing (1000 steps: the supersampling points, by additions)',
  supersampling: 'Supersampling (1000 samples)',
  adaptive: 'Adaptive subdivision (chords)',
  gauss: 'Gauss-Legendre (16 points per segment)',
  'adaptive-gauss': 'Adaptive Gauss (default)',
};

/**
 * The chapter's six arc-length methods on this path, side by side, with their error: measured
 * again when a drag ends, not on every step of it (nor when it rests).
 */
function ArcLengthMethods({ pathId }: { pathId: Id }) {
  // open or shut is a view setting: remembered, and the gallery's arc-length card opens it
  const [open, setOpen] = useViewSetting('path.methods', false);
  const curve = useSettledValue((evaluated) => evaluated.paths[pathId]?.curve ?? null, { idle: false });
  const rows = useMemo(() => {
    if (!open || !curve) return [];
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
  // always there, so the views keep their size when the path starts or stops working
  if (!curve) {
    return <details className="methods" aria-disabled="true"><summary>Arc length by each method</summary><p className="muted">Once the path works, its length by each of the six methods shows here.</p></details>;
  }
  return (
    <details className="methods" open={open} data-testid="arc-length-methods" onToggle={(e) => {
      const now = (e.target as HTMLDetailsElement).open;
      if (now !== open) setOpen(now);
    }}>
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
                    <td>{row.ms >= 0.1 ? `${row.ms.toFixed(1)} ms` : '< 0.1 ms'}</td>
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
