/**
 * Working in a graph or a view (SVG, canvas) takes the keyboard away from the field or
 * menu used last, so Delete, Space and Ctrl+Z act on the editor rather than on that field.
 */
export function releaseFocus(): void {
  // inside a shadow root (the widget) the document's active element is its host: look inside
  let active = document.activeElement;
  while (active?.shadowRoot?.activeElement) active = active.shadowRoot.activeElement;
  if (active instanceof HTMLElement && active !== document.body) active.blur();
}
