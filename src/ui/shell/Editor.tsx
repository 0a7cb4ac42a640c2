import { memo, useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import {
  COPY_REASON_HIDDEN, COPY_REASON_OTHER_TAB, COPY_REASON_THIS_TAB, emptyProject, parseProject, replaceProject, serializeProject, setName,
  type AutosaveConflict, type EditorSession, type EvaluatedProject, type KeptCopy, type Project, type ProjectStore, type SaveState, type TrackTarget,
} from '../../document/index';
import { EditorContext, useEditor, useProjectValue, type EditorContextValue, type Notice } from '../kit/editorContext';
import { download, fileBase } from '../kit/download';
import type { PanelEntry, TechniqueFamily } from '../kit/family';
import { PanelBoundary } from './PanelBoundary';
import { PreviewPanel } from './PreviewPanel';
import { useShortcuts } from './shortcuts';
import { usePlayback } from './usePlayback';
import type { Workspace } from './workspace';

/** What the shell shows of the autosave, and the two ways out of a conflict with another tab. */
export interface AutosaveStatus {
  readonly state: SaveState;
  readonly conflict: AutosaveConflict | null;
  readonly copies: readonly KeptCopy[];
  takeTheirs(): void;
  keepMine(): void;
  openCopy(id: string): void;
}

export interface EditorProps {
  store: ProjectStore;
  session: EditorSession;
  workspace: Workspace;
  families: readonly TechniqueFamily[];
  /** The autosave's state, for the status line; undefined: the host keeps the project. */
  autosave?: AutosaveStatus;
  /** A message to show once (e.g. why an autosaved project could not be opened). */
  initialNotice?: string | null;
  /** 'page': shortcuts work anywhere (the editor is the page); 'focus': only once the editor was clicked (embedded). */
  keyboard?: 'page' | 'focus';
}

/** File kinds people open by mistake, by their first bytes (their magic numbers). */
const SIGNATURES: { bytes: number[]; what: string }[] = [
  { bytes: [0x89, 0x50, 0x4e, 0x47], what: 'a PNG image' },
  { bytes: [0xff, 0xd8, 0xff], what: 'a JPEG image' },
  { bytes: [0x47, 0x49, 0x46, 0x38], what: 'a GIF image' },
  { bytes: [0x25, 0x50, 0x44, 0x46], what: 'a PDF document' },
  { bytes: [0x50, 0x4b, 0x03, 0x04], what: 'a zip archive' },
  { bytes: [0x67, 0x6c, 0x54, 0x46], what: 'a binary glTF (.glb) model' },
];

/** What a file that is not a project is, in words, without its raw bytes; null for text. */
export function describeUnreadable(name: string, head: Uint8Array): string | null {
  const known = SIGNATURES.find((s) => s.bytes.every((b, i) => head[i] === b));
  if (known) return `${name} is ${known.what}, not an inbetween project (a .inbetween.json file).`;
  // control bytes other than tabs and line breaks: binary, whatever its name says
  if (head.some((b) => b < 0x09 || (b > 0x0d && b < 0x20))) return `${name} is a binary file, not an inbetween project (a .inbetween.json file).`;
  return null;
}

/**
 * The editor's frame: top bar (name, undo, files, save state), the workspace's main panels
 * beside the preview, and its tab panels below; the shortcuts and playback. It knows the
 * families it is given, never a family by name.
 */
export function Editor({ store, session, workspace, families, autosave, initialNotice = null, keyboard = 'page' }: EditorProps) {
  const root = useRef<HTMLDivElement>(null);
  // embedded in a host page, the editor takes shortcuts only after a click inside it
  const active = useRef(keyboard === 'page');
  useEffect(() => {
    if (keyboard === 'page') return;
    const onPointer = (event: PointerEvent) => {
      // the path, not the target: in a shadow root (the widget) a window listener sees the host as target
      active.current = root.current !== null && event.composedPath().includes(root.current);
    };
    window.addEventListener('pointerdown', onPointer, true);
    return () => window.removeEventListener('pointerdown', onPointer, true);
  }, [keyboard]);
  const [notice, setNotice] = useState<Notice | null>(initialNotice ? { kind: 'error', text: initialNotice } : null);
  // what a notice says holds until the next change: an "Undo brings back ..." after a later edit would mislead
  useEffect(() => store.subscribeCommits(() => setNotice((n) => (n?.kind === 'info' ? null : n))), [store]);
  // information fades after a while; a refusal stays until it is dismissed
  useEffect(() => {
    if (notice?.kind !== 'info') return;
    const timer = setTimeout(() => setNotice(null), 6000);
    return () => clearTimeout(timer);
  }, [notice]);
  const frameRequest = useSyncExternalStore(session.subscribe, () => session.getSnapshot().frameRequest);
  const reframe = useCallback(() => session.requestFrame(), [session]);
  const orthoOverlays = useMemo(() => families.flatMap((f) => f.viewOverlays ?? []), [families]);
  const framePoints = useCallback((evaluated: EvaluatedProject) => families.flatMap((f) => Array.from(f.framePoints?.(evaluated) ?? [])), [families]);
  const familyIds = useMemo(() => families.map((f) => f.id), [families]);
  const fieldLabel = useCallback((project: Project, target: TrackTarget) => {
    for (const f of families) {
      const label = f.fieldLabel?.(project, target);
      if (label !== undefined) return label;
    }
    return target.field;
  }, [families]);
  const editor: EditorContextValue = useMemo(() => ({
    store, session, notify: setNotice, reframe, frameRequest, orthoOverlays, framePoints, familyIds, fieldLabel, hasKeyboard: () => active.current,
  }), [store, session, reframe, frameRequest, orthoOverlays, framePoints, familyIds, fieldLabel]);
  useShortcuts(editor, families, active);

  return (
    <EditorContext.Provider value={editor}>
      <div className="editor" ref={root}>
        <TopBar workspace={workspace} autosave={autosave} onNotice={setNotice} />
        {notice && (
          <div className={`notice ${notice.kind}`} role={notice.kind === 'error' ? 'alert' : 'status'} data-testid="notice">
            <span>{notice.text}</span>
            <button type="button" onClick={() => setNotice(null)} aria-label="Dismiss">×</button>
          </div>
        )}
        {autosave?.conflict && <ConflictBanner autosave={autosave} />}
        <Body families={families} workspace={workspace} />
      </div>
    </EditorContext.Provider>
  );
}

/**
 * The workspace: main panels, preview, tabs. It is drawn again only when the tab or the
 * playback state changes; each panel subscribes to what it shows, so a drag redraws the
 * panels that show the dragged thing, not the frame around them.
 */
const Body = memo(function Body({ families, workspace }: { families: readonly TechniqueFamily[]; workspace: Workspace }) {
  const { store, session } = useEditor();
  const playing = useSyncExternalStore(session.subscribe, () => session.playback.playing);
  const requested = useSyncExternalStore(session.subscribe, () => session.view['shell.tab']);
  // a new try after each finished change: an error in one step of a drag waits for its end
  const version = useSyncExternalStore(store.subscribeCommits, () => store.historyVersion);
  usePlayback(store, session, playing);
  // a workspace may show a family's main panel as a tab (the FFD workspace's Path)
  const slotOf = (p: PanelEntry) => workspace.panelSlots?.[p.id] ?? p.slot;
  const main = families.flatMap((f) => f.panels.filter((p) => slotOf(p) === 'main'));
  const tabs = families.flatMap((f) => f.panels.filter((p) => slotOf(p) === 'tab'));
  const tab = tabs.find((t) => t.id === requested) ?? tabs.find((t) => t.id === workspace.defaultTab) ?? tabs[0];
  return (
    <PanelBoundary resetKey={version} onUndo={() => store.undo()}
      onSample={() => store.apply('New project from sample', (p) => replaceProject(p, workspace.sampleProject()))}>
      <main className="workspace">
        <div className="main-panels">{main.map(({ id, component: Panel }) => <Panel key={id} />)}</div>
        <PreviewPanel families={families} />
        {tab && (
          <div className="bottom-area">
            <TabBar tabs={tabs} active={tab} />
            <tab.component />
          </div>
        )}
      </main>
    </PanelBoundary>
  );
});

function TabBar({ tabs, active }: { tabs: readonly PanelEntry[]; active: PanelEntry }) {
  const { session } = useEditor();
  // the titles as one string, so a tab bar whose titles stay the same is not redrawn
  const titles = useProjectValue((project) => tabs.map((t) => t.title(project)).join('\u0000')).split('\u0000');
  return (
    <div className="tabs" role="tablist">
      {tabs.map((t, i) => (
        <button key={t.id} type="button" role="tab" aria-selected={t === active} data-testid={`tab-${t.id}`}
          className={t === active ? 'active' : ''} onClick={() => session.setView({ 'shell.tab': t.id })}>
          {titles[i]}
        </button>
      ))}
    </div>
  );
}

function TopBar({ workspace, autosave, onNotice }: { workspace: Workspace; autosave?: AutosaveStatus; onNotice: (notice: Notice | null) => void }) {
  const { store, session, reframe } = useEditor();
  const name = useProjectValue((p) => p.name);
  // re-render when the history changes without the project changing (the end of a drag)
  useSyncExternalStore(store.subscribeCommits, () => store.historyVersion);
  const fileInput = useRef<HTMLInputElement>(null);

  const replace = (label: string, next: Project) => {
    store.apply(label, (p) => replaceProject(p, next));
    session.select(null);
    reframe();
  };
  const downloadProject = () => download(serializeProject(store.project), `${fileBase(store.project.name, 'project')}.inbetween.json`, 'application/json');
  const open = async (file: File) => {
    const unreadable = describeUnreadable(file.name, new Uint8Array(await file.slice(0, 4096).arrayBuffer()));
    if (unreadable) {
      onNotice({ kind: 'error', text: `Could not open it: ${unreadable} Your project was not changed.` });
      return;
    }
    const result = parseProject(await file.text());
    if (!result.ok) {
      onNotice({ kind: 'error', text: `Could not open ${file.name}: ${result.error}. Your project was not changed.` });
      return;
    }
    const version = store.historyVersion;
    replace(`Open ${file.name}`, result.project);
    onNotice({
      kind: 'info',
      text: store.historyVersion === version ? `Opened ${file.name}: it is the project you already had.` : `Opened ${file.name}. Undo (Ctrl+Z) brings back the project you had.`,
    });
  };
  const saveState = autosave?.state;
  return (
    <header className="topbar">
      <a className="brand" href="#/" title="All techniques">inbetween</a>
      <span className="muted workspace-name">{workspace.label}</span>
      <input className="project-name" aria-label="Project name" defaultValue={name} key={name}
        onBlur={(e) => e.target.value !== name && store.apply('Rename project', (p) => setName(p, e.target.value))}
        onKeyDown={(e) => e.key === 'Enter' && (e.target as HTMLInputElement).blur()} />
      <button type="button" data-testid="undo" disabled={!store.canUndo} onClick={() => store.undo()} title={store.undoLabel ? `Undo ${store.undoLabel} (Ctrl+Z)` : 'Nothing to undo'}>Undo</button>
      <button type="button" data-testid="redo" disabled={!store.canRedo} onClick={() => store.redo()} title={store.redoLabel ? `Redo ${store.redoLabel} (Ctrl+Shift+Z)` : 'Nothing to redo'}>Redo</button>
      <span className="spacer" />
      <button type="button" data-testid="new" onClick={() => replace('New project', workspace.emptyProject?.() ?? emptyProject())} title="Start from an empty project (undoable)">New</button>
      <button type="button" data-testid="sample" onClick={() => replace('New project from sample', workspace.sampleProject())} title="Replace the project with the sample (undoable)">Sample</button>
      <button type="button" data-testid="open" onClick={() => fileInput.current?.click()}>Open…</button>
      <input ref={fileInput} type="file" accept=".json,application/json" hidden data-testid="open-file"
        onChange={(e) => {
          const file = e.target.files?.[0];
          e.target.value = '';
          if (file) void open(file);
        }} />
      <button type="button" data-testid="download" onClick={downloadProject}>Download</button>
      {autosave && (
        <select value="" data-testid="kept-copies" aria-label="Kept copies" disabled={autosave.copies.length === 0}
          title={autosave.copies.length ? 'Versions kept when two tabs edited this project: open one (undoable)' : 'Versions are kept here when two tabs edit this project'}
          onChange={(e) => e.target.value && autosave.openCopy(e.target.value)}>
          <option value="">Kept copies ({autosave.copies.length})…</option>
          {autosave.copies.map((c) => (
            <option key={c.id} value={c.id} title={c.reason}>{c.name || 'Untitled'} · {copyOrigin(c.reason)} · {new Date(c.savedAt).toLocaleString()}</option>
          ))}
        </select>
      )}
      <span className={`save-state ${saveState ?? ''}`} data-testid="save-state">
        {saveState === 'saving' ? 'Saving…' : saveState === 'error' ? 'Not saved!' : saveState === 'saved' ? 'Saved' : saveState === 'conflict' ? 'Not saved: see above' : ''}
      </span>
    </header>
  );
}

/** Which version a kept copy is, in two or three words. */
function copyOrigin(reason: string): string {
  if (reason === COPY_REASON_OTHER_TAB) return 'the other tab\'s';
  if (reason === COPY_REASON_THIS_TAB) return 'this tab\'s, unsaved';
  if (reason === COPY_REASON_HIDDEN) return 'unsaved at closing';
  return reason;
}

function ConflictBanner({ autosave }: { autosave: AutosaveStatus }) {
  const conflict = autosave.conflict!;
  return (
    <div className="conflict" role="alert" data-testid="conflict">
      <span>
        <strong>This project was changed in another tab</strong> ({new Date(conflict.savedAt).toLocaleTimeString()}). This tab stopped saving so neither is lost.
        {conflict.theirs ? ' Open the other tab\'s version (yours is kept as a copy), or keep this tab\'s (theirs is kept as a copy).' : ` The other tab's version cannot be opened here (${conflict.error}); keeping this tab's keeps it as a copy.`}
      </span>
      {conflict.theirs && <button type="button" data-testid="conflict-theirs" onClick={autosave.takeTheirs}>Open the other tab's version</button>}
      <button type="button" data-testid="conflict-mine" onClick={autosave.keepMine}>Keep this tab's version</button>
    </div>
  );
}
