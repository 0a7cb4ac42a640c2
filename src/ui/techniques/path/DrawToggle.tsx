import { useEditor, useSession } from '../../kit/editorContext';
import { DRAW_TOOL } from './drawTool';

/** The Draw button (D): drag in the Top or Front view to draw the path by hand; the Smooth tab then shapes it. */
export function DrawToggle() {
  const { session } = useEditor();
  const on = useSession().tool === DRAW_TOOL;
  return (
    <button type="button" data-testid="draw-toggle" className={on ? 'active' : ''} aria-pressed={on}
      onClick={() => session.setTool(on ? 'none' : DRAW_TOOL)}
      title="Draw the path by hand: drag in the Top or Front view; it is smoothed and fitted with keys (D)">{on ? 'Drawing…' : 'Draw'}</button>
  );
}
