import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
// from the modules themselves, not the index, which re-exports files that are being moved
import {
  AUTOSAVE_KEY, deleteCopy, keepCopy, KEPT_COPIES_KEY, listCopies, loadAutosaved, loadCopy, MAX_KEPT_COPIES, memoryStorage,
  startAutosave, type AutosaveChannel, type AutosaveConflict, type AutosaveRecord, type ProjectStorage, type SaveState,
} from '../../src/document/autosave';
import { ProjectStore } from '../../src/document/history';
import { sampleProject } from '../../src/document/sample';
import type { Project } from '../../src/document/schema';

/** An in-memory BroadcastChannel: delivers to every other endpoint, later (as the real one does). */
function channelHub() {
  type Listener = (event: { data: unknown }) => void;
  const endpoints = new Set<{ listeners: Set<Listener> }>();
  return {
    open(): AutosaveChannel {
      const endpoint = { listeners: new Set<Listener>() };
      endpoints.add(endpoint);
      return {
        postMessage: (message) => {
          for (const other of endpoints) {
            if (other === endpoint) continue;
            const data = structuredClone(message);
            queueMicrotask(() => other.listeners.forEach((listener) => listener({ data })));
          }
        },
        addEventListener: (_type, listener) => void endpoint.listeners.add(listener),
        removeEventListener: (_type, listener) => void endpoint.listeners.delete(listener),
        close: () => void endpoints.delete(endpoint),
      };
    },
  };
}

/** Opens a "tab" as the editor shell does: load the autosave, start saving from its revision. */
async function openTab(storage: ProjectStorage, channel: AutosaveChannel | null) {
  const loaded = await loadAutosaved(storage);
  const store = new ProjectStore(loaded?.ok ? loaded.project : sampleProject());
  const conflicts: AutosaveConflict[] = [];
  const states: SaveState[] = [];
  const autosave = startAutosave(store, storage, {
    delayMs: 200, revision: loaded?.revision ?? 0, channel,
    onConflict: (c) => conflicts.push(c), onState: (s) => states.push(s),
  });
  await vi.advanceTimersByTimeAsync(0); // the start-up check
  return { store, autosave, conflicts, states };
}

/** Two tabs on one storage; A has changed the project (fps 30, standing for "add a key") and saved it. */
async function twoTabsAfterASave(storage: ProjectStorage, channel: AutosaveChannel | null) {
  const a = await openTab(storage, channel);
  const b = await openTab(storage, channel);
  a.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
  await vi.advanceTimersByTimeAsync(250);
  return { a, b };
}

const stored = (storage: ReturnType<typeof memoryStorage>) => storage.data.get(AUTOSAVE_KEY) as AutosaveRecord;
const savedProject = async (storage: ProjectStorage): Promise<Project> => {
  const loaded = await loadAutosaved(storage);
  if (!loaded?.ok) throw new Error('nothing loadable saved');
  return loaded.project;
};
/** The projects of every kept copy, newest first. */
const copies = async (storage: ProjectStorage): Promise<Project[]> =>
  Promise.all((await listCopies(storage)).map(async (c) => {
    const result = await loadCopy(storage, c.id);
    if (!result?.ok) throw new Error(`copy ${c.id} does not load`);
    return result.project;
  }));

