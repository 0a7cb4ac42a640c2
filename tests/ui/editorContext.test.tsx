// @vitest-environment jsdom
import { act, cleanup, render } from '@testing-library/react';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { EditorSession, movePathKey, ProjectStore, sampleProject, type Project } from '../../src/document/index';
import { EditorContext, SETTLE_MS, useFocus, useSettledValue, type EditorContextValue } from '../../src/ui/kit/editorContext';
import { keyIdAt, P } from '../document/helpers';

// React's act() outside a test framework it knows
(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

/** Key 1's x as the path evaluated at the playhead has it. */
const firstKeyX = (evaluated: { project: Project }) => evaluated.project.paths[P]!.keys[0]!.position[0];
/** A step of a drag of key 1 along x (its y and z kept). */
const moveFirstKey = (store: ProjectStore, x: number) => store.updateGesture((p) => {
  const [, y, z] = p.paths[P]!.keys[0]!.position;
  return movePathKey(p, P, keyIdAt(p, 0), [x, y, z]);
});

function mount(store: ProjectStore, Component: () => null) {
  const session = new EditorSession();
  const value = { store, session } as unknown as EditorContextValue;
  return render(<EditorContext.Provider value={value}><Component /></EditorContext.Provider>);
}

describe('ui/kit/editorContext', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => {
    cleanup();
    vi.useRealTimers();
  });

  describe('useSettledValue', () => {
    function watch(store: ProjectStore, idle?: boolean, live?: boolean) {
      const seen: number[] = [];
      mount(store, () => {
        seen.push(useSettledValue(firstKeyX, { idle, live }));
        return null;
      });
      return seen;
    }

    it('follows every change outside a gesture', () => {
      const store = new ProjectStore(sampleProject());
      const seen = watch(store);
      const start = seen[0]!;
      act(() => store.apply('move', (p) => movePathKey(p, P, keyIdAt(p, 0), [start + 1, 1, 0])));
      act(() => store.apply('move', (p) => movePathKey(p, P, keyIdAt(p, 0), [start + 2, 1, 0])));
      expect(seen).toEqual([start, start + 1, start + 2]);
    });

    it('keeps its value through a drag\'s steps, is read again once the drag rests, and at its end', () => {
      const store = new ProjectStore(sampleProject());
      const seen = watch(store);
      const start = seen[0]!;
      act(() => store.beginGesture('drag'));
      for (let i = 1; i <= 5; i++) {
        act(() => moveFirstKey(store, start + i));
        act(() => vi.advanceTimersByTime(SETTLE_MS / 5));
      }
      // five steps, each sooner than SETTLE_MS after the last: nothing drawn again
      expect(seen).toEqual([start]);
      act(() => vi.advanceTimersByTime(SETTLE_MS));
      expect(seen).toEqual([start, start + 5]);
      act(() => moveFirstKey(store, start + 6));
      act(() => store.endGesture());
      expect(seen).toEqual([start, start + 5, start + 6]);
      // nothing is left to fire after the end
      act(() => vi.advanceTimersByTime(10 * SETTLE_MS));
      expect(seen).toEqual([start, start + 5, start + 6]);
    });

    it('with idle false waits for the end of the drag, however long it rests', () => {
      const store = new ProjectStore(sampleProject());
      const seen = watch(store, false);
      const start = seen[0]!;
      act(() => store.beginGesture('drag'));
      act(() => moveFirstKey(store, start + 1));
      act(() => vi.advanceTimersByTime(10 * SETTLE_MS));
      expect(seen).toEqual([start]);
      act(() => store.endGesture());
      expect(seen).toEqual([start, start + 1]);
    });

    it('with live follows each step of a gesture (a field scrubbed in the panel itself)', () => {
      const store = new ProjectStore(sampleProject());
      const seen = watch(store, true, true);
      const start = seen[0]!;
      act(() => store.beginGesture('scrub'));
      act(() => moveFirstKey(store, start + 1));
      act(() => moveFirstKey(store, start + 2));
      expect(seen).toEqual([start, start + 1, start + 2]);
    });

    it('comes back to the start of a cancelled drag, and to it after a drag that ends where it began', () => {
      const store = new ProjectStore(sampleProject());
      const seen = watch(store);
      const start = seen[0]!;
      act(() => store.beginGesture('drag'));
      act(() => moveFirstKey(store, start + 3));
      act(() => vi.advanceTimersByTime(2 * SETTLE_MS));
      act(() => store.cancelGesture());
      expect(seen).toEqual([start, start + 3, start]);
      // a drag back to where it began records no undo step and changes nothing, but the readout shown mid-drag is put right
      act(() => store.beginGesture('drag'));
      act(() => moveFirstKey(store, start + 4));
      act(() => vi.advanceTimersByTime(2 * SETTLE_MS));
      act(() => moveFirstKey(store, start));
      act(() => store.endGesture());
      expect(store.canUndo).toBe(false);
      expect(seen).toEqual([start, start + 3, start, start + 4, start]);
    });
  });

  describe('useFocus', () => {
    it('is not drawn again by an edit that leaves the focused records the same ones', () => {
      const store = new ProjectStore(sampleProject());
      let renders = 0;
      mount(store, () => {
        useFocus();
        renders++;
        return null;
      });
      act(() => store.apply('move', (p) => movePathKey(p, P, keyIdAt(p, 0), [3, 1, 0])));
      expect(renders).toBe(1);
    });
  });
});
