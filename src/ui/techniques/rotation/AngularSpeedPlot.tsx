import type { MethodSamples, RotationMethod } from '../../../document/index';
import { formatNumber, gridStep } from '../../kit/format';
import type { TimeAxis } from '../../kit/timeAxis';
import { METHOD_COLORS } from './SphereView';

export interface AngularSpeedPlotProps {
  samples: MethodSamples[];
  method: RotationMethod;
  /** The time axis shared with the key time line above. */
  axis: TimeAxis;
  keyTimesSec: readonly number[];
  timeSec: number;
  width: number;
  height?: number;
}

/**
 * How fast the object turns, in degrees per second over time, for the chosen method (bold)
 * and the others (ghosted): slerp is flat between keys with jumps at them, lerp sags and
 * peaks, Bezier and squad are smooth through the keys, C2 is smooth in its slope as well.
 */
export function AngularSpeedPlot({ samples, method, axis, keyTimesSec, timeSec, width, height = 170 }: AngularSpeedPlotProps) {
  const MARGIN = { left: axis.leftPx, top: 14, bottom: 18 };
  const plotWidth = axis.widthPx;
  const durationSec = axis.durationSec;
  const plotHeight = height - MARGIN.top - MARGIN.bottom;
  // scaled to the chosen method: a ghost's spike is clipped rather than flattening the rest
  let max = 1;
  const chosen = samples.find((s) => s.method === method);
  for (const v of (chosen ?? samples[0])?.speedDegPerSec ?? []) max = Math.max(max, v);
  max *= 1.15;
  const xOf = axis.xOf;
  const yOf = (v: number) => MARGIN.top + (1 - v / max) * plotHeight;
  const pathOf = (speed: Float64Array): string => {
    let d = '';
    const n = speed.length;
    // each speed belongs to the middle of its sample interval
    for (let i = 0; i < n; i++) d += `${i === 0 ? 'M' : 'L'}${xOf(((i + 0.5) / n) * durationSec).toFixed(1)},${yOf(speed[i]!).toFixed(1)}`;
    return d;
  };
  const vStep = gridStep(plotHeight / max, 28);
  return (
    <svg width={width} height={height} className="speed-plot" data-testid="angular-speed-plot" data-peak-deg-per-sec={(max / 1.15).toFixed(1)}>
      <defs>
        <clipPath id="speed-plot-area"><rect x={MARGIN.left} y={MARGIN.top - 2} width={plotWidth} height={plotHeight + 2} /></clipPath>
      </defs>
      {Array.from({ length: Math.floor(max / vStep) + 1 }, (_, k) => k * vStep).map((v) => (
        <g key={v}>
          <line className={v === 0 ? 'axis' : 'grid'} x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={yOf(v)} y2={yOf(v)} />
          <text className="grid-label" x={4} y={yOf(v) + 4}>{formatNumber(v, 0)}</text>
        </g>
      ))}
      {axis.ticks.map((tick) => <text key={tick.label} className="grid-label" x={tick.xInPx + 2} y={height - 4}>{tick.label}</text>)}
      <text className="axis-title" x={MARGIN.left + 4} y={10}>angular speed (°/s)</text>
      {keyTimesSec.map((t, i) => <line key={i} className="key-time" x1={xOf(t)} x2={xOf(t)} y1={MARGIN.top} y2={MARGIN.top + plotHeight} />)}
      <g clipPath="url(#speed-plot-area)">
        {samples.filter((s) => s.method !== method).map((s) => (
          <path key={s.method} className="speed-ghost" stroke={METHOD_COLORS[s.method]} d={pathOf(s.speedDegPerSec)} />
        ))}
      </g>
      {chosen && <path className="speed-line" stroke={METHOD_COLORS[method]} d={pathOf(chosen.speedDegPerSec)} data-testid="angular-speed" />}
      {timeSec >= 0 && timeSec <= durationSec && <line className="playhead-line" x1={xOf(timeSec)} x2={xOf(timeSec)} y1={MARGIN.top} y2={MARGIN.top + plotHeight} />}
    </svg>
  );
}
