import { keyField, trackCurve, trackOf, type TrackTarget } from '../../document/index';
import { useEditor, usePlayhead, useProjectValue } from './editorContext';
import { formatNumber } from './format';
import { KeyButton } from './KeyButton';
import { NumberField, type NumberFieldProps } from './NumberField';

export interface KeyedNumberFieldProps extends NumberFieldProps {
  /** The number this field shows, as a track names it. */
  target: TrackTarget;
  /** The key button's test id. */
  keyTestId?: string;
  /** The number in words for the key button and the undo history, where the label alone is not enough ("x"); default the label. */
  keyLabel?: string;
}

/**
 * A number that can be animated: its key button beside it (I over it keys it), and the
 * value it has at the playhead. `value` and `onChange` are the record's own number and edit,
 * for while it is not animated; once it is, a typed, stepped or scrubbed value keys it at the
 * playhead instead, as Blender and After Effects do with an animated property.
 */
export function KeyedNumberField({ target, keyTestId, keyLabel, value, onChange, ...field }: KeyedNumberFieldProps) {
  const { store } = useEditor();
  // its track only (a record the project keeps), so an edit of anything else does not draw it again
  const track = useProjectValue((p) => trackOf(p, target) ?? null);
  const fps = useProjectValue((p) => p.fps);
  const playhead = usePlayhead();
  const now = track ? trackCurve(track).evaluate(playhead) : value;
  const set = (next: number): string | void => {
    if (!track) return onChange(next);
    store.edit(`Key ${keyLabel ?? field.label} at frame ${formatNumber(playhead * fps, 1)}`, (p) => keyField(p, target, playhead, next).project);
  };
  return (
    <span className="keyed-field">
      <KeyButton target={target} value={now} label={keyLabel ?? field.label} testId={keyTestId} />
      <NumberField {...field} value={now} onChange={set} />
    </span>
  );
}
