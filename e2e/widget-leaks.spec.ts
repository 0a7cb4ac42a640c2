import { expect, test, type Page } from '@playwright/test';

/**
 * What an editor leaves behind when it goes: the page's event listeners, timers, animation
 * frames, WebGL contexts, resize observers and broadcast channels are counted by wrapping
 * the browser's own functions before the page loads; editors are mounted and destroyed 12
 * times (mount() and <inbetween-editor>, editors and players, the deform and path workspaces),
 * each once it has drawn.
 */
function instrument(): void {
  type Listener = { target: EventTarget; type: string; listener: unknown; capture: boolean };
  const listeners: Listener[] = [];
  const timeouts = new Set<number>(), intervals = new Set<number>(), frames = new Set<number>();
  const contexts = new Set<WebGLRenderingContext | WebGL2RenderingContext>();
  const observers = new Set<ResizeObserver>(), channels = new Set<BroadcastChannel>();
  const capture = (options: unknown) => (typeof options === 'boolean' ? options : Boolean((options as { capture?: boolean } | undefined)?.capture));
  const { addEventListener, removeEventListener } = EventTarget.prototype;
  EventTarget.prototype.addEventListener = function (this: EventTarget, type: string, listener: unknown, options?: unknown) {
    const c = capture(options);
    if (listener && !listeners.some((l) => l.target === this && l.type === type && l.listener === listener && l.capture === c)) {
      listeners.push({ target: this, type, listener, capture: c });
    }
    return addEventListener.call(this, type, listener as EventListener, options as AddEventListenerOptions);
  };
  EventTarget.prototype.removeEventListener = function (this: EventTarget, type: string, listener: unknown, options?: unknown) {
    const c = capture(options);
    const at = listeners.findIndex((l) => l.target === this && l.type === type && l.listener === listener && l.capture === c);
    if (at >= 0) listeners.splice(at, 1);
    return removeEventListener.call(this, type, listener as EventListener, options as EventListenerOptions);
  };
  const { setTimeout: st, clearTimeout: ct, setInterval: si, clearInterval: ci, requestAnimationFrame: raf, cancelAnimationFrame: caf } = window;
  window.setTimeout = ((fn: TimerHandler, ms?: number, ...rest: unknown[]) => {
    const id: number = st(() => {
      timeouts.delete(id);
      if (typeof fn === 'function') (fn as (...a: unknown[]) => void)(...rest);
    }, ms);
    timeouts.add(id);
    return id;
  }) as typeof setTimeout;
  window.clearTimeout = ((id?: number) => { timeouts.delete(id!); ct(id); }) as typeof clearTimeout;
  window.setInterval = ((fn: TimerHandler, ms?: number, ...rest: unknown[]) => {
    const id = si(fn, ms, ...rest);
    intervals.add(id);
    return id;
  }) as typeof setInterval;
  window.clearInterval = ((id?: number) => { intervals.delete(id!); ci(id); }) as typeof clearInterval;
  window.requestAnimationFrame = (callback: FrameRequestCallback) => {
    const id = raf((time) => {
      frames.delete(id);
      callback(time);
    });
    frames.add(id);
    return id;
  };
  window.cancelAnimationFrame = (id: number) => { frames.delete(id); caf(id); };
  const { getContext } = HTMLCanvasElement.prototype;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
    const context = (getContext as (...a: unknown[]) => RenderingContext | null).call(this, kind, ...rest);
    if (context && (kind === 'webgl' || kind === 'webgl2')) contexts.add(context as WebGL2RenderingContext);
    return context;
  } as typeof getContext;
  const { observe, disconnect } = ResizeObserver.prototype;
  ResizeObserver.prototype.observe = function (this: ResizeObserver, ...args: Parameters<typeof observe>) { observers.add(this); return observe.apply(this, args); };
  ResizeObserver.prototype.disconnect = function (this: ResizeObserver) { observers.delete(this); return disconnect.call(this); };
  const Channel = window.BroadcastChannel;
  window.BroadcastChannel = class extends Channel {
    constructor(name: string) { super(name); channels.add(this); }
    override close() { channels.delete(this); super.close(); }
  };
  const reachable = (target: EventTarget) => target === window || target === document || (target instanceof Node && target.isConnected) || !(target instanceof Node);
  (window as unknown as { leftBehind: () => Record<string, unknown> }).leftBehind = () => ({
    listeners: listeners.filter((l) => reachable(l.target)).map((l) => `${l.target === window ? 'window' : l.target === document ? 'document' : (l.target as Element).nodeName ?? l.target.constructor.name} ${l.type}`).sort(),
    timeouts: timeouts.size, intervals: intervals.size, frames: frames.size,
    webglContexts: [...contexts].filter((c) => !c.isContextLost()).length,
    webglContextsMade: contexts.size,
    resizeObservers: observers.size, broadcastChannels: channels.size,
  });
}

