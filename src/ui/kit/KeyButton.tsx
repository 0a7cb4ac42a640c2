import { useEffect, useRef } from 'react';
import {
  keyField, removeTrackKey, stopAnimating, trackOf, TRACK_KEY_MERGE_SEC, type TrackTarget,
} from '../../document/index';
import { useEditor, usePlayhead, useProjectValue } from './editorContext';

/** What I keys now: the field the pointer is over (beside its key button), as Blender's I over a field; null over none. */
let hoveredKeyer: (() => void) | null = null;

/** Keys the field under the pointer at the playhead; false when the pointer is over no keyable field. */
export function keyHoveredField(): boolean {
  if (!hoveredKeyer) return false;
  hoveredKeyer();
  return true;
}
import { formatNumber } from './format';

/**
 * The key beside a number that can be animated (After Effects' stopwatch and Blender's
 * keyframe dot in one): hollow when the number is not animated, half when it is animated but
 * has no key at the playhead, filled on a key. A click keys the number at the playhead, or
 * takes the key there away; Shift+click stops animating it (the track goes, the number keeps
 * the value it has now). I with the pointer over the field keys it, as in Blender.
 */
export function KeyButton({ target, value, label, testId }: { target: TrackTarget; value: number; label: string; testId?: string }) {
  const { store } = useEditor();
  // its track only (a record the project keeps), so an edit of anything else does not draw it again
  const track = useProjectValue((p) => trackOf(p, target) ?? null);
  const fps = useProjectValue((p) => p.fps);
  const playhead = usePlayhead();
  const keyHere = track?.keys.find((k) => Math.abs(k.timeSec - playhead) <= TRACK_KEY_MERGE_SEC) ?? null;
  const state = keyHere ? 'key' : track ? 'animated' : 'static';
  const frame = formatNumber(playhead * fps, 1);
  const title = state === 'key'
    ? `${label} has a key at frame ${frame}: click to remove it; Shift+click stops animating ${label}`
    : state === 'animated'
      ? `${label} is animated (${track!.keys.length} ${track!.keys.length === 1 ? 'key' : 'keys'}): click to key it at frame ${frame}; Shift+click stops animating it`
      : `Key ${label} at frame ${frame} (it then changes over time)`;
  // I over the field (the key button's row) keys it at the playhead
  const button = useRef<HTMLButtonElement>(null);
  const keyNow = useRef(() => {});
  keyNow.current = () => store.apply(`Key ${label} at frame ${frame}`, (p) => keyField(p, target, playhead, value).project);
  useEffect(() => {
    const field = button.current?.parentElement;
    if (!field) return;
    const keyer = () => keyNow.current();
    const enter = () => { hoveredKeyer = keyer; };
    const leave = () => { if (hoveredKeyer === keyer) hoveredKeyer = null; };
    field.addEventListener('pointerenter', enter);
    field.addEventListener('pointerleave', leave);
    return () => { leave(); field.removeEventListener('pointerenter', enter); field.removeEventListener('pointerleave', leave); };
  }, []);
  const onClick = (shift: boolean) => {
    if (track && shift) {
      store.apply(`Stop animating ${label}`, (p) => stopAnimating(p, track.id, value));
    } else if (track && keyHere) {
      store.apply(`Remove key of ${label} at frame ${frame}`, (p) => removeTrackKey(p, track.id, keyHere.id));
    } else {
      store.apply(`Key ${label} at frame ${frame}`, (p) => keyField(p, target, playhead, value).project);
    }
  };
  return (
    <button ref={button} type="button" className={`key-button ${state}`} title={title} aria-label={title} data-testid={testId} data-state={state}
      onClick={(event) => onClick(event.shiftKey)}>
      <KeyDiamond state={state} />
    </button>
  );
}

/** The key's diamond: hollow (static), half (animated, no key here), filled (a key here). */
export function KeyDiamond({ state }: { state: 'static' | 'animated' | 'key' }) {
  return (
    <svg width="12" height="12" viewBox="0 0 12 12" aria-hidden="true">
      <path d="M6 1 L11 6 L6 11 L1 6 Z" className="key-outline" />
      {state === 'animated' && <path d="M6 1 L6 11 L1 6 Z" className="key-fill" />}
      {state === 'key' && <path d="M6 1 L11 6 L6 11 L1 6 Z" className="key-fill" />}
    </svg>
  );
}
