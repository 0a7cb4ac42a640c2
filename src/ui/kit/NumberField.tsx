import { memo, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { releaseFocus } from './focus';
import { formatNumber } from './format';
import { useFleeting } from './useFleeting';
import { useLatest } from './useLatest';

/** A plain decimal, as typed: Number() alone would also take "0x20", "0b1" and "Infinity". */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
/** A decimal comma, as typed where the locale writes 1,5: one comma, no point, no thousands grouping. */
const DECIMAL_COMMA = /^[+-]?\d*,\d+$/;

/** The number a typed text means, or NaN: "1.5", "-2e3", and "1,5" as 1.5. */
export function parseTypedNumber(text: string): number {
  const typed = text.trim();
  if (DECIMAL.test(typed)) return Number(typed);
  if (DECIMAL_COMMA.test(typed)) return Number(typed.replace(',', '.'));
  return NaN;
}

export interface NumberFieldProps {
  label: string;
  value: number;
  /**
   * Called with a typed, stepped or scrubbed value. A string returned is a refusal (the value
   * would break what it sets): the field says it and keeps the value it had.
   */
  onChange: (value: number) => string | void;
  /** A drag on the label scrubs the value; these bracket it so it is one undo step. */
  onScrubStart?: () => void;
  onScrubEnd?: () => void;
  step?: number;
  min?: number;
  max?: number;
  digits?: number;
  unit?: string;
  testId?: string;
  disabled?: boolean;
}

/**
 * A number you can type (Enter or leaving the field commits, Escape reverts), step with
 * the arrow keys (Shift for ten steps), or scrub by dragging its label sideways, as in
 * Blender and After Effects. Text that is not a number is refused with a message and
 * the value is kept.
 */
/** How to quiet the field whose message is on show (the last to speak). */
let speaking: (() => void) | null = null;

export function NumberField(props: NumberFieldProps) {
  // the field is drawn again only when what it shows changes, not for each new closure a
  // parent hands it: React sets an input's name and type again on every update it commits
  // (three DOM mutations a field, and a style recalculation), for every field of a panel
  // that a drag redraws (issue 16, defect 10)
  const onChange = useLatest(props.onChange), onScrubStart = useLatest(props.onScrubStart), onScrubEnd = useLatest(props.onScrubEnd);
  return <NumberFieldView {...props} onChange={onChange} onScrubStart={onScrubStart} onScrubEnd={onScrubEnd} />;
}

const NumberFieldView = memo(function NumberFieldView(props: NumberFieldProps) {
  const { label, value, onChange, step = 0.1, min = -Infinity, max = Infinity, digits = 3, unit, testId, disabled } = props;
  // what the user is typing; null when the field shows the value itself
  const [draft, setDraft] = useState<string | null>(null);
  const text = draft ?? formatNumber(value, digits);
  // a refusal or a clamp is said for a moment, then the field is quiet again; one field's at a
  // time, so messages of fields side by side never lie over each other
  const [message, setOwnMessage] = useFleeting<{ kind: 'error' | 'note'; text: string }>(4000);
  const clearOwn = useRef(() => setOwnMessage(null));
  const setMessage = (next: { kind: 'error' | 'note'; text: string } | null) => {
    if (next && speaking && speaking !== clearOwn.current) speaking();
    if (next) speaking = clearOwn.current;
    setOwnMessage(next);
  };
  const editing = useRef(false);
  const input = useRef<HTMLInputElement>(null);
  const error = message?.kind === 'error' ? message.text : null;
  const scrub = useRef<{ x: number; start: number; moved: boolean } | null>(null);
  // a drag on the label ends in a click, which would focus the input and keep the keyboard
  const dragged = useRef(false);

  const clamp = (x: number) => Math.min(max, Math.max(min, x));

  const commit = () => {
    if (!editing.current) return;
    editing.current = false;
    setDraft(null);
    const parsed = parseTypedNumber(text);
    if (!Number.isFinite(parsed)) {
      // a number too large for a double (1e999) is a number, just not one that can be kept
      const what = Number.isNaN(parsed) ? 'is not a number' : 'is too large';
      setMessage({ kind: 'error', text: `"${text}" ${what}; kept ${formatNumber(value, digits)}` });
      return;
    }
    const next = clamp(parsed);
    setMessage(next !== parsed ? { kind: 'note', text: `kept within ${formatNumber(min, digits)} to ${formatNumber(max, digits)}` } : null);
    if (next !== value) offer(next);
  };

  /** Hands a value on; a refusal is said at the field. */
  const offer = (next: number) => {
    const refusal = onChange(next);
    if (typeof refusal === 'string') setMessage({ kind: 'error', text: refusal });
  };

  const onKeyDown = (event: KeyboardEvent<HTMLInputElement>) => {
    // Enter and Escape hand the keyboard back to the editor, so Ctrl+Z and Space work next
    if (event.key === 'Enter') {
      commit();
      input.current?.blur();
    } else if (event.key === 'Escape') {
      editing.current = false;
      setMessage(null);
      setDraft(null);
      input.current?.blur();
    } else if (event.key === 'ArrowUp' || event.key === 'ArrowDown') {
      event.preventDefault();
      const next = clamp(value + (event.key === 'ArrowUp' ? 1 : -1) * step * (event.shiftKey ? 10 : 1));
      editing.current = false;
      setDraft(null);
      setMessage(null);
      offer(next);
    }
  };

  const onLabelDown = (event: PointerEvent<HTMLSpanElement>) => {
    if (disabled || event.button !== 0) return;
    // the drag takes the keyboard from whatever field had it (committing it) and keeps it off this one
    event.preventDefault();
    releaseFocus();
    (event.target as HTMLElement).setPointerCapture(event.pointerId);
    scrub.current = { x: event.clientX, start: value, moved: false };
    dragged.current = false;
  };
  const onLabelMove = (event: PointerEvent<HTMLSpanElement>) => {
    const s = scrub.current;
    if (!s) return;
    const dx = event.clientX - s.x;
    if (!s.moved && Math.abs(dx) < 3) return;
    if (!s.moved) {
      s.moved = true;
      props.onScrubStart?.();
    }
    offer(clamp(s.start + Math.round(dx / 2) * step * (event.shiftKey ? 10 : 1)));
  };
  const onLabelUp = () => {
    if (scrub.current?.moved) {
      props.onScrubEnd?.();
      dragged.current = true;
    }
    scrub.current = null;
  };

  return (
    <label className={`number-field${error ? ' invalid' : ''}`} title={error ?? `Type a value, use arrow keys, or drag "${label}" sideways`}>
      <span className="number-label" onPointerDown={onLabelDown} onPointerMove={onLabelMove} onPointerUp={onLabelUp} onPointerCancel={onLabelUp}
        onClick={(event) => { if (dragged.current) event.preventDefault(); dragged.current = false; }}>
        {label}
      </span>
      <input
        ref={input}
        type="text"
        inputMode="decimal"
        value={text}
        disabled={disabled}
        data-testid={testId}
        aria-invalid={error ? true : undefined}
        onFocus={(event) => {
          if (message) setMessage(null);
          event.target.select();
        }}
        onChange={(event) => {
          editing.current = true;
          setDraft(event.target.value);
        }}
        onBlur={commit}
        onKeyDown={onKeyDown}
      />
      {unit && <span className="number-unit">{unit}</span>}
      {message && <span className={message.kind === 'error' ? 'field-error' : 'field-note'} role={message.kind === 'error' ? 'alert' : 'status'}>{message.text}</span>}
    </label>
  );
});

interface RangeFieldProps {
  label: string; value: number; onChange: (v: number) => void; scrub: { onScrubStart: () => void; onScrubEnd: () => void };
  min?: number; max?: number; step?: number; testId?: string;
}

/** A slider with its number beside it: drag either, type the number; one drag is one undo step. Drawn again only when what it shows changes (as NumberField). */
export function RangeField({ scrub, ...props }: RangeFieldProps) {
  const onChange = useLatest(props.onChange), onScrubStart = useLatest(scrub.onScrubStart), onScrubEnd = useLatest(scrub.onScrubEnd);
  return <RangeFieldView {...props} onChange={onChange} onScrubStart={onScrubStart} onScrubEnd={onScrubEnd} />;
}

const RangeFieldView = memo(function RangeFieldView({ label, value, onChange, onScrubStart, onScrubEnd, min = 0, max = 1, step = 0.01, testId }:
  Omit<RangeFieldProps, 'scrub'> & RangeFieldProps['scrub']) {
  const scrub = { onScrubStart, onScrubEnd };
  return (
    <span className="range-field">
      <input
        type="range" min={min} max={max} step={step} value={value} aria-label={label} data-testid={testId}
        onPointerDown={scrub.onScrubStart} onPointerUp={scrub.onScrubEnd} onPointerCancel={scrub.onScrubEnd}
        onChange={(e) => onChange(Number(e.target.value))}
      />
      <NumberField label={label} value={value} min={min} max={max} step={step} onChange={onChange} {...scrub} />
    </span>
  );
});
