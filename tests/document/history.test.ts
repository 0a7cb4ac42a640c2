import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { applyChanges, diff, insertKey, moveKey, ProjectStore, removeKey, sampleProject, setPreset, type Project } from '../../src/document/index';

describe('document/history', () => {
  describe('diff', () => {
    it('records only the places an edit changed', () => {
      const before = sampleProject();
      // key 3 sits at [-0.5, 1, -2.5]; moving it to [1, 1, 3] changes x and z, not y
      const after = moveKey(before, 2, [1, 1, 3]);
      expect(diff(before, after)).toEqual([
        { path: ['path', 'keys', 2, 'position', 0], before: -0.5, after: 1 },
        { path: ['path', 'keys', 2, 'position', 2], before: -2.5, after: 3 },
      ]);
    });

    it('records an array that changes length whole', () => {
      const before = sampleProject();
      const after = removeKey(before, 0);
      const changes = diff(before, after);
      expect(changes).toHaveLength(1);
      expect(changes[0]!.path).toEqual(['path', 'keys']);
    });

    it('turns before into after and back (seeded random edit sequences)', () => {
      const edit = fc.oneof(
        fc.record({ op: fc.constant('move' as const), index: fc.nat(5), p: fc.tuple(fc.double({ min: -9, max: 9, noNaN: true }), fc.double({ min: -9, max: 9, noNaN: true }), fc.double({ min: -9, max: 9, noNaN: true })) }),
        fc.record({ op: fc.constant('insert' as const), index: fc.nat(6) }),
        fc.record({ op: fc.constant('remove' as const), index: fc.nat(5) }),
        fc.record({ op: fc.constant('preset' as const), k1: fc.double({ min: 0, max: 1, noNaN: true }) }),
      );
      fc.assert(fc.property(fc.array(edit, { minLength: 1, maxLength: 8 }), (edits) => {
        let project: Project = sampleProject();
        const start = project;
        for (const e of edits) {
          if (e.op === 'move') project = project.path.keys[e.index] ? moveKey(project, e.index, e.p) : project;
          else if (e.op === 'insert') project = insertKey(project, e.index, [e.index, 0, 0]);
          else if (e.op === 'remove') project = removeKey(project, e.index);
          else project = setPreset(project, { k1: e.k1 });
        }
        const changes = diff(start, project);
        expect(applyChanges(start, changes, 'after')).toEqual(project);
        expect(applyChanges(project, changes, 'before')).toEqual(start);
      }), { seed: 42, numRuns: 150 });
    });
  });

  describe('ProjectStore', () => {
    it('undoes and redoes each edit as one step', () => {
      const store = new ProjectStore(sampleProject());
      const original = store.project;
      store.apply('Move key 1', (p) => moveKey(p, 0, [0, 0, 0]));
      store.apply('Add key', (p) => insertKey(p, 6, [9, 9, 9]));
      expect(store.undoLabel).toBe('Add key');
      store.undo();
      expect(store.project.path.keys).toHaveLength(6);
      store.undo();
      expect(store.project).toEqual(original);
      expect(store.canUndo).toBe(false);
      store.redo();
      store.redo();
      expect(store.project.path.keys[6]!.position).toEqual([9, 9, 9]);
      expect(store.project.path.keys[0]!.position).toEqual([0, 0, 0]);
    });

    it('makes one drag one undo step however many updates it had', () => {
      const store = new ProjectStore(sampleProject());
      const original = store.project;
      store.beginGesture('Move key 2');
      for (let i = 1; i <= 30; i++) store.updateGesture((p) => moveKey(p, 1, [i, i, i]));
      store.endGesture();
      expect(store.project.path.keys[1]!.position).toEqual([30, 30, 30]);
      store.undo();
      expect(store.project).toEqual(original);
      expect(store.canUndo).toBe(false);
    });

    it('records nothing for an edit that changes nothing, and keeps redo', () => {
      const store = new ProjectStore(sampleProject());
      store.apply('Move', (p) => moveKey(p, 0, [1, 1, 1]));
      store.undo();
      store.apply('Nothing', (p) => p);
      expect(store.canRedo).toBe(true);
    });

    it('drops the redo branch when a new edit follows an undo', () => {
      const store = new ProjectStore(sampleProject());
      store.apply('A', (p) => moveKey(p, 0, [1, 1, 1]));
      store.undo();
      store.apply('B', (p) => moveKey(p, 0, [2, 2, 2]));
      expect(store.canRedo).toBe(false);
    });

    it('tells listeners about every change', () => {
      const store = new ProjectStore(sampleProject());
      let heard = 0;
      const stop = store.subscribe(() => heard++);
      store.apply('A', (p) => moveKey(p, 0, [1, 1, 1]));
      store.undo();
      store.redo();
      stop();
      store.undo();
      expect(heard).toBe(3);
    });
  });
});
