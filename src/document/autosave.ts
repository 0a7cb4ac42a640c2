import type { ProjectStore } from './history';
import { validateProject, type ParseResult } from './io';
import { COPY_REASON_HIDDEN, COPY_REASON_OTHER_TAB, COPY_REASON_THIS_TAB, keepCopy } from './keptCopies';
import type { Project } from './schema';
import { isObject, randomId, updateIn, type ProjectStorage } from './storage';

// the storage and the kept copies, where autosave's callers have found them so far
export * from './storage';
export * from './keptCopies';

export const AUTOSAVE_KEY = 'open-project';
const REJECTED_KEY = 'rejected-project';

/**
 * What autosave stores under AUTOSAVE_KEY. `revision` goes up by one with every write;
 * a writer writes only over the revision it last loaded or wrote, which is how a tab
 * finds out that another tab saved in between. Earlier versions stored the bare project;
 * such a record reads as revision 0 by an unknown writer.
 */
export interface AutosaveRecord {
  readonly revision: number;
  /** Which autosaver (tab) wrote it: random per startAutosave. */
  readonly writer: string;
  /** Date.now() of the write. */
  readonly savedAt: number;
  readonly project: Project;
}

/** A stored record as read back: its project not yet checked by the schema. */
type StoredRecord = Omit<AutosaveRecord, 'project'> & { readonly project: unknown };


function readRecord(raw: unknown): StoredRecord | null {
  if (raw === undefined || raw === null) return null;
  if (isObject(raw) && Number.isInteger(raw.revision) && typeof raw.writer === 'string' && 'project' in raw) {
    return { revision: raw.revision as number, writer: raw.writer, savedAt: typeof raw.savedAt === 'number' ? raw.savedAt : 0, project: raw.project };
  }
  return { revision: 0, writer: '', savedAt: 0, project: raw };
}

/** The autosaved project as loadAutosaved gives it: pass `revision` on to startAutosave. */
export type LoadedAutosave = ParseResult & { readonly revision: number };

/**
 * Loads the autosaved project, with the revision it was saved as (0 for records saved
 * before revisions existed). A saved project that no longer passes the schema is kept
 * aside under another key (not overwritten by the next save) and reported.
 */
export async function loadAutosaved(storage: ProjectStorage): Promise<LoadedAutosave | null> {
  const record = readRecord(await storage.load(AUTOSAVE_KEY));
  if (!record) return null;
  const result = validateProject(record.project);
  if (!result.ok) await storage.save(REJECTED_KEY, record.project);
  return { ...result, revision: record.revision };
}

// kept copies

// autosave

/**
 * 'conflict': another tab saved over the revision this tab had; this tab writes nothing
 * until takeTheirs or keepMine is called.
 */
export type SaveState = 'saved' | 'saving' | 'error' | 'conflict';

/** What another tab saved, as reported to the tab that did not save it. */
export interface AutosaveConflict {
  /** The other tab's project, migrated and checked; null when it fails the schema (see error). */
  readonly theirs: Project | null;
  /** Why theirs is null (e.g. saved by a newer version of the editor); then only keepMine can resolve. */
  readonly error?: string;
  readonly revision: number;
  readonly writer: string;
  readonly savedAt: number;
}

/** What autosavers tell each other after a write. Only a hint: the receiver reads the storage to check. */
export interface AutosaveMessage {
  readonly type: 'saved';
  readonly revision: number;
  readonly writer: string;
}

/** The part of BroadcastChannel autosave uses, so tests can pass an in-memory one. */
export interface AutosaveChannel {
  postMessage(message: AutosaveMessage): void;
  addEventListener(type: 'message', listener: (event: { data: unknown }) => void): void;
  removeEventListener(type: 'message', listener: (event: { data: unknown }) => void): void;
  close?(): void;
}

export const AUTOSAVE_CHANNEL = 'inbetween-autosave';

