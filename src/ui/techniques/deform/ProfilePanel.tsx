import { DEFORMER_LABELS, meshFocusOf, type DeformerDoc, type EvaluatedMesh } from '../../../document/index';
import { useElementSize } from '../../kit/useElementSize';
import { useEvaluated, usePlayhead, useSession } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { svgPolyline } from '../../kit/svgPath';

type Global = Extract<DeformerDoc, { kind: 'taper' | 'twist' | 'bend' }>;

const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;
const HEIGHT = 120;
const MARGIN = { left: 46, right: 12, top: 16, bottom: 22 };

/** What a global deformer does along its axis: r(z) for a taper, theta(z) for a twist, the bend angle for a bend. */
function profileOf(d: Global): { label: string; unit: string; at(c: number): number; lo: number; hi: number } {
  const clamp = (c: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, c));
  const lerp = (lo: number, hi: number, a: number, b: number) => (c: number) => a + ((b - a) * (clamp(c, lo, hi) - lo)) / (hi - lo);
  switch (d.kind) {
    case 'taper': return { label: 'r(z): scale across the axis', unit: '', at: lerp(d.zMin, d.zMax, d.scaleMin, d.scaleMax), lo: d.zMin, hi: d.zMax };
    case 'twist': return { label: 'θ(z): turn about the axis', unit: '°', at: lerp(d.zMin, d.zMax, d.angleMinDeg, d.angleMaxDeg), lo: d.zMin, hi: d.zMax };
    case 'bend': return { label: 'θ(y): bend angle', unit: '°', at: (c) => (d.rate * (clamp(c, d.yMin, d.yMax) - d.y0) * 180) / Math.PI, lo: d.yMin, hi: d.yMax };
  }
}

/**
 * The stack's global deformers as functions of the coordinate along their axis, at the
 * playhead: a plot each, the region shaded, the mesh's extent marked, so that what a value
 * does reads at a glance (and what a keyed value does over time, by playing).
 */
export function ProfilePanel() {
  const evaluated = useEvaluated();
  const playhead = usePlayhead();
  const selection = useSession().selection;
  const [container, [width]] = useElementSize<HTMLDivElement>();
  const meshId = meshFocusOf(evaluated.project);
  const model = meshId ? evaluated.meshes[meshId] : undefined;
  if (!model) return <EmptyPanel className="profile-panel" label="Profiles" text="This project has no mesh." />;
  const globals = model.deformersAt(playhead).filter((d): d is Global => d.kind === 'taper' || d.kind === 'twist' || d.kind === 'bend');
  return (
    <section className="panel profile-panel" aria-label="Profiles">
      <div className="profile-plots" ref={container}>
        {globals.length === 0 && <p className="muted hint panel-hint">Add a taper, twist or bend: its profile along its axis is drawn here.</p>}
        {width > 0 && globals.map((d) => (
          <Profile key={d.id} deformer={d} model={model} widthPx={Math.max(220, Math.min(520, (width - 16) / Math.min(3, globals.length) - 12))}
            selected={selection?.family === 'deform' && selection.recordId === d.id} />
        ))}
      </div>
    </section>
  );
}

function Profile({ deformer, model, widthPx, selected }: { deformer: Global; model: EvaluatedMesh; widthPx: number; selected: boolean }) {
  const profile = profileOf(deformer);
  const a = AXIS_INDEX[deformer.axis];
  const meshLo = model.bounds.min[a], meshHi = model.bounds.max[a];
  const span = Math.max(meshHi, profile.hi) - Math.min(meshLo, profile.lo) || 1;
  const c0 = Math.min(meshLo, profile.lo) - 0.05 * span, c1 = Math.max(meshHi, profile.hi) + 0.05 * span;
  const samples = 96;
  const values = Array.from({ length: samples + 1 }, (_, i) => profile.at(c0 + ((c1 - c0) * i) / samples));
  let v0 = Math.min(0, ...values), v1 = Math.max(...values, deformer.kind === 'taper' ? 1 : 0);
  if (v1 - v0 < 1e-9) { v0 -= 1; v1 += 1; }
  const plotW = widthPx - MARGIN.left - MARGIN.right, plotH = HEIGHT - MARGIN.top - MARGIN.bottom;
  const x = (c: number) => MARGIN.left + ((c - c0) / (c1 - c0)) * plotW;
  const y = (v: number) => MARGIN.top + (1 - (v - v0) / (v1 - v0)) * plotH;
  const d = svgPolyline(samples + 1, (i) => x(c0 + ((c1 - c0) * i) / samples), (i) => y(values[i]!));
  const axisName = deformer.axis;
  return (
    <figure className={`profile${selected ? ' selected' : ''}`} data-testid={`profile-${deformer.id}`}>
      <figcaption><strong>{deformer.name}</strong> <span className="muted">{DEFORMER_LABELS[deformer.kind]}: {profile.label}</span></figcaption>
      <svg width={widthPx} height={HEIGHT} role="img" aria-label={`${deformer.name}: ${profile.label} along ${axisName}`}>
        <rect className="profile-region" x={x(profile.lo)} y={MARGIN.top} width={Math.max(0, x(profile.hi) - x(profile.lo))} height={plotH} />
        <line className="axis" x1={MARGIN.left} x2={MARGIN.left + plotW} y1={y(0)} y2={y(0)} />
        <line className="profile-mesh" x1={x(meshLo)} x2={x(meshHi)} y1={HEIGHT - MARGIN.bottom + 4} y2={HEIGHT - MARGIN.bottom + 4} />
        <path className="profile-curve" d={d} data-testid={`profile-curve-${deformer.id}`} />
        {[v0, v1].map((v) => <text key={v} className="grid-label" x={4} y={y(v) + 4}>{formatNumber(v, 2)}{profile.unit}</text>)}
        {[profile.lo, profile.hi].map((c, i) => <text key={i} className="grid-label" x={x(c)} y={HEIGHT - 4} textAnchor="middle">{formatNumber(c, 2)}</text>)}
        <text className="grid-label" x={MARGIN.left + plotW} y={HEIGHT - 4} textAnchor="end">{axisName}</text>
      </svg>
    </figure>
  );
}
