import {
  keyTangent, MAX_COORDINATE, moveKey, removeKey, setKeyShape, setKeyTangent, TANGENT_KINDS,
  type PathDoc, type ProjectStore, type Vec3,
} from '../document/index';
import { NumberField, RangeField } from './NumberField';

/** Typed values for the selected key: position, and its tangent or tension/continuity/bias. */
export function KeyInspector({ store, path, selected, onSelect }: {
  store: ProjectStore; path: PathDoc; selected: number | null; onSelect: (index: number | null) => void;
}) {
  if (selected === null || !path.keys[selected]) {
    return (
      <div className="inspector muted" data-testid="key-inspector">
        Click a key to edit it. Click empty space in a view to add a key (on the curve to insert it there), Delete removes the selected key.
      </div>
    );
  }
  const key = path.keys[selected]!;
  const n = selected + 1;
  const scrub = {
    onScrubStart: () => store.beginGesture(`Drag value of key ${n}`),
    onScrubEnd: () => store.endGesture(),
  };
  const edit = (label: string, change: (project: typeof store.project) => typeof store.project) => {
    if (store.inGesture) store.updateGesture(change);
    else store.apply(label, change);
  };
  const setCoordinate = (d: number, value: number) => {
    edit(`Set ${'xyz'[d]} of key ${n}`, (p) => {
      const position = p.path.keys[selected]!.position.slice() as Vec3;
      position[d] = value;
      return moveKey(p, selected, position);
    });
  };
  const tangent = TANGENT_KINDS.has(path.kind) ? keyTangent(path, selected) : null;
  const setTangent = (d: number, value: number) => {
    edit(`Set tangent of key ${n}`, (p) => {
      const next = keyTangent(p.path, selected).slice() as Vec3;
      next[d] = value;
      return setKeyTangent(p, selected, next);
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
        <button
          type="button"
          onClick={() => {
            store.apply(`Delete key ${n}`, (p) => removeKey(p, selected));
            onSelect(null);
          }}
          title="Delete this key (Delete)"
        >
          Delete
        </button>
      </div>
      {tangent && (
        <div className="inspector-row">
          <span className="row-label">Tangent {key.tangent ? '' : '(auto)'}</span>
          {[0, 1, 2].map((d) => (
            <NumberField key={d} label={`t${'xyz'[d]}`} value={tangent[d]!} testId={`tangent-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE}
              onChange={(v) => setTangent(d, v)} {...scrub} />
          ))}
          <button type="button" disabled={!key.tangent} onClick={() => store.apply(`Auto tangent of key ${n}`, (p) => setKeyTangent(p, selected, null))}>
            Auto
          </button>
        </div>
      )}
      {path.kind === 'kochanek-bartels' && (
        <div className="inspector-row">
          {(['tension', 'continuity', 'bias'] as const).map((name) => (
            <RangeField
              key={name} label={name} value={key[name]} min={-1} max={1} step={0.05} testId={`key-${name}`}
              onChange={(v) => edit(`Set ${name} of key ${n}`, (p) => setKeyShape(p, selected, { [name]: v }))}
              scrub={scrub}
            />
          ))}
        </div>
      )}
      {path.kind === 'kochanek-bartels' && key.tension === 1 && (
        <p className="muted hint">Tension 1 shrinks both tangents at this key to zero, so continuity and bias have nothing left to shape.</p>
      )}
    </div>
  );
}
