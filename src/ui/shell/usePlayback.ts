import { useEffect } from 'react';
import type { EditorSession, ProjectStore } from '../../document/index';

/** Play / pause; Play at the end of a motion that does not loop starts it again from the beginning. */
export function togglePlay(store: ProjectStore, session: EditorSession): void {
  const { playing, timeSec } = session.playback;
  if (!playing && timeSec >= store.project.durationSec) session.setPlayback({ timeSec: 0, playing: true });
  else session.setPlayback({ playing: !playing });
}

/** While the session plays, time advances with the wall clock; at the end it wraps (loop) or stops. */
export function usePlayback(store: ProjectStore, session: EditorSession, playing: boolean): void {
  useEffect(() => {
    if (!playing) return;
    let last = performance.now();
    let frame = requestAnimationFrame(function tick(now) {
      const dt = (now - last) / 1000;
      last = now;
      const duration = store.project.durationSec;
      const { timeSec, loop } = session.playback;
      const next = timeSec + dt;
      if (next < duration) session.setPlayback({ timeSec: next });
      else if (loop) session.setPlayback({ timeSec: next % duration });
      else session.setPlayback({ timeSec: duration, playing: false });
      frame = requestAnimationFrame(tick);
    });
    return () => cancelAnimationFrame(frame);
  }, [store, session, playing]);
}
