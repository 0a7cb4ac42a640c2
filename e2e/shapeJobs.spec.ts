import { expect, test, type Page } from '@playwright/test';
import { shoot } from './helpers';

/**
 * The shape workspace's key shapes, jobs and files (issue 12): an edit of t while the worker
 * makes a correspondence survives the job's end; three key shapes with a key time, the curve
 * through them, a move and a removal, each undone in one step.
 */

type Shown = { vertices: number; triangles: number; newVertices: number; sum: number; t: number; keys: number; originals: number };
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

test('three key shapes: added, a key time typed (a refused one said in words), the curve, moved, removed, each one undo step', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto('/#/shape');
  await expect.poll(() => shown(page).then((s) => s?.keys ?? 0), { timeout: 15_000 }).toBe(2);
  await page.getByTestId('solid-add').click();
  await expect(page.getByTestId('solid-shape-2')).toHaveValue('sphere', { timeout: 20_000 });
  await expect.poll(() => shown(page).then((s) => s && `${s.keys} ${s.originals}`)).toBe('3 3');
  await expect(page.getByTestId('solid-key-time-1')).toHaveValue('0.5');
  await page.getByTestId('solid-shape-2').selectOption('bent-tube');
  await expect(page.getByTestId('solid-shape-2')).toHaveValue('bent-tube', { timeout: 20_000 });
  // t typed (keyed at the playhead: 0 s)
  const sumAt = async (t: string) => {
    await page.getByTestId('solid-t').fill(t);
    await page.getByTestId('solid-t').press('Enter');
    await expect.poll(() => shown(page).then((s) => s?.t.toFixed(3))).toBe(Number(t).toFixed(3));
    return (await shown(page))!.sum;
  };
  // shape 2 at t = 0.25: the in-between there is shape 2's, whatever the curve; between the keys the curve bends it
  await page.getByTestId('solid-key-time-1').fill('0.25');
  await page.getByTestId('solid-key-time-1').press('Enter');
  await expect(page.getByTestId('solid-key-auto-1')).toBeVisible();
  const atKey = await sumAt('0.25'), between = await sumAt('0.6');
  await page.getByTestId('solid-temporal-linear').click();
  await expect(page.getByTestId('solid-temporal-linear')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => Math.abs(s!.sum - between) > 1e-3)).toBe(true);
  expect(Math.abs((await sumAt('0.25')) - atKey)).toBeLessThan(1e-6);
  await shoot(page, '84-shape-three-keys');
  // shape 3 before shape 2's key time: refused at the field in words, the key time kept
  await page.getByTestId('solid-key-time-2').fill('0.1');
  await page.getByTestId('solid-key-time-2').press('Enter');
  await expect(page.getByRole('alert').filter({ hasText: "shape 3's key time (0.1) must come after shape 2's (0.25)" })).toBeVisible();
  await expect(page.getByTestId('solid-key-time-2')).toHaveValue('1');
  // one undo a step: t, the curve, t twice, the key time
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-temporal-catmull-rom')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-key-time-1')).toHaveValue('0.25');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-key-time-1')).toHaveValue('0.5');
  // the bent tube moved second, then removed
  await page.getByTestId('solid-shape-up-2').click();
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('bent-tube', { timeout: 20_000 });
  await expect(page.getByTestId('solid-shape-2')).toHaveValue('cube');
  await page.getByTestId('solid-shape-remove-1').click();
  await expect(page.getByTestId('solid-shape-row-2')).toHaveCount(0, { timeout: 20_000 });
  await expect.poll(() => shown(page).then((s) => s && `${s.keys} ${s.originals}`)).toBe('2 2');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('bent-tube');
  await expect.poll(() => shown(page).then((s) => s?.keys)).toBe(3);
  // the sphere merge takes a pair: refused in words with three, the project kept
  await page.getByTestId('solid-method-sphere').click();
  await expect(page.getByTestId('solid-refusal')).toContainText('must hold exactly two shapes for the sphere method');
  await expect(page.getByTestId('solid-method-radial')).toHaveAttribute('aria-pressed', 'true');
  expect(errors).toEqual([]);
});
