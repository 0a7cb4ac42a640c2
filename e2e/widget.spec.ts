import { expect, test } from '@playwright/test';
import { centerOf, drag, shoot } from './helpers';

test.describe('widget', () => {
  test('<inbetween-editor> runs inside a host page and reports changes', async ({ page }) => {
    await page.goto('/widget.html');
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
    const key = await centerOf(page.getByTestId('key-xz-3'));
    await drag(page, key, { x: key.x + 30, y: key.y + 30 });
    await expect(page.getByTestId('host-changes')).toContainText('the path has 6 keys');
    await page.keyboard.press('Delete');
    await expect(page.getByTestId('host-changes')).toContainText('the path has 5 keys');
    await shoot(page, '09-widget-in-host-page');
  });
});
