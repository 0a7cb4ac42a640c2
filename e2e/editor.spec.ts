import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { canvasColourCount, canvasImage, centerOf, drag, keyCount, openEditor, pathSignature, shoot, waitForSave } from './helpers';

test.describe('editor', () => {
  test('opens on the sample project with the path, the 3D preview and the speed graph', async ({ page }) => {
    await openEditor(page);
    expect(await keyCount(page)).toBe(6);
    await expect(page.getByTestId('path-length')).toContainText('length');
    await expect(page.getByTestId('distance-curve')).toHaveAttribute('d', /M.*L/);
    // the WebGL canvas shows a real picture: background, grid, path, keys, object
    expect(await canvasColourCount(page)).toBeGreaterThan(20);
    await shoot(page, '01-sample-project');
  });

  test('adding and dragging a key changes the path and the moving object; undo brings it back', async ({ page }) => {
    await openEditor(page);
    const before = await pathSignature(page);
    const canvasBefore = await canvasImage(page);

    // click empty space in the top view: a new key at the end
    const view = (await page.getByTestId('path-view-xz').boundingBox())!;
    await page.mouse.click(view.x + view.width * 0.9, view.y + view.height * 0.85);
    await expect.poll(() => keyCount(page)).toBe(7);
    await expect(page.getByTestId('key-inspector')).toContainText('Key 7');

    // drag key 3 in the top view
    const key = page.getByTestId('key-xz-2');
    const start = await centerOf(key);
    await drag(page, start, { x: start.x + 60, y: start.y + 50 });
    const after = await pathSignature(page);
    expect(after).not.toBe(before);
    await expect(page.getByTestId('key-inspector')).toContainText('Key 3');
    await expect.poll(() => canvasImage(page)).not.toBe(canvasBefore);
    await shoot(page, '02-key-added-and-dragged');

    // one drag is one undo step; the click that added a key is another
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('key-xz-2')).toHaveCount(1);
    await expect.poll(() => pathSignature(page)).not.toBe(after);
    await page.keyboard.press('Control+z');
    await expect.poll(() => keyCount(page)).toBe(6);
    await expect.poll(() => pathSignature(page)).toBe(before);
    await page.keyboard.press('Control+Shift+z');
    await expect.poll(() => keyCount(page)).toBe(7);
  });

  test('typing a coordinate moves the key; bad text is refused with a message', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('key-xz-0').click();
    const x = page.getByTestId('key-x');
    await x.fill('-2.5');
    await x.press('Enter');
    await expect(page.getByTestId('key-xz-0').locator('title')).toContainText('(-2.5,');
    await x.fill('abc');
    await x.press('Enter');
    await expect(page.getByRole('alert').filter({ hasText: 'not a number' })).toBeVisible();
    await expect(x).toHaveValue('-2.5');
  });

  test('the ease preset and its parameters reshape the distance-time graph', async ({ page }) => {
    await openEditor(page);
    const graph = page.getByTestId('distance-curve');
    const sinePiecewise = await graph.getAttribute('d');
    await page.getByTestId('ease-preset').selectOption('constant-acceleration');
    await expect(graph).not.toHaveAttribute('d', sinePiecewise!);
    const acceleration = await graph.getAttribute('d');
    await page.getByTestId('ease-t1').fill('0.45');
    await expect(graph).not.toHaveAttribute('d', acceleration!);
    await shoot(page, '03-constant-acceleration');
    await page.keyboard.press('Control+z');
    await expect(graph).toHaveAttribute('d', acceleration!);
  });

  test('distance keys: drag a key, and a drag that would need negative speed is stopped and marked', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-distance-time').click();
    const graph = page.getByTestId('distance-curve');
    const before = await graph.getAttribute('d');
    const key = page.getByTestId('distance-key-1');
    const start = await centerOf(key);
    await drag(page, start, { x: start.x + 40, y: start.y - 30 });
    await expect(graph).not.toHaveAttribute('d', before!);

    // drag key 2 far above key 3: distance would have to go back after it
    const second = await centerOf(page.getByTestId('distance-key-2'));
    const third = await centerOf(page.getByTestId('distance-key-1'));
    await page.mouse.move(third.x, third.y);
    await page.mouse.down();
    await page.mouse.move(third.x, second.y - 80, { steps: 6 });
    await expect(page.getByTestId('negative-speed-mark')).toBeVisible();
    await expect(page.getByText('that would need negative speed')).toBeVisible();
    await shoot(page, '04-negative-speed-mark');
    await page.mouse.up();
    await expect(page.getByTestId('negative-speed-mark')).toHaveCount(0);
    // the key stopped at its neighbour: never above the next key
    const held = await centerOf(page.getByTestId('distance-key-1'));
    const next = await centerOf(page.getByTestId('distance-key-2'));
    expect(held.y).toBeGreaterThanOrEqual(next.y - 0.5);
  });

  test('keys start from the ease the animator had, in one undoable step', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-distance-time').click();
    await expect(page.locator('[data-testid^=distance-key-]')).toHaveCount(4);
    await page.getByTestId('keys-from-ease').click();
    await expect.poll(() => page.locator('[data-testid^=distance-key-]').count()).toBeGreaterThan(4);
    await page.keyboard.press('Control+z');
    await expect(page.locator('[data-testid^=distance-key-]')).toHaveCount(4);
  });

  test('velocity keys draw the speed; the distance curve follows', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-velocity-time').click();
    const distance = page.getByTestId('distance-curve');
    const before = await distance.getAttribute('d');
    const key = await centerOf(page.getByTestId('velocity-key-1'));
    await drag(page, key, { x: key.x + 80, y: key.y + 40 });
    await expect(distance).not.toHaveAttribute('d', before!);
    await expect(page.getByText(/Scaled to cover/)).toBeVisible();
    await shoot(page, '05-velocity-keys');
  });

  test('a key moves by the pointer\'s motion, not to the pointer; Shift keeps it on one axis', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-velocity-time').click();
    const title = page.getByTestId('velocity-key-1').locator('title');
    await expect(title).toHaveText('t 1 s, relative speed 1');
    // grabbed 3 px off its centre and dragged straight up: its time stays, its speed rises
    const key = await centerOf(page.getByTestId('velocity-key-1'));
    await drag(page, { x: key.x + 3, y: key.y }, { x: key.x + 3, y: key.y - 30 });
    await expect(title).toContainText('t 1 s,');
    await expect(title).not.toHaveText('t 1 s, relative speed 1');
    // with Shift, a drag that wobbles sideways keeps the time too
    const moved = await centerOf(page.getByTestId('velocity-key-1'));
    await page.keyboard.down('Shift');
    await drag(page, moved, { x: moved.x + 6, y: moved.y + 25 });
    await page.keyboard.up('Shift');
    await expect(title).toContainText('t 1 s,');
  });

  test('the preview shows any frame it is given, and plays', async ({ page }) => {
    await openEditor(page);
    const first = await canvasImage(page);
    const frame = page.getByTestId('frame');
    await frame.fill('48');
    await frame.press('Enter');
    await expect(page.getByTestId('time-readout')).toHaveText('2 s');
    // the preview draws on the next animation frame
    await expect.poll(() => canvasImage(page)).not.toBe(first);
    await shoot(page, '06-frame-48');
    await page.getByTestId('play').click();
    await expect.poll(() => page.getByTestId('time-readout').textContent(), { timeout: 5000 }).not.toBe('2 s');
    await page.keyboard.press('Space');
  });

  test('the project comes back after a reload', async ({ page }) => {
    await openEditor(page);
    const key = page.getByTestId('key-xz-1');
    const start = await centerOf(key);
    await drag(page, start, { x: start.x - 50, y: start.y + 40 });
    await page.getByTestId('ease-preset').selectOption('cubic');
    await waitForSave(page);
    const moved = await pathSignature(page);
    await page.reload();
    await expect(page.getByTestId('path-length')).toBeVisible();
    expect(await pathSignature(page)).toBe(moved);
    await expect(page.getByTestId('ease-preset')).toHaveValue('cubic');
  });

  test('a bad file is refused with a message and the open project is kept', async ({ page }) => {
    await openEditor(page);
    const before = await pathSignature(page);
    await page.getByTestId('open-file').setInputFiles({
      name: 'broken.json', mimeType: 'application/json',
      // a version-1 file (tests/fixtures) with one coordinate that is not a number
      buffer: Buffer.from(readFileSync(new URL('../tests/fixtures/projects/v1-sample.json', import.meta.url), 'utf8').replace('-1.5', '"a"')),
    });
    await expect(page.getByTestId('notice')).toContainText('Could not open broken.json: paths.path.keys[1].position[2]');
    await expect(page.getByTestId('notice')).toContainText('Your project was not changed');
    expect(await pathSignature(page)).toBe(before);
    await page.getByTestId('open-file').setInputFiles({ name: 'not-json.json', mimeType: 'application/json', buffer: Buffer.from('{ nope') });
    await expect(page.getByTestId('notice')).toContainText('not valid JSON');
    // JSON that is some other file: said in words
    await page.getByTestId('open-file').setInputFiles({ name: 'scene.gltf', mimeType: 'application/json', buffer: Buffer.from('{"asset":{"version":"2.0"}}') });
    await expect(page.getByTestId('notice')).toContainText('this JSON is not an inbetween project');
    expect(await pathSignature(page)).toBe(before);
    await shoot(page, '07-bad-file-refused');
  });

  test('a downloaded project opens again', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('curve-kind').selectOption('b-spline');
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
    const path = await download.path();
    const bspline = await pathSignature(page);
    await page.getByTestId('curve-kind').selectOption('polyline');
    await expect.poll(() => pathSignature(page)).not.toBe(bspline);
    await page.getByTestId('open-file').setInputFiles(path);
    await expect.poll(() => pathSignature(page)).toBe(bspline);
    await expect(page.getByTestId('curve-kind')).toHaveValue('b-spline');
    // the same file again changes nothing, and says so rather than offering an undo
    await page.getByTestId('open-file').setInputFiles(path);
    await expect(page.getByTestId('notice')).toContainText('it is the project you already had');
  });

  test('New starts from nothing: two clicks draw a path, any duration plays, undo brings the old project back', async ({ page }) => {
    await openEditor(page);
    const sample = await pathSignature(page);
    await page.getByTestId('new').click();
    await expect(page.locator('.project-name')).toHaveValue('Untitled');
    await expect(page.locator('[data-testid^=key-xz-]')).toHaveCount(0);
    const view = (await page.getByTestId('path-view-xz').boundingBox())!;
    await page.mouse.click(view.x + view.width * 0.3, view.y + view.height * 0.5);
    await page.mouse.click(view.x + view.width * 0.7, view.y + view.height * 0.4);
    await expect(page.locator('[data-testid^=key-xz-]')).toHaveCount(2);
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
    // durations where duration * i / n rounds an ulp past the end used to blank the editor
    for (const duration of ['1.6', '2.7', '0.2']) {
      await page.getByTestId('duration').fill(duration);
      await page.getByTestId('duration').press('Enter');
      await page.getByTestId('tab-camera').click();
      await expect(page.getByTestId('camera-readout')).toBeVisible();
      await page.getByTestId('tab-speed').click();
    }
    for (let i = 0; i < 6; i++) await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect.poll(() => pathSignature(page)).toBe(sample);
  });

  test('a curve kind that cannot use the keys says why', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('curve-kind').selectOption('four-point');
    await expect(page.getByTestId('curve-error')).toContainText('needs 4, 7, 10, … keys (3n + 1); this path has 6: add 1 or delete 2');
    await shoot(page, '08-four-point-needs-3n-plus-1');
    // six keys: delete two to get 3n + 1 = 4
    await page.getByTestId('key-xz-5').click();
    await page.keyboard.press('Delete');
    await expect(page.getByTestId('curve-error')).toContainText('this path has 5: add 2 or delete 1');
    await page.getByTestId('key-xz-4').click();
    await page.keyboard.press('Delete');
    await expect(page.getByTestId('curve-error')).toHaveCount(0);
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
  });
});

