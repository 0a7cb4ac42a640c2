import { expect, test, type Page } from '@playwright/test';
import { settledPicture, shoot } from './helpers';

/** Drags a closed loop (an ellipse) in the shape view, centred at (fx, fy) of the view's size. */
async function drawLoop(page: Page, fx: number, fy: number, rx: number, ry: number, steps: number): Promise<void> {
  const box = (await page.getByTestId('shape-view').boundingBox())!;
  const cx = box.x + fx * box.width, cy = box.y + fy * box.height;
  await page.mouse.move(cx + rx, cy);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(cx + rx * Math.cos((2 * Math.PI * i) / steps), cy + ry * Math.sin((2 * Math.PI * i) / steps));
  await page.mouse.up();
}

async function toFrame(page: Page, frame: number): Promise<void> {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
}

test.describe('shape keys', () => {
  test('draw two outlines of different point counts at two times: the in-between plays, undo takes a key back', async ({ page }) => {
    await page.goto('/#/timeline');
    await expect(page.getByTestId('shape-status')).toContainText('5 key outlines');
    await page.getByTestId('new').click();
    await expect(page.getByTestId('shape-status')).toContainText('No shape yet');
    await page.keyboard.press('d');
    await expect(page.getByTestId('outline-tool')).toHaveAttribute('aria-pressed', 'true');
    await drawLoop(page, 0.3, 0.5, 40, 40, 24);
    await expect(page.getByTestId('shape-status')).toContainText('1 key outlines');
    await toFrame(page, 24);
    await drawLoop(page, 0.65, 0.4, 90, 30, 60);
    await expect(page.getByTestId('shape-status')).toContainText('2 key outlines');
    const at = async (frame: number) => { await toFrame(page, frame); return page.getByTestId('shape-now').getAttribute('d'); };
    const start = await at(0), middle = await at(12), end = await at(24);
    expect(middle).not.toBe(start);
    expect(middle).not.toBe(end);
    const preview = await settledPicture(page);
    await toFrame(page, 6);
    await expect.poll(() => settledPicture(page)).not.toBe(preview);
    await shoot(page, '65-shape-keys');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('shape-status')).toContainText('1 key outlines');
  });
});
