import { memo, useState } from 'react';
import {
  focusOf, keyTangent, MAX_COORDINATE, removePathKey, setNumbersAt, setPathKeyShape, setPathKeyTangent, setPathKeyTime, setTimingMode,
  type Id, type Project, type Vec3,
} from '../../../document/index';
import { curveDescriptor } from '../../../engine/index';
import { useEditor, usePlayhead, useProjectValue, useSession, useSettledValue } from '../../kit/editorContext';
import { DRAW_TOOL } from './drawTool';
import { formatNumber } from '../../kit/format';
import { KeyButton } from '../../kit/KeyButton';
import { KeyedNumberField } from '../../kit/KeyedNumberField';
import { NumberField, RangeField } from '../../kit/NumberField';

/**
 * Typed values for the selected key: position, and its tangent or tension/continuity/bias.
 * Readouts of a drag: they follow it when it rests or ends, not at every step (issue 16,
 * defect 10); a value typed, stepped or scrubbed here is shown at once.
 */
export const KeyInspector = memo(function KeyInspector({ pathId, selectedKey, onSelect }: {
  pathId: Id; selectedKey: Id | null; onSelect: (keyId: Id | null) => void;
}) {
  const { store } = useEditor();
  // a value scrubbed here is shown at every step of its drag
  const [scrubbing, setScrubbing] = useState(false);
  const path = useSettledValue((evaluated) => evaluated.paths[pathId]?.path ?? null, { live: scrubbing });
  const fps = useProjectValue((p) => p.fps);
  const keyTimes = useProjectValue((p) => {
    const { objectId } = focusOf(p);
    return objectId !== null && p.objects[objectId]?.timing.mode === 'key-times';
  });
  const playhead = usePlayhead();
  const drawing = useSession().tool === DRAW_TOOL;
  const index = path ? path.keys.findIndex((k) => k.id === selectedKey) : -1;
  if (!path || selectedKey === null || index < 0) {
    return (
      <div className="inspector muted" data-testid="key-inspector">
        <div className="inspector-row">{drawing
          ? 'Drawing: press and drag in the Top or Front view to draw the path by hand; it is smoothed and fitted with keys (the Smooth tab), one undo step. Escape drops a drawing; D or Draw turns the tool off.'
          : 'Click a key to edit it. Click empty space in a view to add a key (on the curve to insert it there), Delete removes the selected key. Draw (D) draws the path by hand.'}</div>
      </div>
    );
  }
  const key = path.keys[index]!;
  const keyId = key.id;
  const n = index + 1;
  const scrub = {
    onScrubStart: () => {
      setScrubbing(true);
      store.beginGesture(`Drag value of key ${n}`);
    },
    onScrubEnd: () => {
      store.endGesture();
      setScrubbing(false);
    },
  };
  const edit = (label: string, change: (project: Project) => Project) => store.edit(label, change);
  const target = (field: string) => ({ collection: 'paths' as const, recordId: pathId, field: `keys.${keyId}.${field}` });
  const setCoordinate = (d: number, value: number) =>
    edit(`Set ${'xyz'[d]} of key ${n}`, (p) => setNumbersAt(p, 'paths', pathId, [[`keys.${keyId}.position.${d}`, value]], playhead));
  const tangent = curveDescriptor(path.kind).tangentHandles ? keyTangent(path, index) : null;
  const setTangent = (d: number, value: number) => {
    // a tangent of its own is numbers like the position (keyed where animated); an automatic one becomes one
    if (key.tangent) return edit(`Set tangent of key ${n}`, (p) => setNumbersAt(p, 'paths', pathId, [[`keys.${keyId}.tangent.${d}`, value]], playhead));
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
          <KeyedNumberField key={d} target={target(`position.${d}`)} keyLabel={`key ${n} ${'xyz'[d]}`} keyTestId={`key-key-${'xyz'[d]}`}
            label={'xyz'[d]!} value={key.position[d]!} testId={`key-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE}
            onChange={(v) => setCoordinate(d, v)} {...scrub} />
        ))}
        <button type="button" title="Delete this key (Delete)"
          onClick={() => { store.apply(`Delete key ${n}`, (p) => removePathKey(p, pathId, keyId)); onSelect(null); }}>Delete</button>
      </div>
      <KeyTime pathId={pathId} keyId={keyId} n={n} timeSec={key.timeSec} fps={fps} playhead={playhead} keyTimes={keyTimes} />
      {tangent && (
        <div className="inspector-row">
          <span className="row-label">Tangent {key.tangent ? '' : '(auto)'}</span>
          {[0, 1, 2].map((d) => (
            key.tangent
              ? <KeyedNumberField key={d} target={target(`tangent.${d}`)} keyLabel={`tangent ${'xyz'[d]} of key ${n}`} label={`t${'xyz'[d]}`} value={tangent[d]!}
                  testId={`tangent-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE} onChange={(v) => setTangent(d, v)} {...scrub} />
              : <NumberField key={d} label={`t${'xyz'[d]}`} value={tangent[d]!} testId={`tangent-${'xyz'[d]}`} min={-MAX_COORDINATE} max={MAX_COORDINATE}
                  onChange={(v) => setTangent(d, v)} {...scrub} />
          ))}
          <button type="button" disabled={!key.tangent} onClick={() => store.apply(`Auto tangent of key ${n}`, (p) => setPathKeyTangent(p, pathId, keyId, null))}>Auto</button>
        </div>
      )}
      {path.kind === 'kochanek-bartels' && (
        <div className="inspector-row">
          {(['tension', 'continuity', 'bias'] as const).map((name) => (
            <span key={name} className="keyed-field">
              <KeyButton target={target(name)} value={key[name]} label={`${name} of key ${n}`} testId={`key-key-${name}`} />
              <RangeField label={name} value={key[name]} min={-1} max={1} step={0.05} testId={`key-${name}`}
                onChange={(v) => edit(`Set ${name} of key ${n}`, (p) => setPathKeyShape(p, pathId, keyId, { [name]: v }, playhead))} scrub={scrub} />
            </span>
          ))}
        </div>
      )}
      {path.kind === 'kochanek-bartels' && key.tension === 1 && (
        <p className="muted hint">Tension 1 shrinks both tangents at this key to zero, so continuity and bias have nothing left to shape.</p>
      )}
    </div>
  );
});

