/**
 * Working in a graph or a view (SVG, canvas) takes the keyboard away from the field or
 * menu used last, so Delete, Space and Ctrl+Z act on the editor rather than on that field.
 */
export function releaseFocus(): void {
  const active = document.activeElement;
  if (active instanceof HTMLElement && active !== document.body) active.blur();
}
