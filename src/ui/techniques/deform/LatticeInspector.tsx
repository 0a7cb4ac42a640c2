import {
  fitLattice, inJoin, keyField, LATTICE_MIRROR_VIEW, meshFocusOf, resetLatticePoints, setDeformerNumbers, setLatticeDivisions, verticesOutsideLattice,
  type DeformerDoc, type Project,
} from '../../../document/index';
import { LATTICE_PART_TOOL, LATTICE_POINTS } from '../../../preview/layers/lattice';
import { useEditor, useEvaluated, usePlayhead, useSession, useViewSetting } from '../../kit/editorContext';
import { NumberField } from '../../kit/NumberField';
import { LatticeRelations } from './LatticeRelations';

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' | 'cylinder' }>;

/**
 * A lattice's own controls: its l, m, n (binding it anew), fitting it round the mesh (turned
 * about the vertical first, if wanted), the selection of control points (pick them in the
 * preview: click, Shift+click, B and a box) moved by typed offsets, reset, mirrored, and the
 * whole lattice keyed at the playhead.
 */
export function LatticeInspector({ lattice }: { lattice: LatticeDoc }) {
  const { store, session, notify } = useEditor();
  const evaluated = useEvaluated();
  const playhead = usePlayhead();
  const { selection, tool } = useSession();
  const [turnDeg, setTurnDeg] = useViewSetting<number>('lattice.turnDeg', 0);
  const [mirror, setMirror] = useViewSetting<boolean>(LATTICE_MIRROR_VIEW, false);
  const [offset, setOffset] = useViewSetting<number>('lattice.offset', 0.1);
  const meshId = meshFocusOf(evaluated.project);
  const model = meshId ? evaluated.meshes[meshId] : undefined;
  const count = lattice.points.length / 3;
  const picked = selection?.family === 'deform' && selection.recordId === lattice.id && selection.part === LATTICE_POINTS ? (selection.items ?? []) : [];
  const outside = model && lattice.kind === 'lattice' ? verticesOutsideLattice(model, lattice) : null;
  // a joined pair shares a face: its frame and divisions stay as they are while it is joined
  const joined = inJoin(evaluated.project, lattice.id);
  const frameLocked = joined ? 'Joined lattices keep their frame and divisions (they share a face): Unjoin first' : null;
  // binding anew (other l, m, n; fitting) gives every index another point: its point keys go
  const pointTracks = Object.values(evaluated.project.tracks).filter((t) => t.target.recordId === lattice.id && t.target.field.startsWith('points.')).length;
  const rebind = (label: string, change: (p: Project) => Project) => {
    apply(label, change);
    if (pointTracks > 0) notify({ kind: 'info', text: `${label}: the lattice is bound anew, so the keys of its points (${pointTracks} tracks) were let go. Undo (Ctrl+Z) brings them back.` });
  };
  const apply = (label: string, change: (p: Project) => Project) => store.apply(`${label} (${lattice.name})`, change);
  const selectAll = (all: boolean) => session.select({ family: 'deform', recordId: lattice.id, part: LATTICE_POINTS, keyId: null, items: all ? Array.from({ length: count }, (_, i) => i) : [] });
  const moveBy = (axis: number, sign: number) => apply(`Move ${picked.length} points`, (p) => {
    const d = p.deformers[lattice.id];
    if (d?.kind !== 'lattice' && d?.kind !== 'cylinder') return p;
    return setDeformerNumbers(p, lattice.id, picked.map((i) => [`points.${3 * i + axis}`, lattice.points[3 * i + axis]! + sign * offset] as const), playhead);
  });
  return (
    <>
      <div className="inspector-row">
        {(lattice.kind === 'lattice' ? (['l', 'm', 'n'] as const) : (['rings', 'angles', 'levels'] as const)).map((name, a) => (
          <NumberField key={name} label={name} value={lattice.divisions[a]} step={1} digits={0}
            min={lattice.kind === 'cylinder' && a === 1 ? 3 : 1} max={lattice.kind === 'cylinder' && a === 1 ? 32 : 6} testId={`lattice-${name}`}
            onChange={(v) => {
              if (frameLocked) return frameLocked;
              const next = [...lattice.divisions] as [number, number, number];
              next[a] = Math.round(v);
              rebind(`Lattice ${next.join(' x ')}`, (p) => setLatticeDivisions(p, lattice.id, next));
            }} />
        ))}
        <span className="muted">{count} points</span>
        <NumberField label="turn" value={turnDeg} step={5} digits={1} unit="°" testId="lattice-turn" onChange={(v) => setTurnDeg(v)} />
        <button type="button" data-testid="lattice-fit" disabled={!model || joined}
          title={frameLocked ?? 'Fit the lattice round the mesh (turned about the vertical by \'turn\'), its points at rest'}
          onClick={() => model && rebind('Fit lattice', (p) => fitLattice(p, lattice.id, model.bounds, turnDeg))}>Fit to mesh</button>
        {lattice.kind === 'lattice' && (
          <button type="button" data-testid="lattice-fit-part" disabled={!model || joined} className={tool === LATTICE_PART_TOOL ? 'active' : ''}
            title={frameLocked ?? 'Then drag a box in the preview over the part of the mesh to fit the lattice round (Escape: not now)'}
            onClick={() => session.setTool(tool === LATTICE_PART_TOOL ? 'none' : LATTICE_PART_TOOL)}>Fit to a part…</button>
        )}
      </div>
      {pointTracks > 0 && (
        <div className="inspector-row muted" data-testid="lattice-keyed-note">Its points are keyed ({pointTracks} tracks): changing l, m, n or fitting it binds it anew and lets go of those keys (Undo brings them back).</div>
      )}
      {lattice.kind === 'lattice' && model && <LatticeRelations lattice={lattice} model={model} />}
      {outside !== null && outside > 0 && (
        <div className="inspector-row warning" role="status" data-testid="lattice-outside">{outside} vertices lie outside the lattice and do not move: Fit to mesh (or grow it) to take them in.</div>
      )}
      <div className="inspector-row" data-testid="lattice-selection">
        <span>{picked.length === 0 ? 'No point selected: click one in the preview (Shift+click adds, B and a drag box-selects)' : `${picked.length} of ${count} points selected`}</span>
        <button type="button" onClick={() => selectAll(true)} title="Select every control point">All</button>
        <button type="button" onClick={() => selectAll(false)} disabled={picked.length === 0}>None</button>
        {lattice.kind === 'lattice' && (
          <label title="Moving a point moves its mirror across the lattice's middle plane too"><input type="checkbox" checked={mirror} data-testid="lattice-mirror" onChange={(e) => setMirror(e.target.checked)} /> mirror</label>
        )}
      </div>
      {picked.length > 0 && (
        <div className="inspector-row">
          <NumberField label="step" value={offset} step={0.01} digits={3} min={0} testId="lattice-offset" onChange={(v) => setOffset(v)} />
          {[0, 1, 2].map((axis) => (
            <span key={axis} className="nudge">
              {'xyz'[axis]}
              <button type="button" data-testid={`lattice-nudge-${'xyz'[axis]}-minus`} onClick={() => moveBy(axis, -1)}>−</button>
              <button type="button" data-testid={`lattice-nudge-${'xyz'[axis]}-plus`} onClick={() => moveBy(axis, 1)}>+</button>
            </span>
          ))}
          <button type="button" data-testid="lattice-reset" onClick={() => apply(`Reset ${picked.length} points`, (p) => resetLatticePoints(p, lattice.id, picked, playhead))}>Reset selected</button>
          <button type="button" data-testid="lattice-key" title="Key the selected points at the playhead (they then change over time)"
            onClick={() => apply(`Key ${picked.length} points`, (p) => picked.reduce((q, i) => [0, 1, 2].reduce((r, c) =>
              keyField(r, { collection: 'deformers', recordId: lattice.id, field: `points.${3 * i + c}` }, playhead, lattice.points[3 * i + c]!).project, q), p))}>Key selected</button>
        </div>
      )}
    </>
  );
}
