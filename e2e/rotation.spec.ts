import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { canvasImage, centerOf, openEditor, redPixel, shoot, waitForSave } from './helpers';



/** Turns the plane with the gizmo: a drag that starts on its red ring. */
async function dragGizmoRing(page: Page): Promise<void> {
  await expect.poll(() => redPixel(page, 'preview-canvas')).not.toBeNull();
  const ring = (await redPixel(page, 'preview-canvas'))!;
  await page.mouse.move(ring.x, ring.y);
  await page.mouse.down();
  await page.mouse.move(ring.x + 28, ring.y + 30, { steps: 8 });
  await page.mouse.up();
}

test.describe('rotation', () => {
  test('a shorter duration says which keys it leaves unreached; a fractional frame rate is shown as typed', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('duration').fill('2');
    await page.getByTestId('duration').press('Enter');
    await page.getByTestId('fps').fill('23.976');
    await page.getByTestId('fps').press('Enter');
    await expect(page.getByTestId('fps')).toHaveValue('23.976');
    await page.getByTestId('tab-rotation').click();
    // the sample keys sit at 0, 1.4, 2.7 and 4 s
    await expect(page.getByTestId('keys-after-end')).toContainText('2 keys lie after the end (2 s) and are not reached');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('keys-after-end')).toHaveCount(0);
  });

  test('a key\'s time is kept a frame from its neighbours and says so; a zero axis is refused with a message', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    await page.getByTestId('rotation-key-1').click();
    // key 2 of 0, 1.4, 2.7, 4 s at 24 fps: between 0.042 and 2.658 s
    await page.getByTestId('rotation-key-time').fill('-1');
    await page.getByTestId('rotation-key-time').press('Enter');
    await expect(page.getByRole('status').filter({ hasText: 'kept within 0.042 to 2.658' })).toBeVisible();
    await expect(page.getByTestId('rotation-key-time')).toHaveValue('0.042');
    for (const d of ['x', 'y', 'z']) {
      await page.getByTestId(`axis-${d}`).fill('0');
      await page.getByTestId(`axis-${d}`).press('Enter');
    }
    await expect(page.getByTestId('axis-refusal')).toContainText('cannot be (0, 0, 0)');
  });

  test('typed Euler and axis-angle values reshape the sphere path and the angular speed', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    await expect(page.getByTestId('sphere-path')).toHaveAttribute('d', /M.*L/);
    const sphere = await page.getByTestId('sphere-path').getAttribute('d');
    const speed = await page.getByTestId('angular-speed').getAttribute('d');

    await page.getByTestId('rotation-key-1').click();
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 2');
    const yaw = page.getByTestId('euler-y');
    await yaw.fill('120');
    await yaw.press('Enter');
    await expect(page.getByTestId('sphere-path')).not.toHaveAttribute('d', sphere!);
    await expect(page.getByTestId('euler-y')).toHaveValue('120');

    await page.getByTestId('rotation-key-2').click();
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 3');
    const angle = page.getByTestId('axis-angle');
    await angle.fill('30');
    await angle.press('Enter');
    await expect(page.getByTestId('axis-angle')).toHaveValue('30');
    await expect(page.getByTestId('angular-speed')).not.toHaveAttribute('d', speed!);
    await shoot(page, '11-rotation-typed-keys');
  });

  test('switching methods changes the sphere path and the speed plot; slerp is flat between keys', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    const bezier = await page.getByTestId('angular-speed').getAttribute('d');
    await page.getByTestId('rotation-method').selectOption('slerp');
    await expect(page.getByTestId('angular-speed')).not.toHaveAttribute('d', bezier!);
    // slerp turns at constant speed between keys: the middle of each segment is flat in the plot
    const points = (await page.getByTestId('angular-speed').getAttribute('d'))!.split(/[ML]/).filter(Boolean).map((p) => Number(p.split(',')[1]));
    const middle = points.slice(10, 40);
    expect(Math.max(...middle) - Math.min(...middle)).toBeLessThan(1.5);
    await page.getByTestId('rotation-method').selectOption('c2');
    await expect(page.getByTestId('sphere-ghost-slerp')).toBeVisible();
    await shoot(page, '12-rotation-c2-with-ghosts');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('rotation-method')).toHaveValue('slerp');
  });

  test('the gizmo keys the orientation at the playhead; undo removes it; the keys come back after a reload', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(4);
    const frame = page.getByTestId('frame');
    await frame.fill('12');
    await frame.press('Enter');
    await page.getByTestId('gizmo-toggle').click();
    const before = await canvasImage(page);
    await dragGizmoRing(page);
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(5);
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 2');
    await expect.poll(() => canvasImage(page)).not.toBe(before);
    await shoot(page, '13-gizmo-keyed');

    await page.keyboard.press('Control+z');
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(4);
    await page.keyboard.press('Control+Shift+z');
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(5);
    await waitForSave(page);
    await page.reload();
    await page.getByTestId('tab-rotation').click();
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(5);
  });

  test('keys move in time by dragging, and I keys the orientation at the playhead', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    const key = page.getByTestId('rotation-key-1');
    const start = await centerOf(key);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 60, start.y, { steps: 6 });
    await page.mouse.up();
    await expect(page.getByTestId('rotation-key-time')).not.toHaveValue('1.4');
    await page.getByTestId('frame').fill('72');
    await page.getByTestId('frame').press('Enter');
    await page.keyboard.press('i');
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(5);
    await expect(page.getByTestId('rotation-key-time')).toHaveValue('3');
  });
});

