import {
  setSolidAxis, setSolidCenter, solidAutoAxis, solidAutoCenter, solidSourceMesh, type Project, type SolidDoc, type SolidEdit,
} from '../../../document/index';
import { NumberField } from '../../kit/NumberField';

type Vec3 = [number, number, number];

/** The middle of the bounding box of positions (3 numbers a vertex). */
function boundsMiddle(p: ArrayLike<number>): Vec3 {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) { lo[i % 3] = Math.min(lo[i % 3]!, p[i]!); hi[i % 3] = Math.max(hi[i % 3]!, p[i]!); }
  return [(lo[0]! + hi[0]!) / 2, (lo[1]! + hi[1]!) / 2, (lo[2]! + hi[2]!) / 2];
}

/** Three number fields, x y z, after a label; a typed one changes that coordinate alone. */
function VecFields({ label, value, testId, disabled, set }: {
  label: string; value: readonly number[]; testId: string; disabled: boolean; set: (v: Vec3) => void;
}) {
  return (
    <span className="solid-vec" aria-label={label}>
      <span className="muted">{label}</span>
      {(['x', 'y', 'z'] as const).map((axis, d) => (
        <NumberField key={axis} label={axis} value={value[d] ?? 0} step={0.05} digits={3} testId={`${testId}-${axis}`} disabled={disabled}
          onChange={(v) => set(value.map((x, j) => (j === d ? v : x)) as Vec3)} />
      ))}
    </span>
  );
}

/** "automatic", or a button that makes the fields automatic again. */
function Auto({ own, testId, what, disabled, reset }: { own: boolean; testId: string; what: string; disabled: boolean; reset: () => void }) {
  return own
    ? <button type="button" data-testid={testId} disabled={disabled} title={`Make the ${what} automatic again`} onClick={reset}>automatic</button>
    : <span className="muted solid-auto" data-testid={`${testId}-is`}>automatic</span>;
}

/**
 * Shape k's center (radial rays, sphere merge) or axis and orientation (axial slices) as typed
 * fields, automatic until one is typed: the automatic values are shown, a typed coordinate
 * makes them the shape's own. Each edit goes through `change` (the correspondence is made
 * again); a center the shape is not star-shaped from is the method's refusal in words, the
 * project kept. A typed end of a bent axis makes it straight from start to end.
 */
export function SolidPlacement({ solid, k, busy, change }: {
  solid: SolidDoc; k: number; busy: boolean; change: (label: string, edit: (p: Project) => SolidEdit) => void;
}) {
  const shape = solid.shapes[k]!;
  if (solid.method === 'radial' || solid.method === 'sphere') {
    const auto = solidAutoCenter(shape.source);
    // no kernel point found: the fields start at the middle of its bounds, for the animator to try a center of their own
    const center = shape.center ?? (auto ? [auto[0]!, auto[1]!, auto[2]!] : boundsMiddle(solidSourceMesh(shape.source).mesh.positions));
    return (
      <div className="solid-placement" data-testid={`solid-placement-${k}`}>
        <VecFields label="center" value={center} testId={`solid-center-${k}`} disabled={busy}
          set={(v) => change(`Shape ${k + 1}'s center`, (p) => setSolidCenter(p, solid.id, k, v))} />
        {!shape.center && !auto && <span className="muted">(no kernel point found: the middle of its bounds{solid.method === 'sphere' ? '; the sphere merge embeds it by relaxation' : ''})</span>}
        <Auto own={!!shape.center} testId={`solid-center-auto-${k}`} what="center" disabled={busy}
          reset={() => change(`Shape ${k + 1}'s center automatic`, (p) => setSolidCenter(p, solid.id, k, null))} />
      </div>
    );
  }
  if (solid.method !== 'axial') return null;
  const axis = shape.axis ?? solidAutoAxis(shape.source);
  const start = axis[0]!, end = axis[axis.length - 1]!;
  const setEnd = (which: 0 | 1) => (v: Vec3) => change(`Shape ${k + 1}'s axis ${which ? 'end' : 'start'}`,
    (p) => setSolidAxis(p, solid.id, k, which ? [[...start] as Vec3, v] : [v, [...end] as Vec3]));
  return (
    <div className="solid-placement" data-testid={`solid-placement-${k}`}>
      <VecFields label="axis from" value={start} testId={`solid-axis-start-${k}`} disabled={busy} set={setEnd(0)} />
      <VecFields label="to" value={end} testId={`solid-axis-end-${k}`} disabled={busy} set={setEnd(1)} />
      {axis.length > 2 && <span className="muted" title="A typed end makes it straight">(bent: {axis.length} points)</span>}
      <Auto own={!!shape.axis} testId={`solid-axis-auto-${k}`} what="axis" disabled={busy}
        reset={() => change(`Shape ${k + 1}'s axis automatic`, (p) => setSolidAxis(p, solid.id, k, null))} />
      {shape.orientation
        ? <VecFields label="orientation" value={shape.orientation} testId={`solid-orientation-${k}`} disabled={busy}
          set={(v) => change(`Shape ${k + 1}'s orientation`, (p) => setSolidAxis(p, solid.id, k, shape.axis, v))} />
        : <button type="button" data-testid={`solid-orientation-set-${k}`} disabled={busy} title="Ray 0 of each slice points along the coordinate axis least along the axis: type your own"
          onClick={() => change(`Shape ${k + 1}'s orientation`, (p) => setSolidAxis(p, solid.id, k, shape.axis, [1, 0, 0]))}>orientation…</button>}
      {shape.orientation && <Auto own testId={`solid-orientation-auto-${k}`} what="orientation" disabled={busy}
        reset={() => change(`Shape ${k + 1}'s orientation automatic`, (p) => setSolidAxis(p, solid.id, k, shape.axis, null))} />}
    </div>
  );
}
