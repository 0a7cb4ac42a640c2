import { validateProject, type ParseResult } from './io';
import { isObject, randomId, updateIn, type ProjectStorage } from './storage';

/** Where kept copies live: one array, so keeping a copy is one atomic update. */
export const KEPT_COPIES_KEY = 'kept-copies';
/** How many kept copies are kept; keeping one more drops the oldest. */
export const MAX_KEPT_COPIES = 20;

/** A project kept aside so that resolving a conflict loses nothing; listCopies shows these. */
export interface KeptCopy {
  readonly id: string;
  /** The project's name (empty when the kept value has none). */
  readonly name: string;
  /** Date.now() when it was kept. */
  readonly savedAt: number;
  /** Why it was kept, in words for the user (e.g. COPY_REASON_OTHER_TAB). */
  readonly reason: string;
}
type StoredCopy = KeptCopy & { readonly project: unknown };

/** Reason of the copy keepMine makes of the other tab's version. */
export const COPY_REASON_OTHER_TAB = 'Saved in another tab, then replaced by this tab\'s version';
/** Reason of the copy takeTheirs makes of this tab's unsaved version. */
export const COPY_REASON_THIS_TAB = 'Unsaved changes of a tab that opened another tab\'s version instead';
/** Reason of the copy a flush makes when the tab is hidden with unsaved changes during a conflict. */
export const COPY_REASON_HIDDEN = 'Unsaved changes of a tab closed or hidden while another tab had saved';

function readCopies(raw: unknown): StoredCopy[] {
  if (!Array.isArray(raw)) return [];
  return raw.filter((c): c is StoredCopy => isObject(c) && typeof c.id === 'string' && 'project' in c);
}

/**
 * Keeps `project` aside with a reason for the user. It is stored as given, not checked by
 * the schema, so that even a version this editor cannot read (a newer one) is not lost;
 * loadCopy checks it. At most MAX_KEPT_COPIES are kept: the oldest beyond that is dropped.
 */
export async function keepCopy(storage: ProjectStorage, project: unknown, reason: string): Promise<KeptCopy> {
  const name = isObject(project) && typeof project.name === 'string' ? project.name : '';
  const copy: StoredCopy = { id: randomId(), name, savedAt: Date.now(), reason, project };
  await updateIn(storage, KEPT_COPIES_KEY, (current) => [copy, ...readCopies(current)].slice(0, MAX_KEPT_COPIES));
  return { id: copy.id, name, savedAt: copy.savedAt, reason };
}

/** The kept copies, newest first, without their projects (loadCopy reads one). */
export async function listCopies(storage: ProjectStorage): Promise<KeptCopy[]> {
  return readCopies(await storage.load(KEPT_COPIES_KEY)).map(({ id, name, savedAt, reason }) => ({ id, name, savedAt, reason }));
}

/**
 * A kept copy's project, migrated and checked like an opened file (validateProject);
 * null when there is no copy with that id.
 */
export async function loadCopy(storage: ProjectStorage, id: string): Promise<ParseResult | null> {
  const copy = readCopies(await storage.load(KEPT_COPIES_KEY)).find((c) => c.id === id);
  return copy ? validateProject(copy.project) : null;
}

/** Deletes a kept copy; false when there was none with that id. */
export async function deleteCopy(storage: ProjectStorage, id: string): Promise<boolean> {
  let found = false;
  await updateIn(storage, KEPT_COPIES_KEY, (current) => {
    const copies = readCopies(current);
    const rest = copies.filter((c) => c.id !== id);
    found = rest.length < copies.length;
    return found ? rest : undefined;
  });
  return found;
}