test.describe('rotation from scratch', () => {
  test('an old project without orientation keys: two typed keys and one from the gizmo, methods, undo, reload', async ({ page }) => {
    await openEditor(page);
    // a version-1 file (written by the first editor): from before orientation keys, so the plane faces along its path
    const old = await readFile(new URL('../tests/fixtures/projects/v1-sample.json', import.meta.url), 'utf8');
    await page.getByTestId('open-file').setInputFiles({ name: 'old.json', mimeType: 'application/json', buffer: Buffer.from(old) });
    await expect(page.getByTestId('notice')).toContainText('Opened old.json');
    await page.getByTestId('tab-rotation').click();
    await expect(page.getByText('No orientation keys')).toBeVisible();

    const frame = page.getByTestId('frame');
    const typeEuler = async (x: string, y: string, z: string) => {
      for (const [id, value] of [['euler-x', x], ['euler-y', y], ['euler-z', z]] as const) {
        await page.getByTestId(id).fill(value);
        await page.getByTestId(id).press('Enter');
        await expect(page.getByTestId(id)).toHaveValue(value);
      }
    };
    await frame.fill('0');
    await frame.press('Enter');
    await page.getByTestId('rotation-key-now').click();
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 1');
    await typeEuler('0', '60', '0');
    await frame.fill('96');
    await frame.press('Enter');
    await page.getByTestId('rotation-key-now').click();
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 2');
    await typeEuler('-20', '150', '45');
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(2);

    await frame.fill('48');
    await frame.press('Enter');
    await page.getByTestId('gizmo-toggle').click();
    await dragGizmoRing(page);
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(3);

    const sphere = await page.getByTestId('sphere-path').getAttribute('d');
    const speed = await page.getByTestId('angular-speed').getAttribute('d');
    await page.getByTestId('rotation-method').selectOption('lerp');
    await expect(page.getByTestId('sphere-path')).not.toHaveAttribute('d', sphere!);
    await expect(page.getByTestId('angular-speed')).not.toHaveAttribute('d', speed!);
    await shoot(page, '14-rotation-from-scratch-lerp');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('rotation-method')).toHaveValue('bezier');
    await expect(page.getByTestId('sphere-path')).toHaveAttribute('d', sphere!);

    await waitForSave(page);
    await page.reload();
    await page.getByTestId('tab-rotation').click();
    await expect(page.getByTestId(/^rotation-key-\d+$/)).toHaveCount(3);
    // the gizmo's key at 2 s went in between: the second typed key is now key 3
    await page.getByTestId('rotation-key-2').click();
    await expect(page.getByTestId('rotation-key-inspector')).toContainText('Orientation key 3');
    await expect(page.getByTestId('euler-y')).toHaveValue('150');
  });
});
