import { createRoot, type Root } from 'react-dom/client';
import { cameraDemos, replaceProject } from '../document/index';
import { mountEditor, type MountedEditor } from '../ui/shell/mountEditor';
import { Gallery } from './Gallery';
import { parseRoute } from './routes';
import './app.css';

/**
 * The editor app: `#/` is the gallery, `#/<workspace>` the editor on that workspace
 * (`?tab=` opens a panel, `?demo=` loads a demo as one undoable step). A hash change
 * swaps one for the other in the same page.
 */
const host = document.getElementById('root')!;
let gallery: Root | null = null;
let editor: { id: string; mounted: Promise<MountedEditor> } | null = null;

async function show(): Promise<void> {
  const route = parseRoute(location.hash);
  if (route.kind !== 'workspace') {
    if (editor) {
      const closing = editor;
      editor = null;
      (await closing.mounted).unmount();
    }
    gallery ??= createRoot(host);
    gallery.render(<Gallery />);
    return;
  }
  gallery?.unmount();
  gallery = null;
  if (editor?.id !== route.workspace.id) {
    if (editor) (await editor.mounted).unmount();
    editor = { id: route.workspace.id, mounted: mountEditor(host, { workspace: route.workspace }) };
  }
  const { store, session } = await editor.mounted;
  if (route.tab) session.setView({ 'shell.tab': route.tab });
  for (const name of route.show) session.setView({ [name]: true });
  const demo = route.demo ? cameraDemos().find((d) => d.id === route.demo) : undefined;
  if (demo) {
    store.apply(`Open ${demo.name}`, (p) => replaceProject(p, demo.project()));
    session.select(null);
    session.requestFrame();
    // the demo is loaded once: a reload keeps what the animator did with it
    history.replaceState(null, '', `#/${route.workspace.id}${route.tab ? `?tab=${route.tab}` : ''}`);
  } else if (route.show.length) {
    history.replaceState(null, '', `#/${route.workspace.id}${route.tab ? `?tab=${route.tab}` : ''}`);
  }
}

window.addEventListener('hashchange', () => void show());
void show();
