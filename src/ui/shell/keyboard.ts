/**
 * Whether the focused control uses this key itself: text fields every key, menus the
 * arrows and Space, sliders the arrows, Home and End, buttons and checkboxes Space and Enter.
 */
export function keyBelongsToControl(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA') return true;
  if (target.tagName === 'SELECT') return key.startsWith('Arrow') || key === ' ' || key === 'Home' || key === 'End';
  if (target.tagName === 'BUTTON') return key === ' ' || key === 'Enter';
  if (target.tagName !== 'INPUT') return false;
  const type = (target as HTMLInputElement).type;
  if (type === 'range') return key.startsWith('Arrow') || key === 'Home' || key === 'End' || key === 'PageUp' || key === 'PageDown';
  if (type === 'checkbox' || type === 'button') return key === ' ' || key === 'Enter';
  return true;
}
