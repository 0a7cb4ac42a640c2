import { useEffect, type RefObject } from 'react';
import { goToTime, type EditorContextValue } from '../kit/editorContext';
import { keyHoveredField } from '../kit/KeyButton';
import type { TechniqueFamily } from '../kit/family';
import { keyBelongsToControl } from './keyboard';
import { togglePlay } from './usePlayback';

/**
 * The editor's keys: Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y) undo and redo, Delete removes the
 * selection (its family says how), Space plays, Home / End and the arrows move in time
 * (Shift: ten frames), Escape cancels a drag or clears the selection, I over a keyable field
 * keys it at the playhead; then each family's
 * own keys. `active` says whether the editor has the keyboard (embedded: after a click in it).
 */
export function useShortcuts(editor: EditorContextValue, families: readonly TechniqueFamily[], active: RefObject<boolean>): void {
  useEffect(() => {
    const { store, session } = editor;
    const onKey = (event: KeyboardEvent) => {
      // the focused control itself, also inside a shadow root (where event.target is the host)
      if (!active.current || keyBelongsToControl(event.composedPath()[0] ?? event.target, event.key)) return;
      const mod = event.ctrlKey || event.metaKey;
      const key = event.key.toLowerCase();
      const { durationSec, fps } = store.project;
      if (mod && key === 'z') {
        event.preventDefault();
        if (event.shiftKey) store.redo();
        else store.undo();
      } else if (mod && key === 'y') {
        event.preventDefault();
        store.redo();
      } else if (!mod && (event.key === 'Delete' || event.key === 'Backspace')) {
        event.preventDefault();
        const selection = session.selection;
        const family = selection && families.find((f) => f.id === selection.family);
        if (selection && family?.deleteSelection?.(editor, selection)) session.select(null);
      } else if (event.key === ' ') {
        event.preventDefault();
        togglePlay(store, session);
      } else if (event.key === 'Home') {
        // the playhead's, not the page's: an embedding page must not scroll too
        event.preventDefault();
        goToTime(store, session, 0);
      } else if (event.key === 'End') {
        event.preventDefault();
        goToTime(store, session, durationSec);
      } else if (event.key === 'ArrowRight' || event.key === 'ArrowLeft') {
        event.preventDefault();
        const step = (event.key === 'ArrowRight' ? 1 : -1) * (event.shiftKey ? 10 : 1);
        goToTime(store, session, (Math.round(session.playback.timeSec * fps) + step) / fps);
      } else if (event.key === 'Escape') {
        if (store.inGesture) store.cancelGesture();
        else session.select(null);
      } else if (!mod && !event.altKey && key === 'i' && keyHoveredField()) {
        event.preventDefault();
      } else if (!mod && !event.altKey) {
        for (const family of families) {
          const shortcut = family.shortcuts?.find((s) => s.key === key);
          if (shortcut) {
            shortcut.run(editor);
            return;
          }
        }
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [editor, families, active]);
}