describe('document/autosave', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  describe('startAutosave', () => {
    it('saves shortly after a change, and flush saves at once', async () => {
      const storage = memoryStorage();
      const store = new ProjectStore(sampleProject());
      const states: string[] = [];
      const autosave = startAutosave(store, storage, { delayMs: 200, revision: 0, channel: null, onState: (s) => states.push(s) });
      store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      expect(storage.data.has(AUTOSAVE_KEY)).toBe(false);
      await vi.advanceTimersByTimeAsync(250);
      expect(stored(storage)).toMatchObject({ revision: 1, project: { fps: 30 } });
      store.apply('Fps', (p) => ({ ...p, fps: 60 }));
      await autosave.flush();
      expect(stored(storage)).toMatchObject({ revision: 2, project: { fps: 60 } });
      expect(states).toContain('saving');
      expect(states[states.length - 1]).toBe('saved');
      autosave.stop();
    });

    it('a single tab never sees a conflict, through saves, flushes and reopening', async () => {
      const storage = memoryStorage();
      const hub = channelHub();
      for (let session = 0; session < 3; session++) {
        const tab = await openTab(storage, hub.open());
        for (let i = 0; i < 4; i++) {
          tab.store.apply('Fps', (p) => ({ ...p, fps: 10 + session * 10 + i }));
          await vi.advanceTimersByTimeAsync(i % 2 ? 250 : 50);
        }
        await tab.autosave.flush();
        await tab.autosave.flush();
        expect(tab.conflicts).toEqual([]);
        expect(tab.states).not.toContain('conflict');
        expect(tab.autosave.state).toBe('saved');
        expect((await savedProject(storage)).fps).toBe(13 + session * 10);
        tab.autosave.stop();
      }
      expect(stored(storage).revision).toBeGreaterThan(3);
    });

    it('without a revision given, takes the stored one (also for a storage without update)', async () => {
      const memory = memoryStorage();
      const storage: ProjectStorage = { load: memory.load, save: memory.save };
      await memory.save(AUTOSAVE_KEY, { revision: 7, writer: 'old', savedAt: 0, project: sampleProject() });
      const store = new ProjectStore(sampleProject());
      const conflicts: AutosaveConflict[] = [];
      const autosave = startAutosave(store, storage, { channel: null, onConflict: (c) => conflicts.push(c) });
      store.apply('Rename', (p) => ({ ...p, name: 'Renamed' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(conflicts).toEqual([]);
      expect(stored(memory)).toMatchObject({ revision: 8, project: { name: 'Renamed' } });
      autosave.stop();
    });
  });

  describe('two tabs on one storage (issue 16, defect 1)', () => {
    /** The defect's steps, without a channel: A saves a change, then B saves another. */
    async function defectSteps(storage = memoryStorage()) {
      const { a, b } = await twoTabsAfterASave(storage, null);
      expect(a.autosave.state).toBe('saved');
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      return { storage, a, b };
    }

    it('the second tab does not overwrite: it is told of the conflict at its next save', async () => {
      const { storage, a, b } = await defectSteps();
      expect(b.autosave.state).toBe('conflict');
      expect(b.states[b.states.length - 1]).toBe('conflict');
      expect(b.conflicts).toHaveLength(1);
      expect(b.conflicts[0]!.theirs).toMatchObject({ fps: 30, name: sampleProject().name });
      expect(b.autosave.unsaved).toBe(true);
      // reload A: its change is there, B's name is not
      expect(await savedProject(storage)).toMatchObject({ fps: 30, name: sampleProject().name });
      // B keeps editing: still nothing written until it decides
      b.store.apply('Rename', (p) => ({ ...p, name: 'B2' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(stored(storage).revision).toBe(1);
      expect(b.conflicts).toHaveLength(1);
      expect(a.conflicts).toEqual([]);
      a.autosave.stop();
      b.autosave.stop();
    });

    it('the flush on page hide does not overwrite either, and keeps the unsaved changes as a copy', async () => {
      const storage = memoryStorage();
      const { a, b } = await twoTabsAfterASave(storage, null);
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await b.autosave.flush(); // page hide before the debounce
      expect(b.autosave.state).toBe('conflict');
      expect(await savedProject(storage)).toMatchObject({ fps: 30, name: sampleProject().name });
      expect((await copies(storage)).map((p) => p.name)).toEqual(['B']);
      await b.autosave.flush(); // hidden again: not kept twice
      expect(await listCopies(storage)).toHaveLength(1);
      // opening theirs afterwards does not keep the same changes a second time
      await b.autosave.takeTheirs();
      expect(await listCopies(storage)).toHaveLength(1);
      a.autosave.stop();
      b.autosave.stop();
    });

    it('via the channel, the other tab learns at once, before it edits', async () => {
      const storage = memoryStorage();
      const hub = channelHub();
      const a = await openTab(storage, hub.open());
      const b = await openTab(storage, hub.open());
      a.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.conflicts).toHaveLength(1);
      expect(b.conflicts[0]).toMatchObject({ revision: 1, theirs: { fps: 30 } });
      expect(b.autosave.state).toBe('conflict');
      expect(b.autosave.unsaved).toBe(false);
      // B renames anyway: not written
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(await savedProject(storage)).toMatchObject({ fps: 30, name: sampleProject().name });
      // A saves again before B decides: B hears of the newer version
      a.store.apply('Fps', (p) => ({ ...p, fps: 48 }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.conflicts.map((c) => c.revision)).toEqual([1, 2]);
      expect(b.autosave.conflict?.theirs?.fps).toBe(48);
      expect(a.conflicts).toEqual([]);
      a.autosave.stop();
      b.autosave.stop();
    });

    it('takeTheirs: keeps this tab\'s version as a copy, gives back theirs, and goes on from their revision', async () => {
      const hub = channelHub();
      const storage = memoryStorage();
      const a = await openTab(storage, hub.open());
      const b = await openTab(storage, null); // no channel: told at its save
      a.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      await vi.advanceTimersByTimeAsync(250);
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.autosave.state).toBe('conflict');

      const theirs = await b.autosave.takeTheirs();
      expect(theirs).toMatchObject({ fps: 30, name: sampleProject().name });
      b.store.apply('Open the other tab\'s version', () => theirs);
      await vi.advanceTimersByTimeAsync(250);
      expect(b.autosave.state).toBe('saved');
      expect(b.autosave.unsaved).toBe(false);
      expect(stored(storage).revision).toBe(1); // loading theirs wrote nothing
      // both versions are findable: A's is the autosave, B's a kept copy
      expect(await savedProject(storage)).toMatchObject({ fps: 30, name: sampleProject().name });
      const [copy] = await listCopies(storage);
      expect(copy).toMatchObject({ name: 'B', reason: expect.any(String) });
      expect(await loadCopy(storage, copy!.id)).toMatchObject({ ok: true, project: { name: 'B', fps: sampleProject().fps } });
      // B goes on from revision 1: its next edit saves without a conflict
      b.store.apply('Fps', (p) => ({ ...p, fps: 12 }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.conflicts).toHaveLength(1);
      expect(stored(storage)).toMatchObject({ revision: 2, project: { fps: 12 } });
      a.autosave.stop();
      b.autosave.stop();
    });

    it('keepMine: keeps the other tab\'s version as a copy, then writes this tab\'s; the other tab is told', async () => {
      const hub = channelHub();
      const storage = memoryStorage();
      const a = await openTab(storage, hub.open());
      const b = await openTab(storage, hub.open());
      a.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      await vi.advanceTimersByTimeAsync(250);
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.autosave.state).toBe('conflict');

      expect(await b.autosave.keepMine()).toBe(true);
      expect(b.autosave.state).toBe('saved');
      expect(stored(storage)).toMatchObject({ revision: 2, project: { name: 'B', fps: sampleProject().fps } });
      // A's version is a kept copy
      expect((await copies(storage)).map((p) => [p.name, p.fps])).toEqual([[sampleProject().name, 30]]);
      // now A is the one told, at once
      await vi.advanceTimersByTimeAsync(0);
      expect(a.conflicts).toHaveLength(1);
      expect(a.conflicts[0]!.theirs).toMatchObject({ name: 'B' });
      a.autosave.stop();
      b.autosave.stop();
    });

    it('keepMine with no unsaved changes still keeps theirs and writes this tab\'s version', async () => {
      const hub = channelHub();
      const storage = memoryStorage();
      const a = await openTab(storage, hub.open());
      const b = await openTab(storage, hub.open());
      a.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.autosave.conflict).not.toBeNull();
      expect(await b.autosave.keepMine()).toBe(true);
      expect((await savedProject(storage)).fps).toBe(sampleProject().fps);
      expect((await copies(storage)).map((p) => p.fps)).toEqual([30]);
      a.autosave.stop();
      b.autosave.stop();
    });

    it('keepMine reports a new conflict instead of writing when yet another save came in between', async () => {
      const storage = memoryStorage();
      const { a, b } = await twoTabsAfterASave(storage, null);
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      // A's save lands while B is keeping the copy of revision 1
      const originalUpdate = storage.update!;
      let once = true;
      storage.update = async (key, change) => {
        if (key === KEPT_COPIES_KEY && once) {
          once = false;
          await originalUpdate(key, change);
          a.store.apply('Fps', (p) => ({ ...p, fps: 48 }));
          await a.autosave.flush();
          return;
        }
        return originalUpdate(key, change);
      };
      expect(await b.autosave.keepMine()).toBe(false);
      expect(b.autosave.state).toBe('conflict');
      expect(b.autosave.conflict).toMatchObject({ revision: 2, theirs: { fps: 48 } });
      expect(stored(storage).project).toMatchObject({ fps: 48, name: sampleProject().name });
      expect(await b.autosave.keepMine()).toBe(true);
      expect(stored(storage)).toMatchObject({ revision: 3, project: { name: 'B' } });
      expect((await copies(storage)).map((p) => p.fps)).toEqual([48, 30]);
      a.autosave.stop();
      b.autosave.stop();
    });

    it('another tab\'s version this editor cannot read is still kept by keepMine; takeTheirs refuses it', async () => {
      const storage = memoryStorage();
      const b = await openTab(storage, null);
      const unreadable = { ...sampleProject(), fps: -3 };
      await storage.save(AUTOSAVE_KEY, { revision: 5, writer: 'newer', savedAt: 1, project: unreadable });
      b.store.apply('Rename', (p) => ({ ...p, name: 'B' }));
      await vi.advanceTimersByTimeAsync(250);
      expect(b.autosave.conflict).toMatchObject({ theirs: null, revision: 5, error: expect.stringContaining('fps') });
      await expect(b.autosave.takeTheirs()).rejects.toThrow(/fps/);
      expect(b.autosave.state).toBe('conflict');
      expect(await b.autosave.keepMine()).toBe(true);
      expect(stored(storage)).toMatchObject({ revision: 6, project: { name: 'B' } });
      const [copy] = await listCopies(storage);
      expect(await loadCopy(storage, copy!.id)).toMatchObject({ ok: false, field: 'fps' });
      expect((storage.data.get(KEPT_COPIES_KEY) as { project: unknown }[])[0]!.project).toEqual(unreadable);
      b.autosave.stop();
    });
  });

  describe('kept copies', () => {
    it('lists newest first, keeps at most MAX_KEPT_COPIES, loads, deletes', async () => {
      const storage = memoryStorage();
      for (let i = 0; i < MAX_KEPT_COPIES + 5; i++) {
        await keepCopy(storage, { ...sampleProject(), name: `v${i}` }, 'test');
        vi.advanceTimersByTime(1000);
      }
      const list = await listCopies(storage);
      expect(list).toHaveLength(MAX_KEPT_COPIES);
      expect(list[0]).toMatchObject({ name: `v${MAX_KEPT_COPIES + 4}`, reason: 'test' });
      expect(list[list.length - 1]!.name).toBe('v5');
      expect(list.map((c) => c.savedAt)).toEqual([...list.map((c) => c.savedAt)].sort((x, y) => y - x));
      expect(await loadCopy(storage, list[3]!.id)).toMatchObject({ ok: true, project: { name: list[3]!.name } });
      expect(await deleteCopy(storage, list[3]!.id)).toBe(true);
      expect(await deleteCopy(storage, list[3]!.id)).toBe(false);
      expect(await loadCopy(storage, list[3]!.id)).toBeNull();
      expect(await listCopies(storage)).toHaveLength(MAX_KEPT_COPIES - 1);
    });
  });

  describe('loadAutosaved', () => {
    it('brings back what was saved, with its revision', async () => {
      const storage = memoryStorage();
      const project = { ...sampleProject(), fps: 30 };
      await storage.save(AUTOSAVE_KEY, { revision: 4, writer: 'x', savedAt: 0, project });
      expect(await loadAutosaved(storage)).toEqual({ ok: true, project, revision: 4 });
    });

    it('still loads a bare project saved by earlier versions, as revision 0, and saves over it', async () => {
      const storage = memoryStorage();
      const project = { ...sampleProject(), name: 'Old' };
      await storage.save(AUTOSAVE_KEY, project);
      expect(await loadAutosaved(storage)).toEqual({ ok: true, project, revision: 0 });
      const tab = await openTab(storage, null);
      expect(tab.store.project.name).toBe('Old');
      tab.store.apply('Fps', (p) => ({ ...p, fps: 30 }));
      await vi.advanceTimersByTimeAsync(250);
      expect(tab.conflicts).toEqual([]);
      expect(stored(storage)).toMatchObject({ revision: 1, project: { name: 'Old', fps: 30 } });
      tab.autosave.stop();
    });

    it('keeps a saved project that fails the schema aside instead of losing it', async () => {
      const storage = memoryStorage();
      const broken = { ...sampleProject(), fps: -3 };
      await storage.save(AUTOSAVE_KEY, broken);
      const result = await loadAutosaved(storage);
      expect(result).toMatchObject({ ok: false, field: 'fps' });
      expect(storage.data.get('rejected-project')).toEqual(broken);
    });

    it('returns null when nothing was saved', async () => {
      expect(await loadAutosaved(memoryStorage())).toBeNull();
    });
  });
});

describe('document/autosave (drags)', () => {
  describe('startAutosave', () => {
    it('writes nothing during a drag, and the whole drag once it ends', async () => {
      const { vi } = await import('vitest');
      const { ProjectStore } = await import('../../src/document/history');
      const { sampleProject } = await import('../../src/document/sample');
      const { memoryStorage, startAutosave, AUTOSAVE_KEY } = await import('../../src/document/autosave');
      vi.useFakeTimers();
      const storage = memoryStorage();
      let writes = 0;
      const counted = { ...storage, save: async (key: string, value: unknown) => { writes++; await storage.save(key, value); }, update: undefined };
      const store = new ProjectStore(sampleProject());
      const autosave = startAutosave(store, counted, { delayMs: 50, channel: null, revision: 0 });
      store.beginGesture('Drag');
      for (let i = 1; i <= 10; i++) {
        store.updateGesture((p) => ({ ...p, fps: 24 + i }));
        await vi.advanceTimersByTimeAsync(100);
      }
      expect(writes).toBe(0);
      store.endGesture();
      await vi.advanceTimersByTimeAsync(100);
      expect(writes).toBe(1);
      expect((storage.data.get(AUTOSAVE_KEY) as { project: { fps: number } }).project.fps).toBe(34);
      autosave.stop();
      vi.useRealTimers();
    });
  });
});
