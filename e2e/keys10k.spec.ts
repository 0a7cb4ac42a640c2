import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { serializeProject } from '../src/document/index';
import { fileURLToPath } from 'node:url';
import { summarizeProfile, SourceMaps, type CpuProfile } from './cpuProfile';
import { dopePoint, graphKeys, openMeshWorkspace } from './helpers';
import { tenThousandKeys } from './perfProject';

/**
 * Issue 11: at least 10 000 keys stay smooth in the dope sheet. A project of 100 rows of
 * 100 keys (a lattice's coordinates, a key a frame), then the dope sheet scrolled and all
 * 10 000 keys dragged at once, each measured from the browser's frames. Reported (printed,
 * and written to reports/keys10k.json), never asserted: the machines are shared and noisy.
 *   KEYS10K=1 npx playwright test -c e2e/playwright.config.ts e2e/keys10k.spec.ts
 */
/** Frame intervals (ms) while `step` runs once a frame for `frames` frames, in the page, with i from `first`. */
async function frameTimes(page: Page, frames: number, step: string, first = 0): Promise<number[]> {
  return page.evaluate(([n, body, i0]) => new Promise<number[]>((resolve) => {
    const run = new Function('i', body as string) as (i: number) => void;
    const out: number[] = [];
    let last = performance.now(), i = 0;
    const tick = (now: number) => {
      out.push(now - last);
      last = now;
      if (i >= (n as number)) { resolve(out.slice(1)); return; }
      run((i0 as number) + i++);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), [frames, step, first] as const);
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/**
 * One workspace's measurement: `#/ffd` shows the lattice's mesh in the 3D preview, which
 * follows every step (drawn in software here, SwiftShader: see the floor); `#/timeline` has
 * the dope sheet and the graph editor without a 3D view.
 */
async function measureIn(page: Page, route: '/#/ffd' | '/#/timeline') {
  if (route === '/#/ffd') await openMeshWorkspace(page, route);
  else await page.goto(route);
  await page.getByTestId('open-file').setInputFiles({ name: 'keys.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(serializeProject(tenThousandKeys())) });
  await page.getByTestId('tab-dopesheet').click();
  await expect(page.getByTestId('dopesheet-count')).toContainText('100 rows, 10000 keys');
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
  const maps = new SourceMaps(fileURLToPath(new URL('../dist', import.meta.url)));
  /**
   * The frames of `frames` runs of `step`, timed with no profiler attached (sampling every
   * 0.2 ms slows the page), then the same number again, continuing i, under the profiler:
   * its hotspots are printed.
   */
  const measure = async (what: string, frames: number, step: string): Promise<number[]> => {
    const times = await frameTimes(page, frames, step);
    await cdp.send('Profiler.start');
    await frameTimes(page, frames, step, frames);
    await hot(what, frames);
    return times;
  };
  const hot = async (what: string, per: number) => {
    const { profile } = await cdp.send('Profiler.stop');
    const summary = summarizeProfile(profile as CpuProfile, maps, per);
    console.log(`${what}: ${summary.busyMs.toFixed(1)} ms busy each; self ms by function:\n${summary.hotspots.slice(0, 12).map((h) => `  ${h.selfMs.toFixed(1)}  ${h.name}  ${h.where}`).join('\n')}`);
    if (process.env.KEYS10K_AREAS === '1') console.log(`by area:\n${summary.byArea.slice(0, 15).map((a) => `  ${a.selfMs.toFixed(1)}  ${a.area}`).join('\n')}\nby total:\n${[...summary.hotspots].sort((a, b) => b.totalMs - a.totalMs).slice(0, 25).map((h) => `  ${h.totalMs.toFixed(1)}  ${h.name}  ${h.where}`).join('\n')}`);
  };
  // the machine's floor: frames with nothing changing, and with one small text changing a frame
  const idle = await frameTimes(page, 60, '');
  const text = await frameTimes(page, 60, "document.querySelector('[data-testid=dopesheet-count]').textContent = 'frame ' + i;");
  // and with only a fixed 40 x 12 px box (contain: strict) changing its text: what this machine's compositor costs a frame, whatever the page
  await page.evaluate(() => { const d = document.createElement('div'); d.id = 'floor-box'; d.style.cssText = 'position:fixed;left:0;top:0;width:40px;height:12px;font-size:9px;z-index:99;background:#000;color:#fff;contain:strict'; document.body.append(d); });
  const box = await frameTimes(page, 60, "document.getElementById('floor-box').textContent = String(i);");
  await page.evaluate(() => document.getElementById('floor-box')!.remove());
  // and playing the shot, where the preview draws every frame: what a frame that the 3D view follows costs here, whatever the panels do
  await page.getByTestId('play').click();
  const playing = await frameTimes(page, 60, '');
  // and again with the 3D view's canvas hidden (drawn, not shown): what showing it costs, read back from SwiftShader a frame
  await page.addStyleTag({ content: '[data-testid=preview-canvas] { visibility: hidden }' });
  const playingUnseen = await frameTimes(page, 60, '');
  await page.getByTestId('play').click();
  await page.evaluate(() => document.querySelector('style:last-of-type')!.remove());
  const scroll = await measure(`${route}: a scroll frame`, 60, "const el = document.querySelector('.dopesheet'); el.scrollTop = (i % 30) * 40;");
  await page.evaluate(() => { document.querySelector('.dopesheet')!.scrollTop = 0; });
  // every key selected, then dragged 20 steps of one frame (in px), a step a browser frame: each moves every key
  await page.getByTestId('dopesheet').press('Control+a');
  await expect(page.getByTestId('dopesheet-count')).toContainText('10000 selected');
  // a key of the sixth row (a key a frame: frame 10's)
  const at = await dopePoint(page, (await page.locator('[data-testid^="dope-row-"]').nth(5).getAttribute('data-testid'))!, 10);
  const framePx = (await dopePoint(page, (await page.locator('[data-testid^="dope-row-"]').nth(5).getAttribute('data-testid'))!, 11)).x - at.x;
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  // the moves dispatched in the page, one a frame (no round trip to Playwright): the frames the drag takes
  const steps = await measure(`${route}: a drag step`, 20, `document.querySelector('[data-testid=dopesheet]').dispatchEvent(new PointerEvent('pointermove', { bubbles: true, pointerId: 1, clientX: ${at.x} + ${framePx} * (i + 1), clientY: ${at.y} }));`);
  await page.mouse.up();
  // the rows in words follow the drag at its end, at a lower priority than the canvas
  await expect.poll(async () => (await page.locator('[data-testid^="dope-row-"]').first().getAttribute('data-key-frames'))!.split(' ')[0]).not.toBe('0');
  await page.keyboard.press('Control+z');
  // the graph editor: its first 16 curves (1 600 keys), zoomed in and out in time a frame at a time
  await page.getByTestId('tab-graph').click();
  await expect(page.getByTestId('graph-count')).toContainText('the first 16 of 100 curves');
  const graph = (await page.getByTestId('graph').boundingBox())!;
  const zoom = await measure(`${route}: a graph zoom frame`, 40, `document.querySelector('.graph-view').dispatchEvent(new WheelEvent('wheel', { bubbles: true, cancelable: true, ctrlKey: true, deltaY: i % 20 < 10 ? -60 : 60, clientX: ${graph.x + graph.width / 2}, clientY: ${graph.y + graph.height / 2} }));`);
  // and one key of the first curve dragged up 20 steps of 3 px, a step a frame, over the 1 600 keys
  await page.getByTestId('graph').press('Home');
  const keyAt = (await graphKeys(page))[50]!;
  await page.mouse.move(keyAt.x, keyAt.y);
  await page.mouse.down();
  const graphDrag = await measure(`${route}: a graph key drag step`, 20, `document.querySelector('[data-testid=graph]').dispatchEvent(new PointerEvent('pointermove', { bubbles: true, pointerId: 1, clientX: ${keyAt.x}, clientY: ${keyAt.y} - 3 * (i + 1) }));`);
  await page.mouse.up();
  await expect(page.locator('.graph-key.selected')).toHaveCount(1);
  await page.keyboard.press('Control+z');
  await cdp.detach();
  const report = {
    route,
    floor: { idleFrameMs: median(idle), oneTextChangeFrameMs: median(text), fixedBoxTextFrameMs: median(box), playingFrameMs: median(playing), playingPreviewHiddenFrameMs: median(playingUnseen) },
    scroll: { medianFrameMs: median(scroll), fps: 1000 / median(scroll), worstFrameMs: Math.max(...scroll) },
    drag: { medianFrameMs: median(steps), fps: 1000 / median(steps), worstFrameMs: Math.max(...steps), note: 'a pointer move of one frame dispatched a browser frame while all 10 000 keys are dragged' },
    graphZoom: { medianFrameMs: median(zoom), fps: 1000 / median(zoom), worstFrameMs: Math.max(...zoom), note: 'Ctrl+wheel a frame over 16 curves of 100 keys' },
    graphDrag: { medianFrameMs: median(graphDrag), fps: 1000 / median(graphDrag), worstFrameMs: Math.max(...graphDrag), note: 'one key dragged in value a frame, 16 curves of 100 keys shown' },
  };
  console.log(`${route}: the floor: a frame ${median(idle).toFixed(1)} ms with nothing changing, ${median(text).toFixed(1)} ms with one text changing, ${median(box).toFixed(1)} ms with only a fixed 40 x 12 px box's text changing, ${median(playing).toFixed(1)} ms playing the shot (${median(playingUnseen).toFixed(1)} ms with the 3D view hidden)`);
  console.log(`${route}: 10 000 keys: scrolling ${report.scroll.fps.toFixed(0)} fps (median frame ${report.scroll.medianFrameMs.toFixed(1)} ms, worst ${report.scroll.worstFrameMs.toFixed(0)} ms); dragging all of them ${report.drag.fps.toFixed(0)} fps (median frame ${report.drag.medianFrameMs.toFixed(1)} ms, worst ${report.drag.worstFrameMs.toFixed(0)} ms); zooming the graph editor ${report.graphZoom.fps.toFixed(0)} fps (median frame ${report.graphZoom.medianFrameMs.toFixed(1)} ms); dragging a key there ${report.graphDrag.fps.toFixed(0)} fps (median frame ${report.graphDrag.medianFrameMs.toFixed(1)} ms)`);
  return report;
}

// a measurement of a minute or more on this machine: there only with KEYS10K=1 (the timings are reported, not asserted)
if (process.env.KEYS10K === '1') test('10 000 keys in the dope sheet: scrolling and dragging them all, frame times reported', async ({ page }) => {
  test.setTimeout(300_000);
  const reports = [await measureIn(page, '/#/timeline'), await measureIn(page, '/#/ffd')];
  mkdirSync('reports', { recursive: true });
  writeFileSync('reports/keys10k.json', JSON.stringify({ keys: 10000, reports }, null, 2));
});
