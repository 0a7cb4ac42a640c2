import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { openMeshWorkspace, picture, redPixel, settledPicture, shoot } from './helpers';

const openFfd = (page: Page) => openMeshWorkspace(page, '/#/ffd');

test.describe('ffd', () => {
  test('the sample bulges the tube with a keyed lattice, then bends it; selecting the lattice shows its points', async ({ page }) => {
    await openFfd(page);
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(2);
    const atRest = await picture(page);
    await page.getByTestId('frame').fill('48');
    await page.getByTestId('frame').press('Enter');
    await expect.poll(() => picture(page)).not.toBe(atRest);
    await page.getByTestId('stack-row-0').click();
    await expect(page.getByTestId('lattice-selection')).toContainText('No point selected');
    await shoot(page, '50-ffd-sample');
  });

  test('on a software WebGL the view plays at half resolution and stands still sharp again, the same picture as before', async ({ page }) => {
    await openFfd(page);
    const software = await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return /swiftshader|llvmpipe|software/i.test(info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '');
    });
    const size = () => page.getByTestId('preview-canvas').evaluate((c: HTMLCanvasElement) => [c.width, Math.floor(c.clientWidth * devicePixelRatio)]);
    const [full, css] = await size();
    expect(full).toBe(css);
    const still = await settledPicture(page);
    await page.getByTestId('play').click();
    // while it plays: half the pixels each way where the CPU draws WebGL, all of them on a GPU
    await expect.poll(async () => (await size())[0]).toBe(software ? Math.floor(css / 2) : css);
    await page.getByTestId('play').click();
    await expect.poll(async () => (await size())[0]).toBe(css);
    // back at the first frame, still: the multisampled picture it had
    await page.getByTestId('frame').fill('0');
    await page.getByTestId('frame').press('Enter');
    await expect.poll(() => settledPicture(page)).toBe(still);
  });

  test('select all, nudge, reset and undo; B and a box select points; the gizmo drags them, one undo step', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('stack-row-0').click();
    await page.getByRole('button', { name: 'All', exact: true }).click();
    await expect(page.getByTestId('lattice-selection')).toContainText('64 of 64 points selected');
    // the picked points drawn (the preview draws on the next frame) before the picture to come back to
    const start = await settledPicture(page);
    await page.getByTestId('lattice-nudge-x-plus').click();
    await expect.poll(() => picture(page)).not.toBe(start);
    await page.keyboard.press('Control+z');
    await expect.poll(() => picture(page)).toBe(start);

    await page.getByTestId('view-front').click();
    const canvas = (await page.getByTestId('preview-canvas').boundingBox())!;
    await page.getByRole('button', { name: 'None', exact: true }).click();
    await page.keyboard.press('b');
    await page.mouse.move(canvas.x + canvas.width / 2 - 200, canvas.y + 20);
    await page.mouse.down();
    await page.mouse.move(canvas.x + canvas.width / 2 + 200, canvas.y + canvas.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect(page.getByTestId('lattice-selection')).toContainText(/\d+ of 64 points selected/);
    const front = await settledPicture(page);
    await expect.poll(() => redPixel(page, 'preview-canvas')).not.toBeNull();
    const arrow = (await redPixel(page, 'preview-canvas'))!;
    await page.mouse.move(arrow.x, arrow.y);
    await page.mouse.down();
    await page.mouse.move(arrow.x + 60, arrow.y, { steps: 8 });
    await page.mouse.up();
    await expect.poll(() => picture(page)).not.toBe(front);
    await shoot(page, '51-ffd-dragged');
    await page.keyboard.press('Control+z');
    await expect.poll(() => picture(page)).toBe(front);
  });

  test('a new lattice on a plain mesh: l, m, n rebind it; fitting it again brings the points back', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('new').click();
    await page.getByTestId('add-deformer').selectOption('lattice');
    await expect(page.getByTestId('lattice-selection')).toContainText('No point selected');
    await page.getByTestId('lattice-l').fill('2');
    await page.getByTestId('lattice-l').press('Enter');
    await expect(page.getByTestId('deformer-inspector')).toContainText('48 points');
    await page.getByTestId('lattice-fit').click();
    await expect(page.getByTestId('lattice-outside')).toHaveCount(0);
  });

  test('a cylindrical lattice: the twist sample opens and shows its rings; a new one moves the mesh when its points move', async ({ page }) => {
    await openFfd(page);
    const file = await readFile('public/samples/cylindrical-twist.inbetween.json');
    await page.getByTestId('open-file').setInputFiles({ name: 'cylindrical-twist.inbetween.json', mimeType: 'application/json', buffer: file });
    await expect(page.getByTestId('notice')).toContainText('Opened cylindrical-twist');
    await page.getByTestId('stack-row-0').click();
    await expect(page.getByTestId('deformer-inspector')).toContainText('36 points');
    await shoot(page, '52-ffd-cylindrical-twist');
    await page.getByTestId('new').click();
    await page.getByTestId('add-deformer').selectOption('cylinder');
    await page.getByRole('button', { name: 'All', exact: true }).click();
    const start = await picture(page);
    await page.getByTestId('lattice-nudge-z-plus').click();
    await expect.poll(() => picture(page)).not.toBe(start);
  });

  test('the exo-muscular hinge: its keyed angle bends the tube to 150 degrees over the shot, and the angle can be typed', async ({ page }) => {
    await openFfd(page);
    const file = await readFile('public/samples/hinge.inbetween.json');
    await page.getByTestId('open-file').setInputFiles({ name: 'hinge.inbetween.json', mimeType: 'application/json', buffer: file });
    await expect(page.getByTestId('notice')).toContainText('Opened hinge');
    const straight = await picture(page);
    await page.keyboard.press('End');
    await expect.poll(() => picture(page)).not.toBe(straight);
    await page.getByTestId('stack-row-0').click();
    await expect(page.getByTestId('deformer-angleDeg')).toHaveValue('150');
    await expect(page.getByTestId('key-angleDeg')).toHaveAttribute('data-state', 'key');
    await shoot(page, '53-ffd-hinge-150');
    await page.getByTestId('deformer-angleDeg').fill('200');
    await page.getByTestId('deformer-angleDeg').press('Enter');
    // kept within 0 to 180
    await expect(page.getByTestId('deformer-angleDeg')).toHaveValue('180');
  });

  test('a second lattice nested in the bulge: the stack says so, its points move the mesh through its parent, undo takes it out again', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('add-deformer').selectOption('lattice');
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(3);
    await page.getByTestId('lattice-parent').selectOption({ label: 'Bulge' });
    // the child moves just before its parent, and says where it is nested
    await expect(page.getByTestId('stack-row-0')).toContainText('in Bulge');
    await page.getByTestId('frame').fill('48');
    await page.getByTestId('frame').press('Enter');
    await page.getByRole('button', { name: 'All', exact: true }).click();
    const before = await picture(page);
    await page.getByTestId('lattice-nudge-x-plus').click();
    await expect.poll(() => picture(page)).not.toBe(before);
    await shoot(page, '54-ffd-nested');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('stack-row-0')).not.toContainText('in Bulge');
  });
});
