import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { centerOf, dopePoint, graphKeys, openMeshWorkspace, picture, settledPicture, shoot } from './helpers';

const count = (page: Page) => page.getByTestId('dopesheet-count').textContent();

/** The pixels of the selection's orange in the 12 x 12 px around a point of the page (a key's diamond is about 60). */
async function selectedPixels(page: Page, at: { x: number; y: number }): Promise<number> {
  const png = await page.screenshot({ clip: { x: at.x - 6, y: at.y - 6, width: 12, height: 12 } });
  return page.evaluate(async (data) => {
    const image = await createImageBitmap(await (await fetch(`data:image/png;base64,${data}`)).blob());
    const ctx = new OffscreenCanvas(image.width, image.height).getContext('2d')!;
    ctx.drawImage(image, 0, 0);
    const px = ctx.getImageData(0, 0, image.width, image.height).data;
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i]! > 200 && px[i + 1]! > 120 && px[i + 1]! < 200 && px[i + 2]! < 130) n++;
    return n;
  }, png.toString('base64'));
}

test.describe('dope sheet', () => {
  test('the FFD sample\'s 64 keyed lattice coordinates: take every key at 2 s from the summary, drag them later, undo; box select, delete, paste', async ({ page }) => {
    await openMeshWorkspace(page, '/#/ffd');
    await page.getByTestId('tab-dopesheet').click();
    await expect(page.getByTestId('dopesheet-count')).toContainText('64 rows, 128 keys');
    const group = (await page.locator('[data-testid^="dope-group-"]').first().getAttribute('data-testid'))!;
    const firstRow = page.locator('[data-testid^="dope-row-"]').first();
    const summaryAt48 = await dopePoint(page, group, 48);
    await page.mouse.click(summaryAt48.x, summaryAt48.y);
    await expect(page.getByTestId('dopesheet-count')).toContainText('64 selected');
    // the mesh at 2 s is bulged; with the keys moved to 3 s it is only part way there
    await page.getByTestId('frame').fill('48');
    await page.getByTestId('frame').press('Enter');
    const bulged = await settledPicture(page);
    const from = await dopePoint(page, group, 48), to = await dopePoint(page, group, 72);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 6 });
    // while the drag lasts the selected keys slide on a layer of their own: drawn at 3 s, gone from 2 s
    await expect(page.getByTestId('dopesheet-slide')).toBeVisible();
    expect(await selectedPixels(page, to)).toBeGreaterThan(20);
    // (the playhead's 1 px line, orange too, crosses 2 s: 12 px of it)
    expect(await selectedPixels(page, from)).toBeLessThanOrEqual(12);
    await page.mouse.up();
    await expect(page.getByTestId('dopesheet-slide')).toBeHidden();
    expect(await selectedPixels(page, to)).toBeGreaterThan(20);
    await expect(firstRow).toHaveAttribute('data-key-frames', '0 3');
    await expect.poll(() => picture(page)).not.toBe(bulged);
    await shoot(page, '61-dopesheet-moved');
    await page.keyboard.press('Control+z');
    await expect(firstRow).toHaveAttribute('data-key-frames', '0 2');
    await expect.poll(() => picture(page)).toBe(bulged);
    // a key dragged onto its track's next key stops a step before it (two keys on one frame are refused), not back where it began
    const rowId = (await firstRow.getAttribute('data-testid'))!;
    const start = await dopePoint(page, rowId, 0), onNext = await dopePoint(page, rowId, 48);
    await page.mouse.click(start.x, start.y);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(onNext.x, onNext.y, { steps: 6 });
    await page.mouse.up();
    await expect.poll(async () => (await firstRow.getAttribute('data-key-frames'))!.split(' ').map((t) => Math.round(Number(t) * 24))).toEqual([40, 48]);
    await page.keyboard.press('Control+z');
    await expect(firstRow).toHaveAttribute('data-key-frames', '0 2');

    // a box over the first three rows' keys at 0 s, then Delete: those tracks keep one key each
    const first = await dopePoint(page, (await firstRow.getAttribute('data-testid'))!, 0);
    await page.mouse.move(first.x - 8, first.y - 6);
    await page.mouse.down();
    await page.mouse.move(first.x + 8, first.y + 2 * 18 + 6, { steps: 4 });
    await page.mouse.up();
    await expect(page.getByTestId('dopesheet-count')).toContainText('3 selected');
    await page.getByTestId('dopesheet').press('Delete');
    await expect(page.getByTestId('dopesheet-count')).toContainText('64 rows, 125 keys');
    await expect(firstRow).toHaveAttribute('data-key-frames', '2');
    // copy a summary's keys and paste them at the playhead (frame 48 already has keys: replaced, so the count stays)
    const again = await dopePoint(page, group, 48);
    await page.mouse.click(again.x, again.y);
    await page.getByTestId('dopesheet').press('Control+c');
    await page.getByTestId('frame').fill('84');
    await page.getByTestId('frame').press('Enter');
    await page.getByTestId('dopesheet-paste').click();
    expect(await count(page)).toContain('64 rows, 189 keys');
    // Ctrl+wheel zooms in time about the pointer (the keys at 48 stay under it), Home shows the whole shot again
    const before = await page.getByTestId('dopesheet').getAttribute('data-px-per-sec');
    const under = await dopePoint(page, group, 48);
    await page.mouse.move(under.x, under.y);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -400);
    await page.keyboard.up('Control');
    await expect.poll(async () => Number(await page.getByTestId('dopesheet').getAttribute('data-px-per-sec'))).toBeGreaterThan(1.5 * Number(before));
    const zoomed = await dopePoint(page, group, 48);
    expect(Math.abs(zoomed.x - under.x)).toBeLessThan(3);
    await shoot(page, '61-dopesheet-zoomed');
    await page.getByTestId('dopesheet').press('Home');
    await expect(page.getByTestId('dopesheet')).toHaveAttribute('data-px-per-sec', before!);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('dopesheet-count')).toContainText('64 rows, 128 keys');
    // exported as a three.js AnimationClip, played back by AnimationMixer as the engine has it; and as CSV
    const [clip] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clip-tracks').click()]);
    expect(clip.suggestedFilename()).toMatch(/\.clip\.json$/);
    await expect(page.getByTestId('tracks-export-check')).toContainText('plays it as the engine');
    const [csv] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv-tracks').click()]);
    const rows = (await readFile((await csv.path())!, 'utf8')).trim().split('\n');
    // a header and a row a frame, 0 to 96: the time and 64 rows (the header's names are quoted: they hold commas)
    expect(rows).toHaveLength(98);
    expect(rows[1]!.split(',')).toHaveLength(65);
    expect(rows[0]).toContain('"Bulge point (0, 1, 0) x"');
  });
});

