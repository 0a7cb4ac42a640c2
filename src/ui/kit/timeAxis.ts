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

/**
 * The axis over [0, durationSec], or over `span` = [startSec, endSec] of it when a panel
 * is zoomed in time.
 */
export function timeAxis(durationSec: number, fps: number, leftPx: number, widthPx: number, units: 'frames' | 'seconds' = 'frames',
  span: readonly [number, number] = [0, durationSec]): TimeAxis {
  const [startSec, endSec] = span;
  const pxPerSec = widthPx / (endSec - startSec);
  const xOf = (timeSec: number) => leftPx + (timeSec - startSec) * pxPerSec;
  const ticks: TimeTick[] = [];
  if (units === 'frames') {
    // a step of 1, 2, 5 x 10^k frames, at least 44 px apart
    const stepFrames = Math.max(1, gridStep(pxPerSec / fps, 44));
    const first = Math.ceil((startSec * fps) / stepFrames - 1e-9), frames = Math.min(Math.round(durationSec * fps), endSec * fps);
    for (let k = first; k - first < 500 && k * stepFrames <= frames + 1e-9; k++) {
      const frame = Math.round(k * stepFrames);
      ticks.push({ timeSec: frame / fps, xInPx: xOf(frame / fps), label: String(frame) });
    }
  } else {
    const step = gridStep(pxPerSec, 60);
    const decimals = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
    const first = Math.ceil(startSec / step - 1e-9);
    for (let k = first; k - first < 500 && k * step <= endSec * (1 + 1e-9); k++) {
      ticks.push({ timeSec: k * step, xInPx: xOf(k * step), label: `${formatNumber(k * step, decimals)}s` });
    }
  }
  return {
    durationSec, leftPx, widthPx, ticks, xOf,
    timeAt: (xInPx) => Math.min(durationSec, Math.max(0, startSec + (xInPx - leftPx) / pxPerSec)),
  };
}

/**
 * A time span zoomed by `factor` (below 1: in) about the time at `anchorSec`, kept inside
 * [0, durationSec] and at least `minSec` wide; panned by `shiftSec`.
 */
export function zoomWindow(span: readonly [number, number], durationSec: number, factor: number, anchorSec: number, shiftSec = 0, minSec = 0.05): [number, number] {
  const [start, end] = span;
  const width = Math.min(durationSec, Math.max(minSec, (end - start) * factor));
  let next = anchorSec - ((anchorSec - start) / (end - start)) * width + shiftSec;
  next = Math.min(durationSec - width, Math.max(0, next));
  return [next, next + width];
}
