import { EULER_ORDERS, type EulerOrder } from '../engine/index';

/**
 * What the editor shows, not what the project is: kept out of the project file and out
 * of undo, remembered per browser in localStorage.
 */
export interface ViewState {
  /** Ticks at equal arc length along the path (0 hides them). */
  tickCount: number;
  /** Also mark equal steps in u, to show why arc length matters. */
  showEqualU: boolean;
  loop: boolean;
  /** Which editor fills the bottom of the window. */
  bottomTab: 'speed' | 'rotation' | 'camera';
  /** The Euler order orientation keys are typed in (degrees). */
  eulerOrder: EulerOrder;
  /** The gizmo in the preview: turn the plane (keys its orientation) or move the selected path key. */
  gizmo: 'none' | 'rotate' | 'move';
  /** Show the view through the path camera beside the overview. */
  shot: boolean;
  /** Where the overview looks from. */
  viewPreset: 'perspective' | 'top' | 'front' | 'side';
}

export const DEFAULT_VIEW_STATE: ViewState = { tickCount: 20, showEqualU: true, loop: true, bottomTab: 'speed', eulerOrder: 'YXZ', gizmo: 'none', shot: false, viewPreset: 'perspective' };
const STORAGE_KEY = 'inbetween.view';

export function loadViewState(): ViewState {
  try {
    const raw = JSON.parse(globalThis.localStorage?.getItem(STORAGE_KEY) ?? 'null') as Partial<ViewState> | null;
    if (!raw || typeof raw !== 'object') return DEFAULT_VIEW_STATE;
    return {
      tickCount: Number.isInteger(raw.tickCount) && raw.tickCount! >= 0 && raw.tickCount! <= 200 ? raw.tickCount! : DEFAULT_VIEW_STATE.tickCount,
      showEqualU: typeof raw.showEqualU === 'boolean' ? raw.showEqualU : DEFAULT_VIEW_STATE.showEqualU,
      loop: typeof raw.loop === 'boolean' ? raw.loop : DEFAULT_VIEW_STATE.loop,
      bottomTab: raw.bottomTab === 'rotation' || raw.bottomTab === 'speed' || raw.bottomTab === 'camera' ? raw.bottomTab : DEFAULT_VIEW_STATE.bottomTab,
      eulerOrder: (EULER_ORDERS as readonly string[]).includes(raw.eulerOrder as string) ? raw.eulerOrder! : DEFAULT_VIEW_STATE.eulerOrder,
      gizmo: raw.gizmo === 'rotate' || raw.gizmo === 'move' ? raw.gizmo : 'none',
      shot: typeof raw.shot === 'boolean' ? raw.shot : DEFAULT_VIEW_STATE.shot,
      viewPreset: (['perspective', 'top', 'front', 'side'] as const).includes(raw.viewPreset as never) ? raw.viewPreset! : DEFAULT_VIEW_STATE.viewPreset,
    };
  } catch {
    return DEFAULT_VIEW_STATE;
  }
}

export function saveViewState(state: ViewState): void {
  try {
    globalThis.localStorage?.setItem(STORAGE_KEY, JSON.stringify(state));
  } catch {
    // private mode or full storage: the view simply is not remembered
  }
}