test.describe('editor details', () => {
  test('a tangent handle drags, and a double-click makes it automatic again', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('curve-kind').selectOption('hermite');
    await page.getByTestId('key-xz-2').click();
    // the selection drawn (the inspector shows the key, its handles are out) before the handle is found:
    // under load the layout can settle after a first quiet read
    await expect(page.getByTestId('key-inspector')).toContainText('Key 3');
    const handle = page.getByTestId('handle-xz-2-out');
    await expect(handle).toBeVisible();
    const automatic = await pathSignature(page);
    // under load a first drag now and then lands before the view has its new layout (it then pans
    // the view, the tangent stays automatic: 2 in 6 runs here, on this session's first commit too);
    // a second drag from where the handle is then. The drag must change the path within two.
    for (let attempt = 0; attempt < 2; attempt++) {
      const start = await centerOf(handle);
      await drag(page, start, { x: start.x + 40, y: start.y - 30 });
      const changed = await expect.poll(() => pathSignature(page), { timeout: 4000 }).not.toBe(automatic).then(() => true, () => false);
      if (changed) break;
    }
    await expect(page.getByTestId('key-inspector')).not.toContainText('Tangent (auto)');
    // the length under the views follows the drag on the next drawing: waited for, not read at once
    await expect.poll(() => pathSignature(page)).not.toBe(automatic);
    await shoot(page, '10-hermite-tangent-handle');
    await handle.dblclick();
    await expect.poll(() => pathSignature(page)).toBe(automatic);
  });

  test('in a key\'s drag the views follow each step; the key\'s numbers, tooltip and the length follow once the drag rests or ends', async ({ page }) => {
    await openEditor(page);
    const mark = page.getByTestId('key-xz-2');
    const title = mark.locator('title');
    const curve = page.getByTestId('curve-xz');
    const keyLines = page.getByTestId('path-key-marks').locator('path');
    /** The key's x as its tooltip in the Top view has it ("Key 3: (x, y, z)", two decimals). */
    const titleX = async () => Number(/\(([^,]+),/.exec((await title.textContent()) ?? '')![1]);
    const fieldX = async () => Number(await page.getByTestId('key-x').inputValue());
    const length = () => page.getByTestId('path-length').textContent();
    const start = await centerOf(mark);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await expect(page.getByTestId('key-inspector')).toContainText('Key 3');
    const before = { x: await fieldX(), curve: await curve.getAttribute('d'), lines: await keyLines.getAttribute('d'), length: await length() };
    await page.mouse.move(start.x + 30, start.y + 20, { steps: 3 });
    // the button still held: the views have followed (the key's dot, the curve, where the keys fall along the speed graph)
    await expect.poll(async () => (await mark.boundingBox())!.x).toBeGreaterThan(start.x + 20);
    await expect(curve).not.toHaveAttribute('d', before.curve!);
    await expect(keyLines).not.toHaveAttribute('d', before.lines!);
    // and, the pointer resting, the readouts too
    await expect.poll(fieldX).not.toBe(before.x);
    await expect.poll(length).not.toBe(before.length);
    const rested = { x: await fieldX(), length: await length() };
    await page.mouse.move(start.x + 60, start.y + 30, { steps: 2 });
    await page.mouse.up();
    // at the end, each says where the key is: the field, the tooltip, the length
    await expect.poll(fieldX).not.toBe(rested.x);
    await expect.poll(async () => Math.abs((await fieldX()) - (await titleX()))).toBeLessThan(0.006);
    await expect.poll(length).not.toBe(rested.length);
    await shoot(page, '11-key-drag-readouts');
  });

  test('Undo stays off after a click that changed nothing; Enter in a field hands Ctrl+Z back to the editor', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('key-xz-1').click();
    await expect(page.getByTestId('undo')).toBeDisabled();
    const before = await pathSignature(page);
    const y = page.getByTestId('key-y');
    await y.fill('3.5');
    await y.press('Enter');
    await expect.poll(() => pathSignature(page)).not.toBe(before);
    await expect(page.getByTestId('undo')).toBeEnabled();
    await page.keyboard.press('Control+z');
    await expect.poll(() => pathSignature(page)).toBe(before);
  });

  test('a value out of range is kept within it, and says so', async ({ page }) => {
    await openEditor(page);
    const duration = page.getByTestId('duration');
    await duration.fill('100000');
    await duration.press('Enter');
    await expect(duration).toHaveValue('600');
    await expect(page.getByText('kept within 0.1 to 600')).toBeVisible();
  });

  test('a speed key can be typed as well as dragged', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-distance-time').click();
    await page.getByTestId('distance-key-1').click();
    const t = page.getByTestId('timing-key-t');
    await t.fill('2');
    await t.press('Enter');
    await expect(page.getByTestId('distance-key-1').locator('title')).toContainText('t 2 s');
  });
});
