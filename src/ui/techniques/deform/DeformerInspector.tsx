import {
  DEFORM_AXES, DEFORM_PLANES, deformerAt, DEFORMER_LABELS, fieldValue, renameDeformer, tryDeformerNumber, updateDeformer,
  type DeformAxis, type DeformerDoc, type DeformPlane, type Project,
} from '../../../document/index';
import { useEditor, usePlayhead, useProject, useSession } from '../../kit/editorContext';
import { KeyButton } from '../../kit/KeyButton';
import { NumberField } from '../../kit/NumberField';
import { NUMBER_SPECS } from './fields';
import { LatticeInspector } from './LatticeInspector';

/** Barr's three, which run along one of the mesh's axes. */
function isGlobal(d: DeformerDoc): d is Extract<DeformerDoc, { kind: 'taper' | 'twist' | 'bend' }> {
  return d.kind === 'taper' || d.kind === 'twist' || d.kind === 'bend';
}

/** Typed, scrubbed and keyed values of the selected deformer, as they are at the playhead. */
export function DeformerInspector({ deformer, problem }: { deformer: DeformerDoc; problem: string | null }) {
  const { store, session } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const tool = useSession().tool;
  const now = deformerAt(project, deformer.id, playhead) ?? deformer;
  const id = deformer.id;
  const scrub = (label: string) => ({ onScrubStart: () => store.beginGesture(`Drag ${label} of ${deformer.name}`), onScrubEnd: () => store.endGesture() });
  const setNumber = (field: string, label: string, value: number): string | void => {
    const result = tryDeformerNumber(store.project, id, field, value, playhead);
    if ('refusal' in result) return result.refusal;
    store.edit(`Set ${label} of ${deformer.name}`, () => result.project);
  };
  const edit = (label: string, change: (d: DeformerDoc) => DeformerDoc) => store.apply(`${label} of ${deformer.name}`, (p: Project) => updateDeformer(p, id, change));
  return (
    <div className="inspector deform-inspector" data-testid="deformer-inspector">
      <div className="inspector-row">
        <strong>{DEFORMER_LABELS[deformer.kind]}</strong>
        <input className="deformer-name" aria-label="Deformer name" defaultValue={deformer.name} key={`${id}:${deformer.name}`} maxLength={200}
          onBlur={(e) => e.target.value !== deformer.name && store.apply('Rename deformer', (p) => renameDeformer(p, id, e.target.value))}
          onKeyDown={(e) => e.key === 'Enter' && (e.target as HTMLInputElement).blur()} />
        {isGlobal(deformer) && (
          <label>axis{' '}
            <select value={deformer.axis} data-testid="deformer-axis" onChange={(e) => edit('Axis', (d) => (isGlobal(d) ? { ...d, axis: e.target.value as DeformAxis } : d))}>
              {DEFORM_AXES.map((a) => <option key={a} value={a}>{a}</option>)}
            </select>
          </label>
        )}
        {'plane' in deformer && (
          <label>plane{' '}
            <select value={deformer.plane} data-testid="deformer-plane" onChange={(e) => edit('Plane', (d) => ('plane' in d ? { ...d, plane: e.target.value as DeformPlane } : d))}>
              {DEFORM_PLANES.map((a) => <option key={a} value={a}>{a}</option>)}
            </select>
          </label>
        )}
      </div>
      <div className="inspector-row deform-numbers">
        {NUMBER_SPECS[deformer.kind].map((spec) => {
          const value = fieldValue(now, spec.field) ?? 0;
          return (
            <span key={spec.field} className="keyed-field" title={spec.help}>
              <KeyButton target={{ collection: 'deformers', recordId: id, field: spec.field }} value={value} label={spec.label} testId={`key-${spec.field}`} />
              <NumberField label={spec.label} value={value} step={spec.step} digits={spec.digits} unit={spec.unit} min={spec.min} max={spec.max}
                testId={`deformer-${spec.field}`} onChange={(v) => setNumber(spec.field, spec.label, v)} {...scrub(spec.label)} />
            </span>
          );
        })}
        {deformer.kind === 'bend' && now.kind === 'bend' && (
          <span className="muted" data-testid="bend-total">{`bends ${Math.round((now.rate * (now.yMax - now.yMin) * 180) / Math.PI)}° over the region (radius ${now.rate === 0 ? '∞' : (1 / Math.abs(now.rate)).toFixed(2)})`}</span>
        )}
      </div>
      {deformer.kind === 'warp' && (
        <div className="inspector-row">
          <NumberField label="n" value={deformer.edges} step={1} digits={0} min={0} max={500} testId="deformer-edges"
            onChange={(v) => edit('Reach', (d) => (d.kind === 'warp' ? { ...d, edges: Math.round(v) } : d))} />
          <span className="muted">edges reached; seeds: {deformer.seeds.length === 1 ? `vertex ${deformer.seeds[0]}` : `${deformer.seeds.length} vertices`}</span>
          <button type="button" className={tool === 'warp' ? 'active' : ''} data-testid="warp-tool" aria-pressed={tool === 'warp'}
            onClick={() => session.setTool(tool === 'warp' ? 'none' : 'warp')} title="In the preview: click a vertex to pull it (Shift+click adds one), drag the gizmo to pull (W)">
            Pick and pull (W)
          </button>
        </div>
      )}
      {(now.kind === 'lattice' || now.kind === 'cylinder') && <LatticeInspector lattice={now} />}
      {(deformer.kind === 'grid' || deformer.kind === 'polyline') && (
        <div className="inspector-row muted">Drag the {deformer.kind === 'grid' ? 'grid\'s points' : 'skeleton\'s points'} in the 2D view tab; the mesh follows on its {deformer.plane} plane.</div>
      )}
      {problem && <div className="inspector-row error" role="status" data-testid="deformer-problem">Left out at this time: {problem}</div>}
    </div>
  );
}
