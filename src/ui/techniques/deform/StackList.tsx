import { useState, type DragEvent } from 'react';
import {
  addDeformer, DEFORMER_LABELS, defaultDeformer, moveDeformer, removeDeformer, setDeformerEnabled,
  type DeformerDoc, type DeformerKind, type EvaluatedMesh, type Id,
} from '../../../document/index';
import { useEditor } from '../../kit/editorContext';

const KINDS: readonly DeformerKind[] = ['taper', 'twist', 'bend', 'warp', 'grid', 'polyline', 'lattice', 'cylinder', 'hinge'];

/**
 * The deformer stack, in the order it applies (the first row acts on the mesh as it is,
 * each next row on what the row above left, as Blender's modifier stack): drag a row to
 * reorder it (or Alt+Up / Alt+Down on a selected row), tick it on or off, remove it, add one.
 */
export function StackList({ meshId, model, deformers, selectedId, problems }: {
  meshId: Id; model: EvaluatedMesh; deformers: readonly DeformerDoc[]; selectedId: Id | null; problems: Readonly<Record<string, string>>;
}) {
  const { store, session } = useEditor();
  const [dragging, setDragging] = useState<Id | null>(null);
  const [over, setOver] = useState<number | null>(null);
  const select = (id: Id | null) => session.select(id ? { family: 'deform', recordId: id, keyId: null } : null);
  const move = (id: Id, to: number) => {
    const name = store.project.deformers[id]?.name ?? id;
    store.apply(`Move ${name} in the stack`, (p) => moveDeformer(p, meshId, id, to));
  };
  const add = (kind: DeformerKind) => {
    const result = addDeformer(store.project, meshId, defaultDeformer(kind, model.bounds, firstSeed(model)));
    if (!result.deformerId) return;
    store.apply(`Add ${DEFORMER_LABELS[kind]}`, () => result.project);
    select(result.deformerId);
  };
  const onDrop = (event: DragEvent, index: number) => {
    event.preventDefault();
    if (dragging) move(dragging, index);
    setDragging(null);
    setOver(null);
  };
  return (
    <div className="deform-stack">
      <div className="inspector-row">
        <strong>Stack</strong>
        <span className="muted">applied top to bottom</span>
        <select aria-label="Add a deformer" data-testid="add-deformer" value=""
          onChange={(e) => { if (e.target.value) add(e.target.value as DeformerKind); }}>
          <option value="">Add deformer…</option>
          {KINDS.map((k) => <option key={k} value={k}>{DEFORMER_LABELS[k]}</option>)}
        </select>
      </div>
      {deformers.length === 0 && <p className="muted hint">No deformers yet: add a taper, twist or bend to shape the whole mesh, or a warp to pull a vertex.</p>}
      <ol className="stack-rows" data-testid="deformer-stack" onDragLeave={() => setOver(null)}>
        {deformers.map((d, i) => (
          <li key={d.id} data-testid={`stack-row-${i}`} data-deformer-id={d.id}
            className={`stack-row${d.id === selectedId ? ' selected' : ''}${d.enabled ? '' : ' off'}${over === i ? ' drop-here' : ''}${dragging === d.id ? ' dragging' : ''}`}
            draggable onDragStart={(e) => { setDragging(d.id); e.dataTransfer.effectAllowed = 'move'; e.dataTransfer.setData('text/plain', d.id); }}
            onDragEnd={() => { setDragging(null); setOver(null); }}
            onDragOver={(e) => { e.preventDefault(); setOver(i); }} onDrop={(e) => onDrop(e, i)}
            onClick={() => select(d.id)} tabIndex={0}
            onKeyDown={(e) => {
              if (e.altKey && (e.key === 'ArrowUp' || e.key === 'ArrowDown')) {
                e.preventDefault();
                move(d.id, i + (e.key === 'ArrowUp' ? -1 : 1));
              }
            }}>
            <span className="grip" aria-hidden="true" title="Drag to reorder">⋮⋮</span>
            <input type="checkbox" checked={d.enabled} aria-label={`${d.name} on`} data-testid={`stack-enabled-${i}`}
              onClick={(e) => e.stopPropagation()}
              onChange={(e) => store.apply(`${e.target.checked ? 'Turn on' : 'Turn off'} ${d.name}`, (p) => setDeformerEnabled(p, d.id, e.target.checked))} />
            {d.kind === 'lattice' && d.parentId && <span className="stack-nested" title="Nested: deforms first, then its parent carries it">↳ in {deformers.find((x) => x.id === d.parentId)?.name ?? d.parentId}</span>}
            <span className="stack-name">{d.name}</span>
            <span className="muted stack-kind">{DEFORMER_LABELS[d.kind]}{d.kind === 'taper' || d.kind === 'twist' || d.kind === 'bend' ? ` along ${d.axis}` : ''}</span>
            {problems[d.id] && <span className="stack-problem" role="status" title={problems[d.id]}>⚠ left out</span>}
            <button type="button" aria-label={`Move ${d.name} up`} title="Move up (Alt+Up)" disabled={i === 0}
              onClick={(e) => { e.stopPropagation(); move(d.id, i - 1); }}>↑</button>
            <button type="button" aria-label={`Move ${d.name} down`} title="Move down (Alt+Down)" disabled={i === deformers.length - 1}
              onClick={(e) => { e.stopPropagation(); move(d.id, i + 1); }}>↓</button>
            <button type="button" aria-label={`Remove ${d.name}`} title="Remove (Delete)" data-testid={`stack-remove-${i}`}
              onClick={(e) => { e.stopPropagation(); store.apply(`Remove ${d.name}`, (p) => removeDeformer(p, d.id)); if (d.id === selectedId) select(null); }}>×</button>
          </li>
        ))}
      </ol>
    </div>
  );
}

/** The vertex a new warp pulls: the highest one (the top of a standing sample). */
function firstSeed(model: EvaluatedMesh): number {
  const p = model.base.positions;
  let best = 0;
  for (let v = 1; v < p.length / 3; v++) if (p[3 * v + 1]! > p[3 * best + 1]!) best = v;
  return best;
}
