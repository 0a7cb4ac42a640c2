import { expect, test, type Page } from '@playwright/test';
import { picture, shoot } from './helpers';

/** Opens `#/path-tools` on its sample (the plane over the terrain) and waits for the preview. */
async function openPathTools(page: Page): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/path-tools');
  await expect(page.getByTestId('surface-sample')).toBeVisible();
  await page.waitForFunction(() => (document.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null)?.width! > 100);
  await page.waitForTimeout(300);
  return errors;
}

/**
 * Where the surface under the preview's centre ends to the left and to the right along a row
 * (the background is dark, the grid only thin lines), in page coordinates; `edge` is the
 * canvas's right end.
 */
async function surfaceSpan(page: Page): Promise<{ centre: { x: number; y: number }; left: number; right: number; edge: number }> {
  const canvas = page.getByTestId('preview-canvas');
  const box = (await canvas.boundingBox())!;
  const [left, right] = await canvas.evaluate((element: HTMLCanvasElement) => {
    const copy = document.createElement('canvas');
    copy.width = element.clientWidth;
    copy.height = element.clientHeight;
    const context = copy.getContext('2d')!;
    context.drawImage(element, 0, 0, copy.width, copy.height);
    // a row just under the centre, off the axis line drawn through it
    const { data } = context.getImageData(0, Math.floor(copy.height / 2) + 6, copy.width, 1);
    const lit = (x: number) => data[4 * x]! + data[4 * x + 1]! + data[4 * x + 2]! > 150;
    let l = Math.floor(copy.width / 2), r = l;
    while (l > 0 && lit(l - 1)) l--;
    while (r < copy.width - 1 && lit(r + 1)) r++;
    return [l, r];
  });
  return { centre: { x: box.x + box.width / 2, y: box.y + box.height / 2 }, left: box.x + left, right: box.x + right, edge: box.x + box.width };
}

/**
 * surfaceSpan once the view has settled after Frame: the same span on two reads 150 ms apart
 * (on a loaded machine the framed view can land after a fixed wait, and a span read off the
 * view before it sends the test's clicks off the surface, or off the canvas).
 */
async function settledSpan(page: Page): Promise<Awaited<ReturnType<typeof surfaceSpan>>> {
  let last = await surfaceSpan(page);
  for (let tries = 0; tries < 40; tries++) {
    await page.waitForTimeout(150);
    const now = await surfaceSpan(page);
    if (now.left === last.left && now.right === last.right) return now;
    last = now;
  }
  return last;
}

async function click(page: Page, at: { x: number; y: number }): Promise<void> {
  await page.mouse.click(at.x, at.y);
}

test.describe('path tools', () => {
  test('on the sphere: two vertices give the path across; used as the motion path, the plane rides it on play; undo', async ({ page }) => {
    const errors = await openPathTools(page);
    await shoot(page, '60-path-tools-sample');
    // an empty flight, then the sphere alone, seen from the top and framed on it
    await page.getByTestId('new').click();
    await page.getByTestId('surface-sample').selectOption('sphere');
    await page.getByTestId('view-top').click();
    await page.getByTestId('preview-frame').click();
    const { centre, right, edge } = await settledSpan(page);
    const radius = right - centre.x;
    expect(radius).toBeGreaterThan(40);
    // a miss first: the status says so and nothing is picked
    await page.keyboard.press('a');
    // past the sphere, still on the canvas
    await click(page, { x: Math.min(centre.x + 3 * radius, (right + edge) / 2), y: centre.y });
    await expect(page.getByTestId('surface-status')).toContainText('missed the surface');
    await click(page, { x: centre.x - 0.6 * radius, y: centre.y });
    await expect(page.getByTestId('surface-instruction')).toContainText(/vertex \d+ picked/);
    // the same vertex again is refused, the first stays picked
    await click(page, { x: centre.x - 0.6 * radius, y: centre.y });
    await expect(page.getByTestId('surface-status')).toContainText('two different ones');
    await click(page, { x: centre.x + 0.7 * radius, y: centre.y + 0.3 * radius });
    await expect(page.getByTestId('surface-status')).toContainText(/Path across from vertex \d+ to vertex \d+: [\d.]+ units long, \d+ points/);
    await page.getByTestId('view-perspective').click();
    await page.getByTestId('preview-frame').click();
    await shoot(page, '61-path-tools-sphere-across');

    await page.getByTestId('surface-use').click();
    await expect(page.getByTestId('notice')).toContainText(/rides the path across: \d+ Catmull-Rom keys/);
    const frames: string[] = [];
    for (const frame of ['0', '40', '80']) {
      await page.getByTestId('frame').fill(frame);
      await page.getByTestId('frame').press('Enter');
      await page.waitForTimeout(150);
      frames.push(await picture(page));
    }
    expect(new Set(frames).size).toBe(3);
    await shoot(page, '62-path-tools-sphere-riding');
    // and on play: the picture moves on by itself
    await page.getByTestId('frame').fill('0');
    await page.getByTestId('frame').press('Enter');
    const still = await picture(page);
    await page.getByTestId('play').click();
    await expect.poll(() => picture(page)).not.toBe(still);
    await page.getByTestId('play').click();
    await expect(page.getByTestId('tab-rotation')).toContainText(/Rotation \([1-9]\d* keys?\)/);
    // one undo step takes the path keys and the orientation keys back
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('tab-rotation')).toContainText('Rotation (0 keys)');
    await expect(page.getByTestId('path-length')).toHaveCount(0);
    expect(errors).toEqual([]);
  });

  test('on the terrain: drop a ball, it rolls downhill; use it as the motion path; undo puts the flight back', async ({ page }) => {
    const errors = await openPathTools(page);
    await page.getByTestId('view-top').click();
    await page.getByTestId('preview-frame').click();
    const { centre, left, right } = await settledSpan(page);
    // the terrain is 10 units across, centred; from the top x runs right and z down the canvas
    const unitPx = (right - left) / 10;
    expect(unitPx).toBeGreaterThan(20);
    await page.keyboard.press('o');
    await expect(page.getByTestId('surface-hint')).toContainText('Drop a ball');
    // on the hill at the back right (its top at x 2.8, z -2.6), a little down its valley side
    await click(page, { x: centre.x + 2.5 * unitPx, y: centre.y - 2.1 * unitPx });
    await expect(page.getByTestId('surface-status')).toContainText(/Downhill from \([-\d., ]+\): [\d.]+ units long, \d+ points/);
    await page.getByTestId('view-perspective').click();
    await page.getByTestId('preview-frame').click();
    await shoot(page, '63-path-tools-terrain-ball');
    const flown = await page.getByTestId('path-length').textContent();
    await page.getByTestId('surface-use').click();
    await expect(page.getByTestId('notice')).toContainText(/rides the downhill path/);
    await expect(page.getByTestId('path-length')).not.toHaveText(flown!);
    await page.getByTestId('frame').fill('72');
    await page.getByTestId('frame').press('Enter');
    await shoot(page, '64-path-tools-terrain-riding');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('path-length')).toHaveText(flown!);
    await expect(page.getByTestId('tab-rotation')).toContainText('Rotation (0 keys)');
    expect(errors).toEqual([]);
  });
});
