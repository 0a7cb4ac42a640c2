import { describe, expect, it } from 'vitest';
import { EditorSession } from '../../src/document/index';

describe('document/session', () => {
  describe('EditorSession', () => {
    it('holds selection, playback, tool and view, telling listeners of each change and of nothing else', () => {
      const views: unknown[] = [];
      const session = new EditorSession({}, (view) => views.push(view));
      let heard = 0;
      session.subscribe(() => heard++);
      session.select({ family: 'path', recordId: 'path', keyId: 'k2' });
      session.select({ family: 'path', recordId: 'path', keyId: 'k2' });
      expect(heard).toBe(1);
      expect(session.isSelected('path')).toBe(true);
      expect(session.isSelected('speed')).toBe(false);
      session.setPlayback({ timeSec: 1.5 });
      session.setPlayback({ timeSec: 1.5 });
      session.setTool('move');
      session.setTool('move');
      session.setView({ tickCount: 30 });
      expect(heard).toBe(4);
      expect(session.playback).toEqual({ timeSec: 1.5, playing: false, loop: true });
      expect(session.tool).toBe('move');
      expect(views).toEqual([{ tickCount: 30 }]);
      const snapshot = session.getSnapshot();
      session.select(null);
      expect(session.getSnapshot()).not.toBe(snapshot);
      expect(snapshot.selection).toEqual({ family: 'path', recordId: 'path', keyId: 'k2' });
    });
  });
});
