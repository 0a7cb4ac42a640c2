/**
 * The editor's styles: every stylesheet under src/ui (the shell's first, then each family's),
 * as one constructable stylesheet adopted by the document or shadow root the editor is
 * mounted in. No module imports a .css file for its side effect: vite would then put the
 * editor's rules into every page that loads it (a host page's own .panel or button among
 * them), and a <style> element is what a strict Content-Security-Policy (style-src 'self')
 * blocks, where an adopted stylesheet is allowed.
 */
const SHEETS = import.meta.glob<string>('../**/*.css', { query: '?inline', import: 'default', eager: true });

/**
 * What the editor's box inherits stops at its root: a host page's font, line height, letter
 * spacing or text transform on the custom element (inherited into its shadow root) would
 * otherwise reach every label.
 */
const ROOT_RESET = '.inbetween-root { all: initial; display: block; height: 100%; }';

/** A glob key (relative to this file, in src/ui/shell) as the file's path from the repository root. */
const pathOf = (key: string) => (key.startsWith('./') ? `src/ui/shell/${key.slice(2)}` : `src/ui/${key.replace(/^\.\.\//, '')}`);

/**
 * The editor's CSS in the order its imports used to give: the reset, the families' sheets by
 * path (the registry imported them before the shell), the shell's styles.css, then the shell's others.
 */
export function editorCss(sheets: Readonly<Record<string, string>> = SHEETS): string {
  const rank = (path: string) => (!path.startsWith('src/ui/shell/') ? 0 : path === 'src/ui/shell/styles.css' ? 1 : 2);
  const paths = Object.keys(sheets).map((key) => [pathOf(key), key] as const).sort(([a], [b]) => rank(a) - rank(b) || a.localeCompare(b));
  return [ROOT_RESET, ...paths.map(([path, key]) => `/* ${path} */\n${sheets[key]}`)].join('\n');
}

let sheet: CSSStyleSheet | null = null;
const users = new WeakMap<Document | ShadowRoot, number>();

function editorSheet(): CSSStyleSheet {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(editorCss());
  }
  return sheet;
}

/**
 * Adopts the editor's stylesheet where `element` is (its shadow root, else its document)
 * and returns the release: the sheet goes when the last editor there is unmounted.
 */
export function adoptEditorStyles(element: Element): () => void {
  const root = element.getRootNode();
  const scope = root instanceof ShadowRoot ? root : element.ownerDocument;
  const shared = editorSheet();
  const count = users.get(scope) ?? 0;
  if (count === 0 && !scope.adoptedStyleSheets.includes(shared)) scope.adoptedStyleSheets = [...scope.adoptedStyleSheets, shared];
  users.set(scope, count + 1);
  let released = false;
  return () => {
    if (released) return;
    released = true;
    const left = (users.get(scope) ?? 1) - 1;
    users.set(scope, left);
    if (left === 0) scope.adoptedStyleSheets = scope.adoptedStyleSheets.filter((s) => s !== shared);
  };
}

// editing a .css file while `npm start` runs: the sheet every editor adopted takes the new rules
if (import.meta.hot) {
  import.meta.hot.accept((next) => {
    if (next && sheet) sheet.replaceSync((next.editorCss as typeof editorCss)());
  });
}
