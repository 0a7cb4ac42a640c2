import { describe, expect, it, vi } from 'vitest';
import { AUTOSAVE_KEY, loadAutosaved, memoryStorage, moveKey, ProjectStore, sampleProject, startAutosave } from '../../src/document/index';

describe('document/autosave', () => {
  describe('startAutosave', () => {
    it('saves shortly after a change, and flush saves at once', async () => {
      vi.useFakeTimers();
      const storage = memoryStorage();
      const store = new ProjectStore(sampleProject());
      const states: string[] = [];
      const autosave = startAutosave(store, storage, { delayMs: 200, onState: (s) => states.push(s) });
      store.apply('Move', (p) => moveKey(p, 0, [1, 2, 3]));
      expect(storage.data.has(AUTOSAVE_KEY)).toBe(false);
      await vi.advanceTimersByTimeAsync(250);
      expect((storage.data.get(AUTOSAVE_KEY) as ReturnType<typeof sampleProject>).path.keys[0]!.position).toEqual([1, 2, 3]);
      store.apply('Move', (p) => moveKey(p, 0, [4, 5, 6]));
      await autosave.flush();
      expect((storage.data.get(AUTOSAVE_KEY) as ReturnType<typeof sampleProject>).path.keys[0]!.position).toEqual([4, 5, 6]);
      expect(states).toContain('saving');
      expect(states[states.length - 1]).toBe('saved');
      autosave.stop();
      vi.useRealTimers();
    });
  });

  describe('loadAutosaved', () => {
    it('brings back what was saved', async () => {
      const storage = memoryStorage();
      const project = moveKey(sampleProject(), 1, [7, 7, 7]);
      await storage.save(AUTOSAVE_KEY, project);
      expect(await loadAutosaved(storage)).toEqual({ ok: true, project });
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
