// widget.html's own script: counts the editor's change events, and (for the browser tests)
// lends mount() to the page; at ?hostile it adds the worst stylesheet a host could have, at
// ?empty it takes the editor away (a page to mount editors in and count what they leave)
import hostileCss from './hostile.css?url';
import { mount } from '../src/widget/index';

let count = 0;
document.querySelector('inbetween-editor')!.addEventListener('change', (event) => {
  count += 1;
  const project = (event as CustomEvent).detail;
  const path = Object.values(project.paths as Record<string, { keys: unknown[] }>)[0]!;
  document.getElementById('changes')!.textContent = `${count} change(s); the path has ${path.keys.length} keys.`;
});

if (new URLSearchParams(location.search).has('hostile')) {
  const link = document.createElement('link');
  link.rel = 'stylesheet';
  link.href = hostileCss;
  document.head.append(link);
}

if (new URLSearchParams(location.search).has('empty')) document.querySelector('inbetween-editor')!.remove();

Object.assign(window, { inbetweenMount: mount });
