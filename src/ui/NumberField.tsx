import { useEffect, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { formatNumber } from './viewMath';

export interface NumberFieldProps {
  label: string;
  value: number;
  /** Called with a typed or stepped value; `phase` says whether it is part of a drag. */
  onChange: (value: number) => void;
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
export function NumberField(props: NumberFieldProps) {
  const { label, value, onChange, step = 0.1, min = -Infinity, max = Infinity, digits = 3, unit, testId, disabled } = props;
  const [text, setText] = useState(formatNumber(value, digits));
  const [error, setError] = useState<string | null>(null);
  const editing = useRef(false);
  const scrub = useRef<{ x: number; start: number; moved: boolean } | null>(null);

  useEffect(() => {
    if (!editing.current) setText(formatNumber(value, digits));
  }, [value, digits]);

  const clamp = (x: number) => Math.min(max, Math.max(min, x));

  const commit = () => {
    editing.current = false;
    const parsed = Number(text.trim());
    if (text.trim() === '' || !Number.isFinite(parsed)) {
      setError(`"${text}" is not a number`);
      setText(formatNumber(value, digits));
      return;
    }
    setError(null);
    const next = clamp(parsed);
    setText(formatNumber(next, digits));
    if (next !== value) onChange(next);
  };

  const onKeyDown = (event: KeyboardEvent<HTMLInputElement>) => {
    if (event.key === 'Enter') {
      commit();
      (event.target as HTMLInputElement).select();
    } else if (event.key === 'Escape') {
      editing.current = false;
      setError(null);
      setText(formatNumber(value, digits));
      (event.target as HTMLInputElement).blur();
    } else if (event.key === 'ArrowUp' || event.key === 'ArrowDown') {
      event.preventDefault();
      const next = clamp(value + (event.key === 'ArrowUp' ? 1 : -1) * step * (event.shiftKey ? 10 : 1));
      editing.current = false;
      setError(null);
      onChange(next);
    }
  };

  const onLabelDown = (event: PointerEvent<HTMLSpanElement>) => {
    if (disabled || event.button !== 0) return;
    (event.target as HTMLElement).setPointerCapture(event.pointerId);
    scrub.current = { x: event.clientX, start: value, moved: false };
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
    onChange(clamp(s.start + Math.round(dx / 2) * step * (event.shiftKey ? 10 : 1)));
  };
  const onLabelUp = () => {
    if (scrub.current?.moved) props.onScrubEnd?.();
    scrub.current = null;
  };

  return (
    <label className={`number-field${error ? ' invalid' : ''}`} title={error ?? `Type a value, use arrow keys, or drag "${label}" sideways`}>
      <span className="number-label" onPointerDown={onLabelDown} onPointerMove={onLabelMove} onPointerUp={onLabelUp}>
        {label}
      </span>
      <input
        type="text"
        inputMode="decimal"
        value={text}
        disabled={disabled}
        data-testid={testId}
        aria-invalid={error ? true : undefined}
        onFocus={(event) => {
          editing.current = true;
          event.target.select();
        }}
        onChange={(event) => {
          editing.current = true;
          setText(event.target.value);
        }}
        onBlur={commit}
        onKeyDown={onKeyDown}
      />
      {unit && <span className="number-unit">{unit}</span>}
      {error && <span className="field-error" role="alert">{error}</span>}
    </label>
  );
}
