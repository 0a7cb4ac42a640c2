import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { serializeProject } from '../src/document/index';
import { openMeshWorkspace } from './helpers';
import { tenThousandKeys } from './perfProject';

/**
 * Issue 11: at least 10 000 keys stay smooth in the dope sheet. A project of 100 tracks of
 * 100 keys (a lattice's coordinates, a key a frame), then the dope sheet scrolled and all
 * 10 000 keys dragged at once, each measured from the browser's frames. Reported (printed,
 * and written to reports/keys10k.json), never asserted: the machines are shared and noisy.
 *   KEYS10K=1 npx playwright test -c e2e/playwright.config.ts e2e/keys10k.spec.ts
 */
/** Frame intervals (ms) while `step` runs once a frame for `frames` frames, in the page. */
async function frameTimes(page: Page, frames: number, step: string): Promise<number[]> {
  return page.evaluate(([n, body]) => new Promise<number[]>((resolve) => {
    const run = new Function('i', body as string) as (i: number) => void;
    const out: number[] = [];
    let last = performance.now(), i = 0;
    const tick = (now: number) => {
      out.push(now - last);
      last = now;
      if (i >= (n as number)) { resolve(out.slice(1)); return; }
      run(i++);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }), [frames, step] as const);
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

// a measurement of a minute or more on this machine: there only with KEYS10K=1 (the timings are reported, not asserted)
if (process.env.KEYS10K === '1') test('10 000 keys in the dope sheet: scrolling and dragging them all, frame times reported', async ({ page }) => {
  test.setTimeout(240_000);
  await openMeshWorkspace(page, '/#/ffd');
  await page.getByTestId('open-file').setInputFiles({ name: 'keys.inbetween.json', mimeType: 'application/json', buffer: Buffer.from(serializeProject(tenThousandKeys())) });
  await page.getByTestId('tab-dopesheet').click();
  await expect(page.getByTestId('dopesheet-count')).toContainText('100 tracks, 10000 keys');
  const scroll = await frameTimes(page, 60, "const el = document.querySelector('.dopesheet'); el.scrollTop = (i % 30) * 40;");
  await page.evaluate(() => { document.querySelector('.dopesheet')!.scrollTop = 0; });
  // every key selected, then dragged 20 steps of 4 px, a step a frame
  await page.getByTestId('dopesheet').press('Control+a');
  await expect(page.getByTestId('dopesheet-count')).toContainText('10000 selected');
  const line = (await page.locator('[data-testid^="dope-row-"] line').nth(5).boundingBox())!;
  const at = { x: line.x + (line.width * 10) / 100, y: line.y + line.height / 2 };
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  const steps: number[] = [];
  for (let i = 1; i <= 20; i++) {
    const start = Date.now();
    await page.mouse.move(at.x + 4 * i, at.y);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    steps.push(Date.now() - start);
  }
  await page.mouse.up();
  const moved = await page.locator('[data-testid^="dope-row-"]').first().getAttribute('data-key-frames');
  expect(moved!.split(' ')[0]).not.toBe('0');
  const report = {
    keys: 10000,
    scroll: { medianFrameMs: median(scroll), fps: 1000 / median(scroll), worstFrameMs: Math.max(...scroll) },
    drag: { medianStepMs: median(steps), worstStepMs: Math.max(...steps), note: 'a step: the move, then two animation frames (Playwright\'s round trip included)' },
  };
  console.log(`10 000 keys: scrolling ${report.scroll.fps.toFixed(0)} fps (median frame ${report.scroll.medianFrameMs.toFixed(1)} ms, worst ${report.scroll.worstFrameMs.toFixed(0)} ms); dragging all of them ${report.drag.medianStepMs} ms a step (worst ${report.drag.worstStepMs} ms)`);
  mkdirSync('reports', { recursive: true });
  writeFileSync('reports/keys10k.json', JSON.stringify(report, null, 2));
});
