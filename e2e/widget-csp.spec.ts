import { expect, test, type Locator, type Page } from '@playwright/test';
import { centerOf, drag, shoot } from './helpers';

/**
 * embed.html as a site would serve it: two editors and a player under a strict
 * Content-Security-Policy (no inline script or style, no eval). Every violation the page
 * reports is collected while the editors are used; none is allowed.
 */
const POLICY = "default-src 'self'; script-src 'self'; style-src 'self'";

type Violation = { directive: string; blocked: string; sample: string; source: string };

async function openUnderPolicy(page: Page): Promise<void> {
  await page.route('**/embed.html', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': POLICY } });
  });
  await page.addInitScript(() => {
    const violations: Violation[] = [];
    (window as unknown as { violations: Violation[] }).violations = violations;
    document.addEventListener('securitypolicyviolation', (event) => {
      violations.push({ directive: event.violatedDirective, blocked: event.blockedURI, sample: event.sample, source: `${event.sourceFile}:${event.lineNumber}` });
    }, true);
  });
  await page.goto('/embed.html');
  for (const id of ['first', 'second', 'player-host']) {
    await page.waitForFunction((testId) => {
      const canvas = document.querySelector(`[data-testid=${testId}]`)?.shadowRoot?.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null;
      return (canvas?.width ?? 0) > 100;
    }, id);
  }
}

const violations = (page: Page) => page.evaluate(() => (window as unknown as { violations: Violation[] }).violations);
const keys = (editor: Locator) => editor.evaluate((e: HTMLElementTagNameMap['inbetween-editor']) => Object.values(e.getProject()!.paths)[0]!.keys.length);

test('two editors and a player under a strict CSP: no violation while editing, each its own project and undo', async ({ page }) => {
  const errors: string[] = [];
  const refusals: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => /Content Security Policy/i.test(message.text()) && refusals.push(message.text()));
  await openUnderPolicy(page);
  expect((await page.request.get('/embed.html')).ok()).toBe(true);
  const first = page.getByTestId('first'), second = page.getByTestId('second'), player = page.getByTestId('player-host');
  // the second opened its own file: the helix, not the sample
  await expect(second.locator('.project-name')).toHaveValue(/helix/i);
  await expect(first.locator('.project-name')).toHaveValue('Sample flight');
  const [firstKeys, secondKeys] = [await keys(first), await keys(second)];

  // edit the first: drag a key, delete another, type a number, change a menu, switch tabs
  const key = await centerOf(first.getByTestId('key-xz-3'));
  await drag(page, key, { x: key.x + 25, y: key.y + 20 });
  await first.getByTestId('key-xz-1').click();
  await page.keyboard.press('Delete');
  await first.getByTestId('tick-count').fill('12');
  await first.getByTestId('tick-count').press('Enter');
  await first.getByTestId('curve-kind').selectOption('kochanek-bartels');
  await first.getByTestId('tab-rotation').click();
  await first.getByTestId('tab-camera').click();
  await expect.poll(() => keys(first)).toBe(firstKeys - 1);
  // edit the second: delete a key
  await second.getByTestId('key-xy-2').click(); // the front view: a helix seen from above is a circle of keys
  await page.keyboard.press('Delete');
  await expect.poll(() => keys(second)).toBe(secondKeys - 1);
  await expect(page.getByTestId('second-log')).toContainText('change 1');

  // Ctrl+Z undoes in the editor that has the keyboard only
  await first.locator('.topbar').click({ position: { x: 300, y: 10 } });
  await page.keyboard.press('Control+z'); // the curve kind
  await page.keyboard.press('Control+z'); // the deleted key
  await expect.poll(() => keys(first)).toBe(firstKeys);
  expect(await keys(second)).toBe(secondKeys - 1);
  await second.getByTestId('undo').click();
  await expect.poll(() => keys(second)).toBe(secondKeys);
  expect(await keys(first)).toBe(firstKeys);

  // the player plays, and edits nothing
  await player.scrollIntoViewIfNeeded();
  await player.getByTestId('play').click();
  await expect(player.getByTestId('time-readout')).not.toHaveText('0 s');
  await player.getByTestId('play').click();
  await expect(page.getByTestId('player-log')).toContainText('change 0 · input 0 · select 0 · time');
  await shoot(page, '09-widget-csp-player');
  await first.scrollIntoViewIfNeeded();
  await shoot(page, '09-widget-csp-editors');

  expect(await violations(page)).toEqual([]);
  expect(refusals).toEqual([]);
  expect(errors).toEqual([]);
  // the policy is in force: what it forbids is refused and reported
  await page.evaluate(() => document.head.append(Object.assign(document.createElement('style'), { textContent: 'body { color: red }' })));
  await expect.poll(async () => (await violations(page)).map((v) => v.directive)).toEqual(['style-src-elem']);
});