/**
 * When the object is at this key: pinned to a frame (the speed then follows the key times,
 * as position keys with times do in Blender and After Effects), or free. Drawn again only when
 * one of those changes: not on every step of the key's drag.
 */
const KeyTime = memo(function KeyTime({ pathId, keyId, n, timeSec, fps, playhead, keyTimes }: {
  pathId: Id; keyId: Id; n: number; timeSec: number | null; fps: number; playhead: number; keyTimes: boolean;
}) {
  const { store, notify } = useEditor();
  // timing a key makes the motion follow the key times, in the same undo step
  const pin = (label: string, t: number) => {
    store.apply(label, (p) => {
      const { objectId } = focusOf(p);
      const timed = setPathKeyTime(p, pathId, keyId, t, 1 / p.fps);
      return objectId && timed.objects[objectId]?.timing.mode !== 'key-times' ? setTimingMode(timed, objectId, 'key-times') : timed;
    });
    // kept in path order and within the scene: say where the key went when it is not where asked
    const path = store.project.paths[pathId];
    const got = path?.keys.find((k) => k.id === keyId)?.timeSec ?? null;
    if (got === null) {
      notify({ kind: 'info', text: `Key ${n} could not be timed there: the timed keys either side of it are a frame apart or less.` });
    } else if (Math.abs(got - t) > 1e-9) {
      const frame = formatNumber(got * fps, 2);
      notify({ kind: 'info', text: got < t && Math.abs(got - store.project.durationSec) < 1e-9
        ? `Key ${n} was timed at the end (frame ${frame}): a key after the end would never be reached.`
        : `Key ${n} was timed at frame ${frame}, not ${formatNumber(t * fps, 2)}: timed keys are reached in their order along the path, a frame apart at least.` });
    }
  };
  return (
    <div className="inspector-row" data-testid="key-time">
      <span className="row-label">Time</span>
      {timeSec === null ? (
        <>
          <button type="button" data-testid="key-time-pin" onClick={() => pin(`Time key ${n}`, playhead)}
            title="Be at this key at the playhead's frame; the speed then follows the times of the keys">Pin to frame {Math.round(playhead * fps)}</button>
          <span className="muted">free: the speed control decides when the object passes it</span>
        </>
      ) : (
        <>
          <NumberField label="frame" value={Math.round(timeSec * fps * 1000) / 1000} step={1} digits={2} min={0} max={1e6} testId="key-time-frame"
            onChange={(v) => pin(`Time key ${n}`, v / fps)} />
          <span className="muted">{formatNumber(timeSec, 3)} s</span>
          <button type="button" data-testid="key-time-clear" onClick={() => store.apply(`Free key ${n} in time`, (p) => setPathKeyTime(p, pathId, keyId, null))}>Free</button>
          {!keyTimes && <span className="warning">the speed control is not following key times (Speed: Key times)</span>}
        </>
      )}
    </div>
  );
});