test.describe('graph editor', () => {
  test('drag a key and a handle (the auto key becomes aligned), set the interpolation, Delete takes the key not the deformer; undo', async ({ page }) => {
    await openMeshWorkspace(page, '/#/ffd');
    await page.getByTestId('stack-row-0').click();
    await page.getByTestId('tab-graph').click();
    await expect(page.getByTestId('graph-count')).toContainText('the first 16 of 64 curves');
    await expect(page.getByTestId('graph-legend')).toContainText('point (0, 1, 0) x');
    // keys of several curves may sit on one another: click where one is, and take the one on top
    const first = (await graphKeys(page))[1]!;
    // an unselected key under the pointer names itself in its curve's tooltip
    await page.mouse.move(first.x, first.y);
    await expect(page.locator('.graph-keys title', { hasText: 'at frame' })).toHaveCount(1);
    await page.mouse.click(first.x, first.y);
    const key = page.locator('.graph-key.selected');
    await expect(key).toHaveCount(1);
    const id = (await key.getAttribute('data-testid'))!;
    // the key as drawn, selected or not (the unselected keys have no element of their own)
    const drawn = async () => (await graphKeys(page)).find((k) => `graph-key-${k.trackId}-${k.keyId}` === id) ?? null;
    const before = (await drawn())!;
    expect(Math.abs(before.x - first.x) + Math.abs(before.y - first.y)).toBeLessThan(6);
    await expect(page.getByTestId('graph-handle-type')).toHaveValue('auto-clamped');
    // the key moved up by 30 px: its value changes, one undo step
    const at = await centerOf(page.getByTestId(id));
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x, at.y - 30, { steps: 4 });
    await page.mouse.up();
    await expect.poll(async () => (await drawn())!.y).toBeLessThan(before.y - 20);
    expect(Math.abs((await centerOf(key)).y - (await drawn())!.y)).toBeLessThan(1.5);
    // the in handle dragged: the key's handles become aligned
    const handle = page.getByTestId(`${id.replace('graph-key-', 'graph-handle-')}-in`);
    const h = await centerOf(handle);
    await page.mouse.move(h.x, h.y);
    await page.mouse.down();
    await page.mouse.move(h.x - 10, h.y + 25, { steps: 4 });
    await page.mouse.up();
    await expect(page.getByTestId('graph-handle-type')).toHaveValue('aligned');
    await page.getByTestId('graph-interpolation').selectOption('linear');
    await expect(page.getByTestId('graph-interpolation')).toHaveValue('linear');
    await page.getByTestId('graph').press('Delete');
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(2);
    await expect(page.getByTestId(id)).toHaveCount(0);
    expect(await drawn()).toBeNull();
    await shoot(page, '62-graph-editor');
    for (let i = 0; i < 4; i++) await page.keyboard.press('Control+z');
    await expect.poll(async () => (await drawn())?.y).toBeCloseTo(before.y, 0);
    // Ctrl+wheel zooms the time about the pointer: the key under it stays, keys far from it leave the view; Home shows all again
    // the keys whose centre is inside the plot (the others are clipped away)
    const inPlot = () => page.evaluate(() => {
      // the plot's viewport (its own attributes: a nested svg's box is its content's)
      const svg = document.querySelector('[data-testid=graph]')!, plot = svg.querySelector('.graph-plot') as SVGSVGElement;
      const left = svg.getBoundingClientRect().left + plot.x.baseVal.value, right = left + plot.width.baseVal.value;
      return [left, right] as const;
    }).then(async ([left, right]) => (await graphKeys(page)).filter((k) => k.x >= left && k.x <= right).length);
    const under = (await drawn())!;
    const shownBefore = await inPlot();
    await page.mouse.move(under.x, under.y);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -300);
    await page.keyboard.up('Control');
    await expect.poll(async () => Math.abs((await drawn())!.x - under.x)).toBeLessThan(3);
    // keys far in time left the view
    expect(await inPlot()).toBeLessThan(shownBefore);
    // the plain wheel zooms the values about the pointer: the key under it stays at its height
    await page.mouse.wheel(0, 300);
    await expect.poll(async () => Math.abs((await drawn())!.y - under.y)).toBeLessThan(3);
    await page.getByTestId('graph').press('Home');
    await expect.poll(async () => (await drawn())!.y).toBeCloseTo(before.y, 0);
  });
});