const leftBehind = (page: Page) => page.evaluate(() => (window as unknown as { leftBehind: () => Record<string, unknown> }).leftBehind());

/** mount() or the element (i mod 2), read-only (i mod 4 = 3), the deform workspace (i mod 6 = 0): the loop's pattern repeats every 12. */
const MOUNTS = 12;

test('12 editors and players mounted and destroyed leave no listener, timer, frame or WebGL context behind', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.addInitScript(instrument);
  await page.goto('/widget.html?empty');
  await page.waitForFunction(() => typeof (window as unknown as { inbetweenMount?: unknown }).inbetweenMount === 'function');
  await page.waitForTimeout(500);
  const before = await leftBehind(page);
  const made = await page.evaluate(async (MOUNTS) => {
    type Mount = (element: HTMLElement, options?: object) => Promise<{ destroy(): void; play(): void }>;
    const mount = (window as unknown as { inbetweenMount: Mount }).inbetweenMount;
    const drawn = (root: ShadowRoot | null | undefined) => new Promise<void>((resolve) => {
      const check = () => {
        const canvas = root?.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null;
        if (canvas && canvas.width > 100) resolve();
        else setTimeout(check, 20);
      };
      check();
    });
    const box = document.createElement('div');
    box.style.height = '700px';
    document.body.append(box);
    let count = 0;
    for (let i = 0; i < MOUNTS; i++) {
      const readonly = i % 4 === 3;
      if (i % 2 === 0) {
        // mount(): a box of its own in the element, with its shadow root
        const handle = await mount(box, { readonly, workspace: i % 6 === 0 ? 'deform' : 'path' });
        await drawn(box.firstElementChild?.shadowRoot);
        handle.play();
        await new Promise((r) => setTimeout(r, 50));
        handle.destroy();
      } else {
        const element = document.createElement('inbetween-editor');
        element.style.height = '700px';
        if (readonly) element.setAttribute('readonly', '');
        document.body.append(element);
        await element.editor;
        await drawn(element.shadowRoot);
        element.play();
        await new Promise((r) => setTimeout(r, 50));
        element.remove();
        await new Promise((r) => setTimeout(r, 10));
      }
      count += 1;
    }
    box.remove();
    return count;
  }, MOUNTS);
  expect(made).toBe(MOUNTS);
  // a moment for what is still settling (the autosave's last write, React's scheduler)
  await page.waitForTimeout(1000);
  const after = await leftBehind(page);
  console.log(`before: ${JSON.stringify(before)}\nafter ${MOUNTS} mounts: ${JSON.stringify(after)}`);
  expect(after.webglContextsMade).toBeGreaterThanOrEqual(MOUNTS);
  expect({ ...after, webglContextsMade: 0 }).toEqual({ ...before, webglContextsMade: 0 });
  expect(after.webglContexts).toBe(0);
  // and nothing in the page: no element with a shadow root, no stylesheet adopted by the document
  expect(await page.evaluate(() => [[...document.querySelectorAll('*')].filter((e) => e.shadowRoot).length, document.adoptedStyleSheets.length])).toEqual([0, 0]);
  expect(errors).toEqual([]);
});
