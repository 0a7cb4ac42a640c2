import { formatNumber, gridStep } from './format';

/** The left and right margins every time-based panel keeps, so their time axes line up. */
export const TIME_MARGIN = { left: 52, right: 14 } as const;

export interface TimeTick {
  readonly timeSec: number;
  readonly xInPx: number;
  readonly label: string;
}

/**
 * One time axis for every panel drawn over time (speed graph, orientation keys, angular
 * speed): time runs from 0 at `leftPx` to durationSec at leftPx + widthPx. Ticks fall on
 * whole frames at a readable spacing, labelled in frames ("48") or seconds ("2s").
 */
export interface TimeAxis {
  readonly durationSec: number;
  readonly leftPx: number;
  readonly widthPx: number;
  xOf(timeSec: number): number;
  /** The time under x, clamped to [0, durationSec]. */
  timeAt(xInPx: number): number;
  readonly ticks: readonly TimeTick[];
}

export function timeAxis(durationSec: number, fps: number, leftPx: number, widthPx: number, units: 'frames' | 'seconds' = 'frames'): TimeAxis {
  const pxPerSec = widthPx / durationSec;
  const ticks: TimeTick[] = [];
  if (units === 'frames') {
    // a step of 1, 2, 5 x 10^k frames, at least 44 px apart
    const stepFrames = Math.max(1, gridStep(pxPerSec / fps, 44));
    const frames = Math.round(durationSec * fps);
    for (let k = 0; k < 500 && k * stepFrames <= frames + 1e-9; k++) {
      const frame = Math.round(k * stepFrames);
      ticks.push({ timeSec: frame / fps, xInPx: leftPx + (frame / fps) * pxPerSec, label: String(frame) });
    }
  } else {
    const step = gridStep(pxPerSec, 60);
    const decimals = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
    for (let k = 0; k < 500 && k * step <= durationSec * (1 + 1e-9); k++) {
      ticks.push({ timeSec: k * step, xInPx: leftPx + k * step * pxPerSec, label: `${formatNumber(k * step, decimals)}s` });
    }
  }
  return {
    durationSec, leftPx, widthPx, ticks,
    xOf: (timeSec) => leftPx + timeSec * pxPerSec,
    timeAt: (xInPx) => Math.min(durationSec, Math.max(0, (xInPx - leftPx) / pxPerSec)),
  };
}
