/**
 * The embeddable editor: `<inbetween-editor>` (a custom element, defined on import) and
 * `mount(element, options)`, each in a shadow root of its own, and the read-only player
 * (`readonly`). Runs under `Content-Security-Policy: default-src 'self'; script-src 'self';
 * style-src 'self'`: its styles are adopted stylesheets, and projects are checked without eval.
 */
import { InbetweenEditorElement } from './element';

export { InbetweenEditorElement } from './element';
export { mount, WORKSPACE_IDS, type EditorHandle, type MountOptions, type TimeDetail, type WorkspaceId } from './mount';

if (typeof customElements !== 'undefined' && !customElements.get('inbetween-editor')) {
  customElements.define('inbetween-editor', InbetweenEditorElement);
}

declare global {
  interface HTMLElementTagNameMap {
    'inbetween-editor': InbetweenEditorElement;
  }
}
