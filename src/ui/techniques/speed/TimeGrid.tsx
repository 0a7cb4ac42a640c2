import { memo } from 'react';
import type { TimeTick } from '../../kit/timeAxis';

/**
 * The speed graph's time ruler: a grid line down both plots and a label at each tick. Its own
 * component, drawn again only when the ticks or the plot's size change, not on every step of
 * a path key's drag (which changes the distance, not the time; issue 16, defect 10).
 */
export const TimeGrid = memo(function TimeGrid({ ticks, top, bottom, right }: {
  ticks: readonly TimeTick[];
  /** The plots' top and bottom, in px. */
  top: number;
  bottom: number;
  /** The plots' right end: a label near it is drawn to the left of its line. */
  right: number;
}) {
  return (
    <>
      {ticks.map((tick) => {
        const nearEnd = tick.xInPx > right - 30;
        return (
          <g key={tick.label}>
            <line className="grid" x1={tick.xInPx} x2={tick.xInPx} y1={top} y2={bottom} />
            <text className="grid-label" x={nearEnd ? tick.xInPx - 2 : tick.xInPx + 2} y={12} textAnchor={nearEnd ? 'end' : 'start'}>{tick.label}</text>
          </g>
        );
      })}
    </>
  );
});
