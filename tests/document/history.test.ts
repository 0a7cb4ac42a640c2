import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { applyChanges, diff, insertPathKey, movePathKey, ProjectStore, removePathKey, sampleProject, setPreset, type Project } from '../../src/document/index';
import { keyIdAt, O, P, pathOf } from './helpers';

const move = (p: Project, index: number, to: [number, number, number]) => movePathKey(p, P, keyIdAt(p, index), to);

describe('document/history', () => {
  describe('diff', () => {
    it('records only the places an edit changed', () => {
      const before = sampleProject();
      // key 3 sits at [-0.5, 1, -2.5]; moving it to [1, 1, 3] changes x and z, not y
      const after = move(before, 2, [1, 1, 3]);
      expect(diff(before, after)).toEqual([
        { path: ['paths', P, 'keys', 2, 'position', 0], before: -0.5, after: 1 },
        { path: ['paths', P, 'keys', 2, 'position', 2], before: -2.5, after: 3 },
      ]);
    });

    it('records an array that changes length whole', () => {
      const before = sampleProject();
      const changes = diff(before, removePathKey(before, P, 'k1'));
      expect(changes).toHaveLength(1);
      expect(changes[0]!.path).toEqual(['paths', P, 'keys']);
    });

    it('turns before into after and back (seeded random edit sequences)', () => {
      const coordinate = fc.double({ min: -9, max: 9, noNaN: true });
      const edit = fc.oneof(
        fc.record({ op: fc.constant('move' as const), index: fc.nat(5), p: fc.tuple(coordinate, coordinate, coordinate) }),
        fc.record({ op: fc.constant('insert' as const), index: fc.nat(6) }),
        fc.record({ op: fc.constant('remove' as const), index: fc.nat(5) }),
        fc.record({ op: fc.constant('preset' as const), k1: fc.double({ min: 0, max: 1, noNaN: true }) }),
      );
      fc.assert(fc.property(fc.array(edit, { minLength: 1, maxLength: 8 }), (edits) => {
        let project: Project = sampleProject();
        const start = project;
        for (const e of edits) {
          const key = pathOf(project).keys[e.op === 'move' || e.op === 'remove' ? e.index : 0];
          if (e.op === 'move') project = key ? movePathKey(project, P, key.id, e.p) : project;
          else if (e.op === 'insert') project = insertPathKey(project, P, e.index, [e.index, 0, 0]).project;
          else if (e.op === 'remove') project = key ? removePathKey(project, P, key.id) : project;
          else project = setPreset(project, O, { k1: e.k1 });
        }
        const changes = diff(start, project);
        expect(applyChanges(start, changes, 'after')).toEqual(project);
        expect(applyChanges(project, changes, 'before')).toEqual(start);
      }), { seed: 42, numRuns: 150 });
    });
  });

  describe('ProjectStore', () => {
    it('edit: a step of an open gesture, else an undo step of its own', () => {
      const store = new ProjectStore(sampleProject());
      const original = store.project;
      store.edit('Typed x', (p) => move(p, 0, [1, 0, 0]));
      expect(store.undoLabel).toBe('Typed x');
      store.beginGesture('Scrub x');
      store.edit('ignored inside the gesture', (p) => move(p, 0, [2, 0, 0]));
      store.edit('ignored inside the gesture', (p) => move(p, 0, [3, 0, 0]));
      store.endGesture();
      // the two scrub steps are one undo step, named by the gesture
      expect(store.undoLabel).toBe('Scrub x');
      expect(pathOf(store.project).keys[0]!.position).toEqual([3, 0, 0]);
      store.undo();
      expect(pathOf(store.project).keys[0]!.position).toEqual([1, 0, 0]);
      store.undo();
      expect(store.project).toEqual(original);
    });

    it('subscribeGestureEnds: hears each gesture end, cancel and one that changed nothing, and nothing else', () => {
      const store = new ProjectStore(sampleProject());
      const heard: string[] = [];
      const stop = store.subscribeGestureEnds(() => heard.push(`${store.inGesture ? 'in' : 'out'} ${store.canUndo ? store.undoLabel : '-'}`));
      store.apply('Typed x', (p) => move(p, 0, [1, 0, 0]));
      store.beginGesture('Drag');
      store.updateGesture((p) => move(p, 0, [2, 0, 0]));
      expect(heard).toEqual([]);
      store.endGesture();
      store.beginGesture('Drag back');
      store.updateGesture((p) => move(p, 0, [5, 0, 0]));
      store.updateGesture((p) => move(p, 0, [2, 0, 0]));
      store.endGesture();
      store.beginGesture('Cancelled');
      store.updateGesture((p) => move(p, 0, [7, 0, 0]));
      store.cancelGesture();
      // an edit in the middle of a gesture ends it first
      store.beginGesture('Interrupted');
      store.apply('Typed y', (p) => move(p, 0, [2, 4, 0]));
      expect(heard).toEqual(['out Drag', 'out Drag', 'out Drag', 'out Drag']);
      stop();
      store.beginGesture('Unheard');
      store.endGesture();
      expect(heard).toHaveLength(4);
    });

    it('undoes and redoes each edit as one step', () => {
      const store = new ProjectStore(sampleProject());
      const original = store.project;
      store.apply('Move key 1', (p) => move(p, 0, [0, 0, 0]));
      store.apply('Add key', (p) => insertPathKey(p, P, 6, [9, 9, 9]).project);
      expect(store.undoLabel).toBe('Add key');
      store.undo();
      expect(pathOf(store.project).keys).toHaveLength(6);
      store.undo();
      expect(store.project).toEqual(original);
      expect(store.canUndo).toBe(false);
      store.redo();
      store.redo();
      expect(pathOf(store.project).keys[6]!.position).toEqual([9, 9, 9]);
      expect(pathOf(store.project).keys[0]!.position).toEqual([0, 0, 0]);
    });

    it('makes one drag one undo step however many updates it had', () => {
      const store = new ProjectStore(sampleProject());
      const original = store.project;
      store.beginGesture('Move key 2');
      for (let i = 1; i <= 30; i++) store.updateGesture((p) => movePathKey(p, P, 'k2', [i, i, i]));
      store.endGesture();
      expect(pathOf(store.project).keys[1]!.position).toEqual([30, 30, 30]);
      store.undo();
      expect(store.project).toEqual(original);
      expect(store.canUndo).toBe(false);
    });

    it('cancels a gesture: the project is put back exactly and no undo step is left', () => {
      const store = new ProjectStore(sampleProject());
      store.apply('Before', (p) => move(p, 0, [1, 1, 1]));
      const before = store.project;
      const version = store.historyVersion;
      let heard = 0;
      store.subscribe(() => heard++);
      store.beginGesture('Move key 2');
      for (let i = 1; i <= 5; i++) store.updateGesture((p) => movePathKey(p, P, 'k2', [i, i, i]));
      expect(store.gestureLabel).toBe('Move key 2');
      store.cancelGesture();
      expect(store.project).toBe(before);
      expect(store.inGesture).toBe(false);
      expect(store.historyVersion).toBe(version);
      expect(store.undoLabel).toBe('Before');
      // five updates and the one putting it back
      expect(heard).toBe(6);
      store.cancelGesture();
      expect(heard).toBe(6);
    });

    it('records nothing for an edit that changes nothing, and keeps redo', () => {
      const store = new ProjectStore(sampleProject());
      store.apply('Move', (p) => move(p, 0, [1, 1, 1]));
      store.undo();
      store.apply('Nothing', (p) => p);
      expect(store.canRedo).toBe(true);
    });

    it('drops the redo branch when a new edit follows an undo', () => {
      const store = new ProjectStore(sampleProject());
      store.apply('A', (p) => move(p, 0, [1, 1, 1]));
      store.undo();
      store.apply('B', (p) => move(p, 0, [2, 2, 2]));
      expect(store.canRedo).toBe(false);
    });

    it('tells listeners about every change', () => {
      const store = new ProjectStore(sampleProject());
      let heard = 0;
      const stop = store.subscribe(() => heard++);
      store.apply('A', (p) => move(p, 0, [1, 1, 1]));
      store.undo();
      store.redo();
      stop();
      store.undo();
      expect(heard).toBe(3);
    });
  });
});
