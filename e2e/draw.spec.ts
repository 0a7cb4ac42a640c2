import { expect, test, type Page } from '@playwright/test';
import { keyCount, openEditor, picture, shoot } from './helpers';

/** Drags a wobbly line across the Top view: a slow wave with the hand's jitter on it. */
async function drawWobbly(page: Page): Promise<void> {
  const box = (await page.getByTestId('path-view-xz').boundingBox())!;
  const x0 = box.x + 40, y0 = box.y + box.height / 2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= 80; i++) {
    await page.mouse.move(x0 + (i / 80) * (box.width - 80), y0 + 45 * Math.sin(i / 13) + 5 * Math.sin(i * 2.7) + 4 * Math.cos(i * 5.3));
  }
  await page.mouse.up();
}

const number = async (page: Page, testId: string) => Number(await page.getByTestId(testId).textContent());

test.describe('draw and smooth', () => {
  test('draw a wobbly path: smoothing takes out wiggles, a few keys are fitted, more passes take out more, undo brings the keys back', async ({ page }) => {
    await openEditor(page);
    const keysBefore = await keyCount(page);
    await page.keyboard.press('d');
    await expect(page.getByTestId('draw-toggle')).toHaveAttribute('aria-pressed', 'true');
    await drawWobbly(page);
    // the drawing became the path, the tool went down, the Smooth tab shows what came of it
    await expect(page.getByTestId('tab-smooth')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByTestId('draw-toggle')).toHaveAttribute('aria-pressed', 'false');
    const raw = await number(page, 'wiggles-raw'), smoothed = await number(page, 'wiggles-smoothed'), keys = await number(page, 'fitted-keys');
    expect(smoothed).toBeLessThan(raw);
    expect(keys).toBeGreaterThanOrEqual(2);
    expect(keys).toBeLessThan(30);
    await expect.poll(() => keyCount(page)).toBe(keys);
    await shoot(page, '60-draw-smoothed');
    await page.getByTestId('smooth-iterations').fill('30');
    await page.getByTestId('smooth-iterations').press('Enter');
    await expect.poll(() => number(page, 'wiggles-smoothed')).toBeLessThan(smoothed);
    // a bad value is refused in words and changes nothing
    await page.getByTestId('smooth-tolerance').fill('-1');
    await page.getByTestId('smooth-tolerance').press('Enter');
    await expect(page.getByTestId('notice')).toContainText('tolerance');
    await page.getByTestId('smooth-method').selectOption('convolution');
    await expect(page.getByTestId('smooth-kernel')).toBeVisible();
    await expect(page.getByTestId('smooth-summary')).toContainText('keys within');
    // undo: the passes, then the drawing itself (the sample's keys are back)
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('smooth-iterations')).toHaveValue('4');
    await page.keyboard.press('Control+z');
    await expect.poll(() => keyCount(page)).toBe(keysBefore);
    await expect(page.locator('.smooth-panel')).toContainText('No drawn path yet');
  });

  test('the speed can come from the drawing: keys get times and the plane moves by them', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('draw-toggle').click();
    await drawWobbly(page);
    await page.getByTestId('frame').fill('24');
    await page.getByTestId('frame').press('Enter');
    const byEase = await picture(page);
    await page.getByTestId('smooth-speed').check();
    // drawn at the pointer's own pace, the plane is elsewhere a second in
    await expect.poll(() => picture(page)).not.toBe(byEase);
    await page.getByTestId('tab-speed').click();
    await expect(page.getByTestId('timing-mode-key-times')).toHaveAttribute('aria-selected', 'true');
  });
});
