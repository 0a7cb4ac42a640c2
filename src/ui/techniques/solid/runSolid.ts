import { withCorrespondence, type Id, type SolidEdit } from '../../../document/index';

/** A correspondence being made: how far it is (null: unknown), and a way to stop it. */
export interface SolidJob {
  progress(): number | null;
  cancel(): void;
}

/**
 * Makes the correspondence of solid `id` in `result`'s project, then calls `done` with the
 * project, or the method's refusal. The work waits two frames first, so the working bar is on
 * screen before the main thread is busy (the sphere merge of the samples takes a tenth of a
 * second to one, sheets one to five); Cancel before then stops it.
 */
export function runCorrespondence(result: SolidEdit, id: Id, done: (result: SolidEdit) => void): SolidJob {
  let cancelled = false;
  const run = () => {
    if (cancelled) return;
    const checked = withCorrespondence(result, id);
    if (!cancelled) done(checked);
  };
  requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(run, 0)));
  return { progress: () => null, cancel: () => { cancelled = true; } };
}
