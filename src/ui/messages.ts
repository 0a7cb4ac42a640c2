import type { PathDoc } from '../document/index';
import type { InvalidInputError } from '../engine/index';
import { CURVE_INFO } from './curveInfo';

/**
 * The engine's refusal in the editor's words: keys rather than points, and what to do
 * about it. Falls back to the engine's own message, which always names the field.
 */
export function describeCurveProblem(path: PathDoc, error: InvalidInputError): string {
  const count = path.keys.length;
  const label = CURVE_INFO[path.kind].label;
  const atLeast = /needs at least (\d+) points, got (\d+)/.exec(error.message);
  if (error.field === 'points' && atLeast) {
    const needed = Number(atLeast[1]);
    const more = needed - count;
    return `${label} needs at least ${needed} keys; this path has ${count}. Click in a view to add ${more} more.`;
  }
  if (error.field === 'points' && /3n \+ 1/.test(error.message)) {
    const up = (3 - ((count - 1) % 3)) % 3, down = (count - 1) % 3;
    return `${label} needs 4, 7, 10, … keys (3n + 1); this path has ${count}: add ${up} or delete ${down}.`;
  }
  const coincides = /^points\[(\d+)\]$/.exec(error.field);
  if (coincides && /coincides/.test(error.message)) {
    const i = Number(coincides[1]);
    return `Keys ${i} and ${i + 1} are at the same place, and chordal spacing needs them apart: move one, or choose uniform spacing.`;
  }
  if (error.field === 'curve' && /zero length/.test(error.message)) {
    return 'All keys are at the same place, so the path has no length: move a key.';
  }
  return error.message.replace(/\bpoints\b/g, 'keys');
}

/** The speed control's refusal in the editor's words. */
export function describeTimingProblem(error: InvalidInputError): string {
  if (error.field === 'pairs' && /zero speed/.test(error.message)) {
    return 'The drawn speed is zero everywhere, so the object never moves: raise a velocity key.';
  }
  return error.message.replace(/\bpairs\b/g, 'keys');
}