export interface AutosaveOptions {
  delayMs?: number;
  onState?: (state: SaveState, error?: unknown) => void;
  /**
   * Called when another tab has saved over the revision this tab had: at this tab's next
   * save (also the flush on page hide), or at once when the channel says another tab saved.
   * Called again if the other tab saves again before this tab resolves.
   */
  onConflict?: (conflict: AutosaveConflict) => void;
  /**
   * The revision the store's project was loaded from (LoadedAutosave.revision; 0 when
   * nothing was saved). If the storage holds another revision already, that is a conflict.
   * Omitted: the autosaver takes whatever revision is stored when it starts, which is
   * right only if nobody can have saved since the project was loaded.
   */
  revision?: number;
  /** Default a BroadcastChannel named AUTOSAVE_CHANNEL where there is one; null for none. */
  channel?: AutosaveChannel | null;
  /** This autosaver's id in the records it writes; default random. */
  writer?: string;
}

export interface Autosave {
  /** Saves now if there are unsaved changes (on page hide), with the same revision check. */
  flush(): Promise<void>;
  stop(): void;
  readonly state: SaveState;
  /** The open conflict, or null. */
  readonly conflict: AutosaveConflict | null;
  /** Whether the store holds changes that are not in the storage. */
  readonly unsaved: boolean;
  /** The revision this autosaver last loaded, wrote or took. */
  readonly revision: number;
  /**
   * Resolves a conflict for the other tab's version: keeps this tab's unsaved changes as a
   * kept copy (none when there are none), then gives back the stored project, which the
   * caller must load into the store at once (before any other edit); the autosaver goes on
   * from that revision. Rejects, leaving the conflict open, when the stored project fails
   * the schema or nothing is stored.
   */
  takeTheirs(): Promise<Project>;
  /**
   * Resolves a conflict for this tab's version: keeps the stored (other tab's) version as a
   * kept copy, then writes this tab's project as the next revision. Resolves to false if yet
   * another save came in between; that is reported as a new conflict and nothing was written.
   */
  keepMine(): Promise<boolean>;
}

function defaultChannel(): AutosaveChannel | null {
  return typeof BroadcastChannel === 'function' ? (new BroadcastChannel(AUTOSAVE_CHANNEL) as unknown as AutosaveChannel) : null;
}

function isMessage(data: unknown): data is AutosaveMessage {
  return isObject(data) && data.type === 'saved' && typeof data.writer === 'string';
}

/**
 * Saves the store's project shortly after every change (debounced), and at once when
 * flush() is called (on page hide). Reports its state for the editor's status line.
 *
 * Several tabs share one storage: each write goes over the revision this autosaver last
 * loaded or wrote, checked and written in one storage update. When another tab saved in
 * between, nothing is written: state 'conflict', onConflict, until takeTheirs or keepMine.
 */
