import { readFile } from 'node:fs/promises';
import { expect, test } from '@playwright/test';
import { evaluateProject, parseProject } from '../src/document/index';
import { centerOf, keyCount, openEditor, pathSignature, shoot } from './helpers';

test.describe('shell', () => {
  test('Escape during a key drag puts the key back and leaves no undo step', async ({ page }) => {
    await openEditor(page);
    const before = await pathSignature(page);
    const key = await centerOf(page.getByTestId('key-xz-2'));
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    await page.mouse.move(key.x + 40, key.y + 30, { steps: 5 });
    await page.mouse.move(key.x + 80, key.y + 50, { steps: 5 });
    await expect.poll(() => pathSignature(page)).not.toBe(before);
    await page.keyboard.press('Escape');
    await expect.poll(() => pathSignature(page)).toBe(before);
    // the pointer goes on moving and is released: the drag is over, nothing moves again
    await page.mouse.move(key.x + 120, key.y + 60, { steps: 3 });
    await page.mouse.up();
    expect(await pathSignature(page)).toBe(before);
    await expect(page.getByTestId('undo')).toBeDisabled();
    // the key is still selected (Escape cancelled the drag, not the selection)
    await expect(page.getByTestId('key-inspector')).toContainText('Key 3');
    // a second Escape clears the selection, as before
    await page.keyboard.press('Escape');
    await expect(page.getByTestId('key-inspector')).toContainText('Click a key to edit it');
  });

  test('Escape during a speed-key drag puts the key back too', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-distance-time').click();
    const curve = await page.getByTestId('distance-curve').getAttribute('d');
    const key = await centerOf(page.getByTestId('distance-key-1'));
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    await page.mouse.move(key.x + 30, key.y - 40, { steps: 6 });
    await expect(page.getByTestId('distance-curve')).not.toHaveAttribute('d', curve!);
    await page.keyboard.press('Escape');
    await page.mouse.up();
    await expect(page.getByTestId('distance-curve')).toHaveAttribute('d', curve!);
    // switching the mode was the one undo step
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('ease-preset')).toBeVisible();
    await expect(page.getByTestId('undo')).toBeDisabled();
  });

  test('the gallery shows a card per technique, each opening its demo', async ({ page }) => {
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto('/');
    const cards = page.locator('[data-testid^=card-]');
    await expect(cards).toHaveCount(11);
    for (const card of await cards.all()) await expect(card.locator('svg path').first()).toHaveAttribute('d', /M.*L/);
    await shoot(page, '30-gallery');
    await page.getByTestId('card-rotation').click();
    await expect(page.getByTestId('tab-rotation')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByTestId('sphere-path')).toHaveAttribute('d', /M/);
    await page.getByRole('link', { name: 'inbetween' }).click();
    await expect(cards).toHaveCount(11);
    await page.getByTestId('card-camera').click();
    // the camera card opens the helix demo, as one undoable step
    await expect(page.getByTestId('tab-camera')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByTestId('demo-about')).toContainText('helix');
    expect(await keyCount(page)).toBe(25);
    await expect(page).toHaveURL(/#\/path\?tab=camera$/);
    await page.keyboard.press('Control+z');
    await expect.poll(() => keyCount(page)).toBe(6);
    await page.getByRole('link', { name: 'inbetween' }).click();
    await page.getByTestId('card-arc-length').click();
    // the arc-length card opens the six methods side by side
    await expect(page.getByTestId('arc-length-methods')).toHaveAttribute('open', '');
    await expect(page.getByTestId('arc-length-methods').locator('tbody tr')).toHaveCount(6);
    await page.getByRole('link', { name: 'inbetween' }).click();
    await page.getByTestId('card-speed').click();
    await expect(page.getByTestId('tab-speed')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByTestId('distance-curve')).toHaveAttribute('d', /M.*L/);
    await page.getByRole('link', { name: 'inbetween' }).click();
    await page.getByTestId('card-deform').click();
    // the deformers' own workspace, on its own sample
    await expect(page).toHaveURL(/#\/deform$/);
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(3);
    expect(errors).toEqual([]);
  });

  test('a project file evaluated in Node gives what the browser shows at the same time', async ({ page }) => {
    const text = await readFile(new URL('../public/samples/demo-road.inbetween.json', import.meta.url), 'utf8');
    const parsed = parseProject(text);
    if (!parsed.ok) throw new Error(parsed.error);
    const evaluated = evaluateProject(parsed.project);
    await openEditor(page);
    await page.getByTestId('open-file').setInputFiles({ name: 'road.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await expect(page.getByTestId('notice')).toContainText('Opened road.json');
    await page.getByTestId('tab-camera').click();
    for (const frame of [0, 37, 120, 240]) {
      await page.getByTestId('frame').fill(String(frame));
      await page.getByTestId('frame').press('Enter');
      const shown = (await page.getByTestId('camera-readout').textContent())!;
      const sample = evaluated.sampleAt(frame / parsed.project.fps);
      const pose = sample.cameras.camera!.pose!;
      // the readout rounds to 2 decimals: position is the pose's column 3, up its column 1
      const numbers = (label: string) => new RegExp(`${label} \\(([^)]+)\\)`).exec(shown)![1]!.split(',').map(Number);
      numbers('position').forEach((x, d) => expect(Math.abs(x - pose[12 + d]!), `frame ${frame} position ${d}`).toBeLessThanOrEqual(0.0051));
      numbers('up').forEach((x, d) => expect(Math.abs(x - pose[4 + d]!), `frame ${frame} up ${d}`).toBeLessThanOrEqual(0.0051));
    }
  });
});
