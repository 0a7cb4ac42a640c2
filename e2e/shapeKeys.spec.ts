import { expect, test } from '@playwright/test';
import { openShapeWorkspace, shoot, solidShown as shown } from './helpers';

/**
 * The shape workspace's key shapes and placements (issue 12): three key shapes with a key time,
 * the curve through them, a move and a removal, each undone in one step; a center typed for the
 * rays (one the shape is not star-shaped from refused in words), an axis and orientation typed
 * for the slices.
 */

test('three key shapes: added, a key time typed (a refused one said in words), the curve, moved, removed, each one undo step', async ({ page }) => {
  const errors = await openShapeWorkspace(page);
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

test('a center typed for the rays (one the shape is not star-shaped from refused in words, the project kept), an axis typed for the slices', async ({ page }) => {
  const errors = await openShapeWorkspace(page);
  await expect(page.getByTestId('solid-center-auto-1-is')).toHaveText('automatic');
  // t 0.5 (keyed at 0 s): the in-between half the cube's
  await page.getByTestId('solid-t').fill('0.5');
  await page.getByTestId('solid-t').press('Enter');
  await expect.poll(() => shown(page).then((s) => s?.t)).toBe(0.5);
  const automatic = (await shown(page))!.sum;
  // outside the cube: no ray from there crosses it once
  await page.getByTestId('solid-center-1-x').fill('5');
  await page.getByTestId('solid-center-1-x').press('Enter');
  await expect(page.getByTestId('solid-refusal')).toContainText('Radial rays refused: shape 2 (Cube)', { timeout: 20_000 });
  await expect(page.getByTestId('solid-center-auto-1-is')).toBeVisible();
  expect((await shown(page))!.sum).toBe(automatic);
  // inside, off the middle: taken, the rays start there
  await page.getByTestId('solid-center-1-x').fill('0.3');
  await page.getByTestId('solid-center-1-x').press('Enter');
  await expect(page.getByTestId('solid-center-auto-1')).toBeVisible({ timeout: 20_000 });
  await expect(page.getByTestId('solid-refusal')).toHaveCount(0);
  await expect.poll(() => shown(page).then((s) => Math.abs(s!.sum - automatic) > 1e-3)).toBe(true);
  await page.getByTestId('solid-correspondence').check();
  await shoot(page, '87-shape-center');
  await page.getByTestId('solid-correspondence').uncheck();
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-center-auto-1-is')).toBeVisible();
  await expect.poll(() => shown(page).then((s) => s?.sum), { timeout: 20_000 }).toBe(automatic);

  // the vase and the cube by axial slices: the vase's axis shortened, its orientation set
  await page.getByTestId('solid-method-axial').click();
  await expect(page.getByTestId('solid-method-axial')).toHaveAttribute('aria-pressed', 'true', { timeout: 20_000 });
  await page.getByTestId('solid-shape-0').selectOption('vase');
  await expect(page.getByTestId('solid-shape-0')).toHaveValue('vase', { timeout: 20_000 });
  await expect(page.getByTestId('solid-refusal')).toHaveCount(0);
  await expect(page.getByTestId('solid-axis-end-0-y')).toHaveValue('2.95');
  const before = (await shown(page))!.sum;
  await page.getByTestId('solid-axis-end-0-y').fill('2');
  await page.getByTestId('solid-axis-end-0-y').press('Enter');
  await expect(page.getByTestId('solid-axis-auto-0')).toBeVisible({ timeout: 20_000 });
  await expect.poll(() => shown(page).then((s) => Math.abs(s!.sum - before) > 1e-3)).toBe(true);
  await page.getByTestId('solid-orientation-set-0').click();
  await expect(page.getByTestId('solid-orientation-0-z')).toBeVisible({ timeout: 20_000 });
  await page.getByTestId('solid-orientation-0-x').fill('0');
  await page.getByTestId('solid-orientation-0-x').press('Enter');
  await expect(page.getByTestId('solid-refusal')).toHaveText('shape 1 orientation must not be the zero vector');
  await expect(page.getByTestId('solid-orientation-0-x')).toHaveValue('1');
  // toward +z: ray 0 turns a quarter round, the in-between with it
  const along = (await shown(page))!.sum;
  await page.getByTestId('solid-orientation-0-z').fill('1');
  await page.getByTestId('solid-orientation-0-z').press('Enter');
  await page.getByTestId('solid-orientation-0-x').fill('0');
  await page.getByTestId('solid-orientation-0-x').press('Enter');
  await expect(page.getByTestId('solid-orientation-0-x')).toHaveValue('0', { timeout: 20_000 });
  await expect(page.getByTestId('solid-refusal')).toHaveCount(0);
  await expect.poll(() => shown(page).then((s) => s && Math.abs(s.sum - along) > 1e-3)).toBe(true);
  await shoot(page, '88-shape-axis');
  expect(errors).toEqual([]);
});
