import { expect, test } from '@playwright/test';
import { centerOf, drag, shoot } from './helpers';

test.describe('widget', () => {
  test('<inbetween-editor> runs inside a host page and reports changes', async ({ page }) => {
    await page.goto('/widget.html');
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
    const key = await centerOf(page.getByTestId('key-xz-3'));
    await drag(page, key, { x: key.x + 30, y: key.y + 30 });
    // one drag, one change event (the live steps are 'input' events)
    await expect(page.getByTestId('host-changes')).toHaveText('1 change(s); the path has 6 keys.');
    await page.keyboard.press('Delete');
    await expect(page.getByTestId('host-changes')).toHaveText('2 change(s); the path has 5 keys.');
    await shoot(page, '09-widget-in-host-page');
    // a click on the host page gives the keyboard back to it: Ctrl+Z no longer undoes in the editor
    await page.getByRole('heading', { name: /host page/ }).click();
    await page.keyboard.press('Control+z');
    await page.waitForTimeout(200);
    await expect(page.getByTestId('host-changes')).toHaveText('2 change(s); the path has 5 keys.');
  });
});
