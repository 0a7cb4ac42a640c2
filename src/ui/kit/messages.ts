import type { PathDoc } from '../../document/index';
import type { InvalidInputError } from '../../engine/index';
import { CURVE_LABELS } from './curveNames';
import { formatNumber } from './format';

/**
 * The engine's refusal of a path in the editor's words, from its code and details: keys
 * rather than points, and what to do about it. Falls back to the engine's own message,
 * which always names the field.
 */
export function describeCurveProblem(path: PathDoc, error: InvalidInputError): string {
  const count = path.keys.length;
  const label = CURVE_LABELS[path.kind];
  switch (error.code) {
    case 'too-few-points': {
      // Bezier keys are every third control point: the engine counts control points
      const needed = path.kind === 'bezier' ? 2 : Number(error.details.needed);
      return `${label} needs at least ${needed} keys; this path has ${count}. Click in a view to add ${needed - count} more.`;
    }
    case 'point-count': {
      const up = (3 - ((count - 1) % 3)) % 3, down = (count - 1) % 3;
      return `${label} needs 4, 7, 10, … keys (3n + 1); this path has ${count}: add ${up} or delete ${down}.`;
    }
    case 'coincident-points': {
      const i = Number(error.details.index);
      return `Keys ${i} and ${i + 1} are at the same place, and chordal spacing needs them apart: move one, or choose uniform spacing.`;
    }
    case 'zero-length':
      return 'All keys are at the same place, so the path has no length: move a key.';
    default:
      return error.message.replace(/\bpoints\b/g, 'keys');
  }
}

/** The speed control's refusal in the editor's words. */
export function describeTimingProblem(error: InvalidInputError): string {
  if (error.code === 'zero-speed') return 'The drawn speed is zero everywhere, so the object never moves: raise a velocity key.';
  // a path key's time (the key-times mode): said as the key, with what to do
  const keyTime = /^keys\[(\d+)\]\.timeSec$/.exec(error.field);
  if (keyTime) {
    const n = Number(keyTime[1]) + 1;
    if (error.code === 'out-of-range') {
      return `Key ${n} is timed at ${formatNumber(Number(error.details.value), 2)} s, after the end (${formatNumber(Number(error.details.max), 2)} s): lengthen the Duration, or give the key an earlier frame.`;
    }
    return `${error.message.slice(error.field.length + 2).replace(/^k/, 'K')}: free the key in time, or give it a later frame.`;
  }
  return error.message.replace(/\bpairs\b/g, 'keys');
}
