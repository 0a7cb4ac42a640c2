// embed.html's own script: each editor's events, counted under it as a host page would
import '../src/widget/index';

for (const editor of document.querySelectorAll('inbetween-editor')) {
  const counts: Record<string, number> = { change: 0, input: 0, select: 0, time: 0 };
  const log = document.querySelector(`[data-testid=${editor.id === 'player' ? 'player' : editor.id}-log]`)!;
  for (const type of Object.keys(counts)) {
    editor.addEventListener(type, () => {
      counts[type]! += 1;
      log.textContent = Object.entries(counts).map(([t, n]) => `${t} ${n}`).join(' · ');
    });
  }
}
