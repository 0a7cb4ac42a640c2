import type { ReactNode } from 'react';
import {
  isJoined, joinNewLattice, joinRefusal, LATTICE_FACE_LABELS, nestLattice, setJoinContinuity, unjoinLattice,
  type DeformerDoc, type EvaluatedMesh, type Id, type JoinedLatticeDoc, type Project,
} from '../../../document/index';
import { LATTICE_FACES, type JoinContinuity, type LatticeFace } from '../../../engine/index';
import { useEditor, usePlayhead, useProject, useViewSetting } from '../../kit/editorContext';

type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;

/**
 * How a box lattice stands to the others of its mesh: nested in a coarser one (hierarchical
 * FFD), or joined to one across a face (C0 or C1), with the controls to change either.
 */
export function LatticeRelations({ lattice, model }: { lattice: LatticeDoc; model: EvaluatedMesh }) {
  const { store, session } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const [face, setFace] = useViewSetting<LatticeFace>('lattice.joinFace', 's1');
  const [continuity, setContinuity] = useViewSetting<JoinContinuity>('lattice.joinContinuity', 'C1');
  const apply = (label: string, change: (p: Project) => Project) => store.apply(`${label} (${lattice.name})`, change);
  const joinedBy = Object.values(project.deformers).find((d): d is JoinedLatticeDoc => isJoined(d) && d.join.partnerId === lattice.id);
  const refusal = joinRefusal(project, lattice.id);
  const nameOf = (id: Id) => project.deformers[id]?.name ?? id;
  return (
    <>
      {!lattice.join && !joinedBy && (
        <div className="inspector-row">
          <label title="Hierarchical FFD: nested in a coarser lattice, this one deforms first and the parent carries it; its own edits stay put whatever the parent does">
            Nested in{' '}
            <select data-testid="lattice-parent" value={lattice.parentId ?? ''}
              onChange={(e) => apply(e.target.value ? 'Nest lattice' : 'Un-nest lattice', (p) => nestLattice(p, lattice.id, e.target.value || null))}>
              <option value="">nothing (a lattice of its own)</option>
              {model.mesh.stack.filter((id) => id !== lattice.id && project.deformers[id]?.kind === 'lattice').map((id) => (
                <option key={id} value={id}>{nameOf(id)}</option>
              ))}
            </select>
          </label>
          {lattice.parentId && <span className="muted">drawn and dragged through its parent</span>}
        </div>
      )}
      <div className="inspector-row" data-testid="lattice-join">
        {lattice.join ? (
          <>
            <span>Joined to <strong>{nameOf(lattice.join.partnerId)}</strong> on its {LATTICE_FACE_LABELS[lattice.join.partnerFace]} face</span>
            <ContinuitySelect value={lattice.join.continuity} onChange={(c) => apply(`Join ${c}`, (p) => setJoinContinuity(p, lattice.id, c, playhead))} />
            <button type="button" data-testid="lattice-unjoin" onClick={() => apply('Unjoin lattice', (p) => unjoinLattice(p, lattice.id))}
              title="Make it a lattice of its own again (its points stay where they are)">Unjoin</button>
          </>
        ) : joinedBy ? (
          <span><strong>{joinedBy.name}</strong> is joined on this lattice's {LATTICE_FACE_LABELS[joinedBy.join.partnerFace]} face ({joinedBy.join.continuity}): moving the shared points moves both.</span>
        ) : (
          <>
            <label title="Joined lattices act as one volume: each vertex moves with the lattice that holds it, and the shared face keeps them continuous">
              Join a lattice on face{' '}
              <select data-testid="lattice-join-face" value={face} onChange={(e) => setFace(e.target.value as LatticeFace)}>
                {LATTICE_FACES.map((f) => <option key={f} value={f}>{LATTICE_FACE_LABELS[f]}</option>)}
              </select>
            </label>
            <ContinuitySelect value={continuity} onChange={setContinuity} />
            <button type="button" data-testid="lattice-join-add" disabled={refusal !== null} title={refusal ?? 'Add a lattice as large as this one beyond that face, joined to it'}
              onClick={() => {
                const result = joinNewLattice(store.project, lattice.id, face, continuity, playhead);
                if (!result.deformerId) return;
                apply('Join a lattice', () => result.project);
                session.select({ family: 'deform', recordId: result.deformerId, keyId: null });
              }}>Join</button>
          </>
        )}
      </div>
    </>
  );
}

function ContinuitySelect({ value, onChange }: { value: JoinContinuity; onChange: (c: JoinContinuity) => void }) {
  return (
    <select data-testid="lattice-join-continuity" value={value} onChange={(e) => onChange(e.target.value as JoinContinuity)}
      title="C0: the shared face's points are the same; C1: the layers either side of it stay in line and evenly spaced, so the mesh bends smoothly across">
      <option value="C0">C0 (shared face)</option>
      <option value="C1">C1 (smooth across)</option>
    </select>
  );
}

/**
 * The mesh's lattices as a tree: each lattice of its own at the top, the lattices nested in it
 * under it (deepest first in the stack), a joined lattice beside its partner. A click selects.
 */
export function LatticeTree({ model, selectedId }: { model: EvaluatedMesh; selectedId: Id | null }) {
  const { session } = useEditor();
  const project = useProject();
  const lattices = model.mesh.stack.map((id) => project.deformers[id]).filter((d): d is LatticeDoc => d?.kind === 'lattice');
  if (lattices.length < 2) return null;
  const childrenOf = (id: Id | null) => lattices.filter((d) => d.parentId === id && !(id === null && d.join));
  const row = (d: LatticeDoc, depth: number): ReactNode[] => {
    const joined = lattices.find((x) => x.join?.partnerId === d.id);
    return [
      <li key={d.id} style={{ paddingLeft: `${depth * 16}px` }} className={d.id === selectedId ? 'selected' : ''} data-testid={`lattice-tree-${d.id}`}>
        <button type="button" className="link" onClick={() => session.select({ family: 'deform', recordId: d.id, keyId: null })}>
          {depth > 0 ? '└ ' : ''}{d.name}
        </button>
        <span className="muted"> {d.divisions.join(' × ')}{d.enabled ? '' : ' (off)'}</span>
        {joined && (
          <>
            <span className="muted"> ⟷ {joined.join!.continuity} </span>
            <button type="button" className="link" onClick={() => session.select({ family: 'deform', recordId: joined.id, keyId: null })}>{joined.name}</button>
          </>
        )}
      </li>,
      ...childrenOf(d.id).flatMap((c) => row(c, depth + 1)),
    ];
  };
  return (
    <div className="lattice-tree" data-testid="lattice-tree">
      <strong>Lattices</strong> <span className="muted">nested under their parents, joined side by side (⟷)</span>
      <ul>{childrenOf(null).flatMap((d) => row(d, 0))}</ul>
    </div>
  );
}
