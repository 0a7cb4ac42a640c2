/**
 * What the editor shows, not what the project is: the session's view settings (plus the
 * transport's loop and the tool in hand), kept out of the project file and out of undo,
 * remembered per browser in localStorage.
 */
const STORAGE_KEY = 'inbetween.view.v2';
/** Before the session store: one flat record of named settings. */
const LEGACY_KEY = 'inbetween.view';

export interface RememberedView {
  readonly view: Record<string, string | number | boolean>;
  readonly loop: boolean;
  readonly tool: string;
}

function primitives(raw: unknown): Record<string, string | number | boolean> {
  const out: Record<string, string | number | boolean> = {};
  if (!raw || typeof raw !== 'object') return out;
  for (const [key, value] of Object.entries(raw)) {
    if (typeof value === 'string' || typeof value === 'boolean' || (typeof value === 'number' && Number.isFinite(value))) out[key] = value;
  }
  return out;
}

function read(key: string): unknown {
  try {
    return JSON.parse(globalThis.localStorage?.getItem(key) ?? 'null');
  } catch {
    return null;
  }
}

/** The remembered view, or the old editor's settings under their new names, or nothing. */
export function loadView(): RememberedView {
  const saved = read(STORAGE_KEY) as Partial<RememberedView> | null;
  if (saved && typeof saved === 'object') {
    return { view: primitives(saved.view), loop: saved.loop !== false, tool: typeof saved.tool === 'string' ? saved.tool : 'none' };
  }
  const legacy = primitives(read(LEGACY_KEY));
  const view: Record<string, string | number | boolean> = {};
  const rename: Record<string, string> = {
    tickCount: 'path.ticks', showEqualU: 'path.equalU', bottomTab: 'shell.tab', eulerOrder: 'rotation.euler', shot: 'camera.shot', viewPreset: 'preview.preset',
  };
  for (const [from, to] of Object.entries(rename)) if (from in legacy) view[to] = legacy[from]!;
  return { view, loop: legacy.loop !== false, tool: typeof legacy.gizmo === 'string' ? legacy.gizmo : 'none' };
}

export function saveView(remembered: RememberedView): void {
  try {
    globalThis.localStorage?.setItem(STORAGE_KEY, JSON.stringify(remembered));
  } catch {
    // private mode or full storage: the view simply is not remembered
  }
}
