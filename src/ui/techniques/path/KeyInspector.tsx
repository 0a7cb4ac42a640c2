import {
  keyTangent, MAX_COORDINATE, movePathKey, removePathKey, setPathKeyShape, setPathKeyTangent,
  type Id, type PathDoc, type Project, type Vec3,
} from '../../../document/index';
import { curveDescriptor } from '../../../engine/index';
import { useEditor } from '../../kit/editorContext';
import { NumberField, RangeField } from '../../kit/NumberField';

/** Typed values for the selected key: position, and its tangent or tension/continuity/bias. */
export function KeyInspector({ pathId, path, selectedKey, onSelect }: {
  pathId: Id; path: PathDoc; selectedKey: Id | null; onSelect: (keyId: Id | null) => void;
}) {
  const { store } = useEditor();
  const index = path.keys.findIndex((k) => k.id === selectedKey);
  if (selectedKey === null || index < 0) {
    return (
      <div className="inspector muted" data-testid="key-inspector">
        <div className="inspector-row">Click a key to edit it. Click empty space in a view to add a key (on the curve to insert it there), Delete removes the selected key.</div>
      </div>
    );
  }
  const key = path.keys[index]!;
  const keyId = key.id;
  const n = index + 1;
  const scrub = {
    onScrubStart: () => store.beginGesture(`Drag value of key ${n}`),
    onScrubEnd: () => store.endGesture(),
  };
  const edit = (label: string, change: (project: Project) => Project) => {
    if (store.inGesture) store.updateGesture(change);
    else store.apply(label, change);
  };
  const keyNow = (p: Project) => p.paths[pathId]?.keys.find((k) => k.id === keyId);
  const setCoordinate = (d: number, value: number) => {
    edit(`Set ${'xyz'[d]} of key ${n}`, (p) => {
      const current = keyNow(p);
      if (!current) return p;
      const position = current.position.slice() as Vec3;
      position[d] = value;
      return movePathKey(p, pathId, keyId, position);
    });
  };
  const tangent = curveDescriptor(path.kind).tangentHandles ? keyTangent(path, index) : null;
  const setTangent = (d: number, value: number) => {
    edit(`Set tangent of key ${n}`, (p) => {
      const current = p.paths[pathId];
      const at = current?.keys.findIndex((k) => k.id === keyId) ?? -1;
      if (!current || at < 0) return p;
      const next = keyTangent(current, at).slice() as Vec3;
      next[d] = value;
      return setPathKeyTangent(p, pathId, keyId, next);
    });
  };
  return (
    <div className="inspector" data-testid="key-inspector">
      <div className="inspector-row">
        <strong>Key {n}</strong>
        {[0, 1, 2].map((d) => (
          <NumberField key={d} label={'xyz'[d]!} value={key.position[d]!} testId={`key-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE}
            onChange={(v) => setCoordinate(d, v)} {...scrub} />
        ))}
        <button type="button" title="Delete this key (Delete)"
          onClick={() => { store.apply(`Delete key ${n}`, (p) => removePathKey(p, pathId, keyId)); onSelect(null); }}>Delete</button>
      </div>
      {tangent && (
        <div className="inspector-row">
          <span className="row-label">Tangent {key.tangent ? '' : '(auto)'}</span>
          {[0, 1, 2].map((d) => (
            <NumberField key={d} label={`t${'xyz'[d]}`} value={tangent[d]!} testId={`tangent-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE}
              onChange={(v) => setTangent(d, v)} {...scrub} />
          ))}
          <button type="button" disabled={!key.tangent} onClick={() => store.apply(`Auto tangent of key ${n}`, (p) => setPathKeyTangent(p, pathId, keyId, null))}>Auto</button>
        </div>
      )}
      {path.kind === 'kochanek-bartels' && (
        <div className="inspector-row">
          {(['tension', 'continuity', 'bias'] as const).map((name) => (
            <RangeField key={name} label={name} value={key[name]} min={-1} max={1} step={0.05} testId={`key-${name}`}
              onChange={(v) => edit(`Set ${name} of key ${n}`, (p) => setPathKeyShape(p, pathId, keyId, { [name]: v }))} scrub={scrub} />
          ))}
        </div>
      )}
      {path.kind === 'kochanek-bartels' && key.tension === 1 && (
        <p className="muted hint">Tension 1 shrinks both tangents at this key to zero, so continuity and bias have nothing left to shape.</p>
      )}
    </div>
  );
}