export function startAutosave(store: ProjectStore, storage: ProjectStorage, options: AutosaveOptions = {}): Autosave {
  const delayMs = options.delayMs ?? 200;
  const writer = options.writer ?? randomId();
  const ownsChannel = options.channel === undefined;
  const channel = ownsChannel ? defaultChannel() : options.channel ?? null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let saved: Project = store.project;
  let base = options.revision ?? 0;
  let conflict: AutosaveConflict | null = null;
  let state: SaveState = 'saved';
  // the last project kept as a copy, so hiding the tab twice does not keep it twice
  let kept: Project | null = null;

  // one storage operation at a time, so a check never reads between this tab's own steps
  let queue: Promise<unknown> = Promise.resolve();
  const enqueue = <T>(operation: () => Promise<T>): Promise<T> => {
    const run = queue.then(operation);
    queue = run.catch(() => undefined);
    return run;
  };
  const setState = (next: SaveState, error?: unknown): void => {
    state = next;
    options.onState?.(next, error);
  };
  const cancelTimer = (): void => {
    if (timer) clearTimeout(timer);
    timer = null;
  };

  const report = (record: StoredRecord): void => {
    if (conflict?.revision === record.revision && conflict.writer === record.writer) return;
    const parsed = validateProject(record.project);
    conflict = {
      theirs: parsed.ok ? parsed.project : null,
      ...(parsed.ok ? {} : { error: parsed.error }),
      revision: record.revision, writer: record.writer, savedAt: record.savedAt,
    };
    cancelTimer();
    setState('conflict');
    options.onConflict?.(conflict);
  };

  /** Writes the store's project over revision `base`, or reports who wrote instead. */
  const save = async (force: boolean): Promise<void> => {
    if (conflict) return;
    const project = store.project;
    if (project === saved && !force) {
      if (state === 'saving') setState('saved');
      return;
    }
    // set inside the update (the assertions keep TypeScript from narrowing them to null)
    let theirs = null as StoredRecord | null;
    let written = null as number | null;
    try {
      await updateIn(storage, AUTOSAVE_KEY, (current) => {
        const record = readRecord(current);
        // nothing stored (cleared): nothing to lose, write
        if (record && record.revision !== base) {
          theirs = record;
          return undefined;
        }
        written = base + 1;
        const next: AutosaveRecord = { revision: written, writer, savedAt: Date.now(), project };
        return next;
      });
    } catch (error) {
      setState('error', error);
      return;
    }
    if (theirs) return report(theirs);
    if (written === null) return;
    base = written;
    saved = project;
    try {
      channel?.postMessage({ type: 'saved', revision: written, writer });
    } catch {
      // a closed channel: the other tabs still find out at their next save
    }
    setState(store.project === saved ? 'saved' : 'saving');
  };

  /** Reads the stored revision and reports a conflict if another tab wrote it. */
  const check = async (): Promise<void> => {
    let record: StoredRecord | null;
    try {
      record = readRecord(await storage.load(AUTOSAVE_KEY));
    } catch {
      return; // the next save reports the storage's error
    }
    if (record && record.revision !== base) report(record);
  };

  const keepUnsaved = async (reason: string): Promise<void> => {
    const mine = store.project;
    if (mine === saved || mine === kept) return;
    await keepCopy(storage, mine, reason);
    kept = mine;
  };

  const onMessage = (event: { data: unknown }): void => {
    if (isMessage(event.data) && event.data.writer !== writer) void enqueue(check);
  };
  channel?.addEventListener('message', onMessage);

  if (options.revision === undefined) {
    void enqueue(async () => {
      try {
        base = readRecord(await storage.load(AUTOSAVE_KEY))?.revision ?? 0;
      } catch {
        // unreadable storage: the first save reports it
      }
    });
  } else {
    void enqueue(check);
  }

  const schedule = () => {
    if (conflict) return; // nothing is written until the user decides
    setState('saving');
    cancelTimer();
    // mid-drag nothing is written (each step would be cloned into storage): the end of the
    // drag is a commit, and schedules the save
    if (store.inGesture) return;
    timer = setTimeout(() => {
      timer = null;
      void enqueue(() => save(false));
    }, delayMs);
  };
  const stopChanges = store.subscribe(schedule);
  const stopCommits = store.subscribeCommits(schedule);
  const unsubscribe = () => {
    stopChanges();
    stopCommits();
  };

  return {
    flush: () => {
      cancelTimer();
      return enqueue(async () => {
        await save(false);
        // the tab may be closing with the user's decision still open: keep its changes
        if (conflict) {
          await keepUnsaved(COPY_REASON_HIDDEN).catch((error) => {
            // said, but the conflict stays the state: it is still what the user must decide
            setState('error', error);
            setState('conflict');
          });
        }
      });
    },
    stop: () => {
      unsubscribe();
      cancelTimer();
      channel?.removeEventListener('message', onMessage);
      if (ownsChannel) channel?.close?.();
    },
    get state() {
      return state;
    },
    get conflict() {
      return conflict;
    },
    get unsaved() {
      return store.project !== saved;
    },
    get revision() {
      return base;
    },
    takeTheirs: () => {
      cancelTimer();
      return enqueue(async () => {
        const record = readRecord(await storage.load(AUTOSAVE_KEY));
        if (!record) throw new Error('Nothing is saved to open.');
        const parsed = validateProject(record.project);
        if (!parsed.ok) throw new Error(`The saved project could not be opened (${parsed.error}).`);
        await keepUnsaved(COPY_REASON_THIS_TAB);
        base = record.revision;
        saved = parsed.project;
        conflict = null;
        setState('saved');
        return parsed.project;
      });
    },
    keepMine: () => {
      cancelTimer();
      return enqueue(async () => {
        const record = readRecord(await storage.load(AUTOSAVE_KEY));
        if (record && record.revision !== base) {
          await keepCopy(storage, record.project, COPY_REASON_OTHER_TAB);
          // write over exactly the version just kept; a newer one is a new conflict
          base = record.revision;
        }
        conflict = null;
        const before = base;
        await save(true);
        return base !== before;
      });
    },
  };
}
