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
}

export const DEFAULT_VIEW_STATE: ViewState = { tickCount: 20, showEqualU: true, loop: true };
const STORAGE_KEY = 'inbetween.view';

export function loadViewState(): ViewState {
  try {
    const raw = JSON.parse(globalThis.localStorage?.getItem(STORAGE_KEY) ?? 'null') as Partial<ViewState> | null;
    if (!raw || typeof raw !== 'object') return DEFAULT_VIEW_STATE;
    return {
      tickCount: Number.isInteger(raw.tickCount) && raw.tickCount! >= 0 && raw.tickCount! <= 200 ? raw.tickCount! : DEFAULT_VIEW_STATE.tickCount,
      showEqualU: typeof raw.showEqualU === 'boolean' ? raw.showEqualU : DEFAULT_VIEW_STATE.showEqualU,
      loop: typeof raw.loop === 'boolean' ? raw.loop : DEFAULT_VIEW_STATE.loop,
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
