/** Where the open project lives between sessions. */
export interface ProjectStorage {
  load(key: string): Promise<unknown>;
  save(key: string, value: unknown): Promise<void>;
  /**
   * Optional: reads the value under `key` and writes what `change` returns, as one step that
   * no other writer (another tab) can come between. `change` runs synchronously (inside the
   * IndexedDB transaction) and returns `undefined` to leave the value as it is. Autosave's
   * revision check relies on it; a storage without it gets load-then-save, which leaves a
   * small window in which two tabs can both pass the check.
   */
  update?(key: string, change: (current: unknown) => unknown): Promise<void>;
}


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
    // the read and the conditional put share one readwrite transaction: IndexedDB runs
    // readwrite transactions on the same store one after another, also across tabs
    update: (key, change) => open().then((db) => new Promise<void>((resolve, reject) => {
      const transaction = db.transaction('projects', 'readwrite');
      const store = transaction.objectStore('projects');
      let failure: unknown = null;
      const read = store.get(key);
      read.onsuccess = () => {
        try {
          const next = change(read.result);
          if (next !== undefined) store.put(next, key);
        } catch (error) {
          failure = error;
          transaction.abort();
        }
      };
      transaction.oncomplete = () => resolve();
      transaction.onerror = () => reject(failure ?? transaction.error);
      transaction.onabort = () => reject(failure ?? transaction.error);
    })),
  };
}

/** An in-memory storage, for tests and for hosts that keep projects themselves. */
export function memoryStorage(): ProjectStorage & { readonly data: Map<string, unknown> } {
  const data = new Map<string, unknown>();
  return {
    data,
    load: async (key) => structuredClone(data.get(key)),
    save: async (key, value) => void data.set(key, structuredClone(value)),
    // synchronous between the read and the write, so atomic like the IndexedDB one
    update: async (key, change) => {
      const next = change(structuredClone(data.get(key)));
      if (next !== undefined) data.set(key, structuredClone(next));
    },
  };
}

/** `storage.update` when it has one, else load then save (not atomic). */
export async function updateIn(storage: ProjectStorage, key: string, change: (current: unknown) => unknown): Promise<void> {
  if (storage.update) return storage.update(key, change);
  const next = change(await storage.load(key));
  if (next !== undefined) await storage.save(key, next);
}

/** Whether `value` is a plain JSON object (not null, not an array). */
export function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** An id unlikely to repeat across tabs and sessions: the time and a random part. */
export function randomId(): string {
  return `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`;
}

/**
 * `storage` with every key under `scope` (`deform:open-project`): each workspace keeps its
 * own open project and kept copies, so opening the deform workspace does not open the
 * flight the path workspace was editing. A null scope is the storage as it is (the path
 * workspace's keys, as earlier versions wrote them).
 */
export function scopedStorage(storage: ProjectStorage, scope: string | null): ProjectStorage {
  if (scope === null) return storage;
  const key = (name: string) => `${scope}:${name}`;
  return {
    load: (name) => storage.load(key(name)),
    save: (name, value) => storage.save(key(name), value),
    ...(storage.update ? { update: (name: string, change: (current: unknown) => unknown) => storage.update!(key(name), change) } : {}),
  };
}
