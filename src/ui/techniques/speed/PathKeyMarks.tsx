/** Label spacing: a key's number is shown only this far (px) below or above the last one shown. */
const KEY_LABEL_GAP_PX = 10;

/**
 * Where the path's keys fall along the distance: one dashed path of lines across the plot
 * (one attribute to update while a key is dragged) and the keys' numbers on the right,
 * those that would overlap the one before left out.
 */
export function PathKeyMarks({ along, yOf, left, width }: { along: readonly number[]; yOf: (s: number) => number; left: number; width: number }) {
  let lines = '';
  const labels: Array<{ index: number; y: number }> = [];
  let lastLabelY = -Infinity;
  for (let i = 0; i < along.length; i++) {
    const y = yOf(along[i]!);
    lines += `M${left},${y.toFixed(1)}h${width}`;
    if (Math.abs(y - lastLabelY) >= KEY_LABEL_GAP_PX) {
      labels.push({ index: i, y });
      lastLabelY = y;
    }
  }
  return (
    <g className="path-key-mark" data-testid="path-key-marks" data-count={along.length}>
      <path d={lines} />
      {labels.map(({ index, y }) => <text key={index} x={left + width + 2} y={y + 3}>{index + 1}</text>)}
    </g>
  );
}
