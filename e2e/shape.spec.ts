import { expect, test } from '@playwright/test';
import { shoot, solidShown as shown, startSheets } from './helpers';

/**
 * The shape workspace (issue 12): the blob into the cube by radial rays, its counter, the
 * in-between changing with t, another method (the sphere merge: new vertices) undone in one
 * step, recursive sheets started in the worker and cancelled, and radial rays refused on the
 * mug in words with the project kept; the face's blend shapes, a weight moving it.
 */


test('two samples, a method, t scrubbed, undo; radial refused on the mug with the reason in words; a blend-shape weight', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/shape');
  await expect(page.getByTestId('solid-shape-0')).toHaveValue('blob');
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('cube');
  await expect.poll(() => shown(page).then((s) => s?.vertices ?? 0), { timeout: 15_000 }).toBe(2 + 24 * 48);
  // the counter: radial rays of 24 latitudes x 48 longitudes, and the originals
  await expect(page.getByTestId('solid-count-radial')).toContainText('1,154');
  await expect(page.getByTestId('solid-count-radial')).toContainText('2,304');

  // t (keyed: a typed value keys it at the playhead) moves the in-between
  const sumAt = async (t: string) => {
    await page.getByTestId('solid-t').fill(t);
    await page.getByTestId('solid-t').press('Enter');
    await expect.poll(() => shown(page).then((s) => s?.t.toFixed(2))).toBe(Number(t).toFixed(2));
    return (await shown(page))!.sum;
  };
  const low = await sumAt('0.1'), high = await sumAt('0.9');
  expect(Math.abs(high - low)).toBeGreaterThan(1);
  await shoot(page, '80-shape-radial');

  // the sphere merge of the same two: a working state, then more vertices, some new to the blob
  await page.getByTestId('solid-method-sphere').click();
  await expect(page.getByTestId('solid-method-sphere')).toHaveAttribute('aria-pressed', 'true', { timeout: 20_000 });
  await expect(page.getByTestId('solid-count-sphere')).toBeVisible();
  // the preview takes it at its next frame
  await expect.poll(() => shown(page).then((s) => s?.newVertices ?? 0)).toBeGreaterThan(0);
  expect((await shown(page))!.vertices).toBeGreaterThan(1154);
  await page.getByTestId('solid-correspondence').check();
  await shoot(page, '81-shape-sphere');
  await page.getByTestId('solid-correspondence').uncheck();
  // one undo step brings radial back
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-method-radial')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => s?.vertices)).toBe(1154);

  // recursive sheets run in a worker: the working bar, and Cancel keeps the project as it was
  // (at detail 3 the sheets of the blob and the cube take long enough to cancel)
  await startSheets(page);
  await expect(page.getByTestId('solid-progress')).toBeVisible();
  // the editor keeps answering meanwhile: the originals toggle takes effect while the work goes on
  await page.getByTestId('solid-side').uncheck();
  await expect(page.getByTestId('solid-side')).not.toBeChecked();
  // cancelled at once: sheets at detail 3 take only a few seconds on an idle machine (shapeJobs.spec shoots the working bar)
  await page.getByTestId('solid-cancel').click();
  await page.getByTestId('solid-side').check();
  await expect(page.getByTestId('solid-working')).toHaveCount(0);
  await expect(page.getByTestId('solid-method-radial')).toHaveAttribute('aria-pressed', 'true');
  expect((await shown(page))!.vertices).toBe(1154);

  // the mug is not star-shaped: radial rays refuse it, the cube stays
  await page.getByTestId('solid-shape-1').selectOption('mug');
  await expect(page.getByTestId('solid-refusal')).toContainText('Radial rays refused: shape 2 (Mug) has no kernel point', { timeout: 20_000 });
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('cube');
  expect((await shown(page))!.vertices).toBe(1154);
  await shoot(page, '82-shape-refused');

  // blend shapes: the face to the face, its smile weight (keyable) moves the in-between
  await page.getByTestId('solid-shape-0').selectOption('face');
  await expect(page.getByTestId('solid-weight-0')).toBeVisible({ timeout: 20_000 });
  await page.getByTestId('solid-shape-1').selectOption('face');
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('face', { timeout: 20_000 });
  await page.getByTestId('solid-method-blend').click();
  await expect(page.getByTestId('solid-method-blend')).toHaveAttribute('aria-pressed', 'true', { timeout: 20_000 });
  await expect.poll(() => shown(page).then((s) => s?.newVertices === 0 && s.vertices > 1154)).toBe(true);
  const still = (await shown(page))!.sum;
  await page.getByTestId('solid-weight-0').fill('1');
  await page.getByTestId('solid-weight-0').press('Enter');
  await expect.poll(() => shown(page).then((s) => Math.abs(s!.sum - still) > 1e-3)).toBe(true);
  expect(errors).toEqual([]);
});
