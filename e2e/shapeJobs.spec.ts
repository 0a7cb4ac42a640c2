import { expect, test, type Page } from '@playwright/test';

/**
 * The shape workspace's jobs and files (issue 12): an edit of t while the worker makes a
 * correspondence survives the job's end.
 */

type Shown = { vertices: number; triangles: number; newVertices: number; sum: number; t: number };
const shown = (page: Page) => page.evaluate(() => (globalThis as unknown as { inbetweenSolidShown?: () => Shown | null }).inbetweenSolidShown?.() ?? null);

test('t typed while recursive sheets are being made is still t when they arrive', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/shape');
  await expect.poll(() => shown(page).then((s) => s?.vertices ?? 0), { timeout: 15_000 }).toBe(1154);
  // sheets of the blob and the cube take a second or more in the worker
  await page.getByTestId('solid-method-sheets').click();
  await expect(page.getByTestId('solid-working')).toBeVisible();
  await page.getByTestId('solid-t').fill('0.2');
  await page.getByTestId('solid-t').press('Enter');
  // typed while the job runs: the job has not ended yet
  await expect(page.getByTestId('solid-working')).toBeVisible();
  await expect(page.getByTestId('solid-working')).toHaveCount(0, { timeout: 30_000 });
  await expect(page.getByTestId('solid-method-sheets')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => s && s.vertices > 1154 && s.t.toFixed(3))).toBe('0.200');
  // one undo takes the method back, t stays as typed
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-method-radial')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => s && s.vertices === 1154 && s.t.toFixed(3))).toBe('0.200');
  expect(errors).toEqual([]);
});
