import type { ProjectStore } from './history';
import { validateProject, type ParseResult } from './io';
import type { Project } from './schema';

/** Where the open project lives between sessions. */
export interface ProjectStorage {
  load(key: string): Promise<unknown>;
  save(key: string, value: unknown): Promise<void>;
}

export const AUTOSAVE_KEY = 'open-project';
const REJECTED_KEY = 'rejected-project';

/** A key-value store on IndexedDB (one object store, structured-clone values). */
export function indexedDbStorage(databaseName = 'inbetween'): ProjectStorage {
  let opening: Promise<IDBDatabase> | null = null;
  const open = (): Promise<IDBDatabase> => {
    opening ??= new Promise((resolve, reject) => {
      const request = indexedDB.open(databaseName, 1);
      request.onupgradeneeded = () => request.result.createObjectStore('projects');
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error);
    });
    return opening;
  };
  const run = <T>(mode: IDBTransactionMode, action: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> =>
    open().then((db) => new Promise<T>((resolve, reject) => {
      const transaction = db.transaction('projects', mode);
      const request = action(transaction.objectStore('projects'));
      transaction.oncomplete = () => resolve(request.result);
      transaction.onerror = () => reject(transaction.error);
      transaction.onabort = () => reject(transaction.error);
    }));
  return {
    load: (key) => run('readonly', (store) => store.get(key)),
    save: (key, value) => run('readwrite', (store) => store.put(value, key)).then(() => undefined),
  };
}

/** An in-memory storage, for tests and for hosts that keep projects themselves. */
export function memoryStorage(): ProjectStorage & { readonly data: Map<string, unknown> } {
  const data = new Map<string, unknown>();
  return {
    data,
    load: async (key) => structuredClone(data.get(key)),
    save: async (key, value) => void data.set(key, structuredClone(value)),
  };
}

/**
 * Loads the autosaved project. A saved project that no longer passes the schema is kept
 * aside under another key (not overwritten by the next save) and reported.
 */
export async function loadAutosaved(storage: ProjectStorage): Promise<ParseResult | null> {
  const raw = await storage.load(AUTOSAVE_KEY);
  if (raw === undefined || raw === null) return null;
  const result = validateProject(raw);
  if (!result.ok) await storage.save(REJECTED_KEY, raw);
  return result;
}

export type SaveState = 'saved' | 'saving' | 'error';

/**
 * Saves the store's project shortly after every change (debounced), and at once when
 * flush() is called (on page hide). Reports its state for the editor's status line.
 */
export function startAutosave(
  store: ProjectStore, storage: ProjectStorage,
  options: { delayMs?: number; onState?: (state: SaveState, error?: unknown) => void } = {},
): { flush(): Promise<void>; stop(): void } {
  const delayMs = options.delayMs ?? 200;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let saved: Project = store.project;
  const save = async (): Promise<void> => {
    timer = null;
    const project = store.project;
    if (project === saved) return;
    try {
      await storage.save(AUTOSAVE_KEY, project);
      saved = project;
      options.onState?.(store.project === saved ? 'saved' : 'saving');
    } catch (error) {
      options.onState?.('error', error);
    }
  };
  const unsubscribe = store.subscribe(() => {
    options.onState?.('saving');
    if (timer) clearTimeout(timer);
    timer = setTimeout(save, delayMs);
  });
  return {
    flush: () => {
      if (timer) clearTimeout(timer);
      return save();
    },
    stop: () => {
      unsubscribe();
      if (timer) clearTimeout(timer);
    },
  };
}
