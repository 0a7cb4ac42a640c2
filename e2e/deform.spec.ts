import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { gizmoPixel, openMeshWorkspace, picture, redPixel, shoot, waitForSave } from './helpers';

/** Opens the deform workspace on its sample and waits for the mesh in the preview. */
const openDeform = (page: Page) => openMeshWorkspace(page, '/#/deform');

/** The order of the stack, by deformer id. */
const stackOrder = (page: Page) => page.locator('[data-testid^=stack-row-]').evaluateAll((rows) => rows.map((r) => r.getAttribute('data-deformer-id')));

/** Waits for the preview to draw something other than `before`. */
async function canvasChangedFrom(page: Page, before: string): Promise<string> {
  await expect.poll(() => picture(page)).not.toBe(before);
  return picture(page);
}

test.describe('deform', () => {
  test('the sample: a tube tapered, twisted and bent; turning a deformer off and reordering the stack change it, each undoable', async ({ page }) => {
    await openDeform(page);
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(3);
    await expect(page.getByTestId('mesh-status')).toContainText('vertices');
    await shoot(page, '40-deform-sample');
    expect(await stackOrder(page)).toEqual(['f1', 'f2', 'f3']);
    // at the end, where the keyed twist and bend are at their fullest
    await page.keyboard.press('End');
    await expect(page.getByTestId('frame')).toHaveValue('96');
    const start = await picture(page);
    await shoot(page, '40-deform-sample-end');

    await page.getByTestId('stack-enabled-2').uncheck();
    await canvasChangedFrom(page, start);
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('stack-enabled-2')).toBeChecked();
    await expect.poll(() => picture(page)).toBe(start);

    // the bend first, then the taper and twist: the twist now turns a bent tube about y
    await page.getByTestId('stack-row-2').dragTo(page.getByTestId('stack-row-0'));
    expect(await stackOrder(page)).toEqual(['f3', 'f1', 'f2']);
    await canvasChangedFrom(page, start);
    await shoot(page, '41-deform-reordered');
    await page.keyboard.press('Control+z');
    expect(await stackOrder(page)).toEqual(['f1', 'f2', 'f3']);
    await expect.poll(() => picture(page)).toBe(start);
  });

  test('a bend past a full turn is refused at the field in words, and the mesh keeps the last good shape', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('stack-row-2').click();
    await expect(page.getByTestId('deformer-inspector')).toContainText('Bend');
    const start = await picture(page);
    const rate = page.getByTestId('deformer-rate');
    const before = await rate.inputValue();
    await rate.fill('10');
    await rate.press('Enter');
    await expect(page.getByRole('alert')).toContainText('full turn');
    await expect(rate).toHaveValue(before);
    expect(await picture(page)).toBe(start);
  });

  test('the diamond keys a value at the playhead: the twist is animated, and the mesh changes with the playhead', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('stack-row-0').click();
    const key = page.getByTestId('key-scaleMax');
    await expect(key).toHaveAttribute('data-state', 'static');
    await key.click();
    await expect(key).toHaveAttribute('data-state', 'key');
    // at frame 48 a second key with another value
    await page.getByTestId('frame').fill('48');
    await page.getByTestId('frame').press('Enter');
    await expect(key).toHaveAttribute('data-state', 'animated');
    await page.getByTestId('deformer-scaleMax').fill('0.2');
    await page.getByTestId('deformer-scaleMax').press('Enter');
    await expect(key).toHaveAttribute('data-state', 'key');
    const late = await picture(page);
    await page.getByTestId('frame').fill('0');
    await page.getByTestId('frame').press('Enter');
    await expect(page.getByTestId('deformer-scaleMax')).toHaveValue('0.6');
    await canvasChangedFrom(page, late);
    await shoot(page, '42-deform-keyed');
    // undo the typed key, then the first one: not animated again
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await expect(key).toHaveAttribute('data-state', 'static');
    // I with the pointer over a field keys it there, as in Blender (the field itself not focused)
    await page.getByTestId('frame').press('Tab');
    await page.getByTestId('key-scaleMin').hover();
    await page.keyboard.press('i');
    await expect(page.getByTestId('key-scaleMin')).toHaveAttribute('data-state', 'key');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('key-scaleMin')).toHaveAttribute('data-state', 'static');
  });

  test('the bend\'s region is two planes in the preview; dragging one moves yMax, one undo step', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('view-front').click();
    await page.getByTestId('stack-row-2').click();
    const yMax = page.getByTestId('deformer-yMax');
    const before = await yMax.inputValue();
    await expect.poll(() => gizmoPixel(page, 'preview-canvas', 'green')).not.toBeNull();
    await shoot(page, '43-deform-bend-region');
    // the upper plane's arrow is the topmost green: the scan runs from the top
    const arrow = (await gizmoPixel(page, 'preview-canvas', 'green'))!;
    await page.mouse.move(arrow.x, arrow.y);
    await page.mouse.down();
    await page.mouse.move(arrow.x, arrow.y + 40, { steps: 8 });
    await page.mouse.up();
    await expect(yMax).not.toHaveValue(before);
    expect(Number(await yMax.inputValue())).toBeLessThan(Number(before));
    await page.keyboard.press('Control+z');
    await expect(yMax).toHaveValue(before);
  });

  test('a warp: pick a vertex with the tool, pull it with the gizmo, undo', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('add-deformer').selectOption('warp');
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(4);
    await page.getByTestId('warp-tool').click();
    await page.getByTestId('view-front').click();
    const canvas = (await page.getByTestId('preview-canvas').boundingBox())!;
    const start = await picture(page);
    // the middle of the view is on the tube
    await page.mouse.click(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
    await expect(page.getByTestId('deformer-inspector')).toContainText('seeds: vertex');
    await expect.poll(() => redPixel(page, 'preview-canvas')).not.toBeNull();
    const arrow = (await redPixel(page, 'preview-canvas'))!;
    const dxBefore = await page.getByTestId('deformer-displacement.0').inputValue();
    await page.mouse.move(arrow.x, arrow.y);
    await page.mouse.down();
    await page.mouse.move(arrow.x + 60, arrow.y, { steps: 8 });
    await page.mouse.up();
    await expect(page.getByTestId('deformer-displacement.0')).not.toHaveValue(dxBefore);
    await canvasChangedFrom(page, start);
    await shoot(page, '44-deform-warp');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('deformer-displacement.0')).toHaveValue(dxBefore);
    // B and a drag: every vertex inside the box becomes a seed
    await page.keyboard.press('b');
    await page.mouse.move(canvas.x + canvas.width / 2 - 40, canvas.y + canvas.height / 2 - 30);
    await page.mouse.down();
    await page.mouse.move(canvas.x + canvas.width / 2 + 40, canvas.y + canvas.height / 2 + 30, { steps: 5 });
    await expect(page.getByTestId('box-select')).toBeVisible();
    await page.mouse.up();
    await expect(page.getByTestId('deformer-inspector')).toContainText(/seeds: \d+ vertices/);
    await shoot(page, '44b-deform-warp-box');
  });

  test('a 2D grid and a skeleton: their points dragged in the 2D view move the mesh there and in 3D, one undo step each', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('add-deformer').selectOption('grid');
    await page.getByTestId('tab-plane').click();
    await expect(page.getByTestId('plane-view')).toBeVisible();
    // 3 x 3 cells: 16 points
    await expect(page.locator('circle[data-testid^=plane-point-]')).toHaveCount(16);
    const start = await picture(page);
    const lines = await page.getByTestId('plane-lines').getAttribute('d');
    // the top-right corner's inner neighbour (point 10 of 0..15), dragged right
    const handle = page.getByTestId('plane-point-10');
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 50, box.y + box.height / 2 - 20, { steps: 6 });
    await page.mouse.up();
    await expect(page.getByTestId('plane-lines')).not.toHaveAttribute('d', lines!);
    await canvasChangedFrom(page, start);
    await shoot(page, '46-deform-grid-2d');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('plane-lines')).toHaveAttribute('d', lines!);

    await page.getByTestId('add-deformer').selectOption('polyline');
    await expect(page.locator('circle[data-testid^=plane-point-]')).toHaveCount(3);
    const skeleton = await page.getByTestId('plane-lines').getAttribute('d');
    const top = (await page.getByTestId('plane-point-2').boundingBox())!;
    await page.mouse.move(top.x + top.width / 2, top.y + top.height / 2);
    await page.mouse.down();
    await page.mouse.move(top.x + top.width / 2 + 70, top.y + top.height / 2 + 10, { steps: 6 });
    await page.mouse.up();
    await expect(page.getByTestId('plane-lines')).not.toHaveAttribute('d', skeleton!);
    await shoot(page, '47-deform-skeleton-2d');
    // typed, too
    await page.getByTestId('plane-point-x').fill('0');
    await page.getByTestId('plane-point-x').press('Enter');
    await expect(page.getByTestId('plane-point-x')).toHaveValue('0');
  });

  test('imports an OBJ, refuses what is not a mesh or too large in words, exports glTF and reads it back', async ({ page }) => {
    await openDeform(page);
    const pawn = await readFile('public/samples/meshes/pawn.obj');
    await page.getByTestId('mesh-file').setInputFiles({ name: 'pawn.obj', mimeType: 'text/plain', buffer: pawn });
    await expect(page.getByTestId('notice')).toContainText('Imported pawn.obj');
    await expect(page.getByTestId('mesh-status')).toContainText('pawn');
    await shoot(page, '45-deform-imported-pawn');
    const status = await page.getByTestId('mesh-status').textContent();

    await page.getByTestId('mesh-file').setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await expect(page.getByTestId('notice')).toContainText('is not an OBJ or glTF file');
    // a million vertices: refused from a count of its lines, before the loader runs
    const big = Buffer.from('v 0 0 0\n'.repeat(1_000_000) + 'f 1 2 3\n');
    await page.getByTestId('mesh-file').setInputFiles({ name: 'huge.obj', mimeType: 'text/plain', buffer: big });
    await expect(page.getByTestId('notice')).toContainText('1,000,000 vertices');
    await expect(page.getByTestId('mesh-status')).toHaveText(status!);

    const download = page.waitForEvent('download');
    await page.getByTestId('export-mesh').click();
    expect((await download).suggestedFilename()).toMatch(/\.gltf$/);
    await expect(page.getByTestId('mesh-export-check')).toContainText('positions match');
    await expect(page.getByTestId('mesh-export-check')).toContainText('with normals');
  });

  test('the project comes back after a reload, in its own workspace', async ({ page }) => {
    await openDeform(page);
    await page.getByTestId('stack-enabled-1').uncheck();
    await waitForSave(page);
    await page.reload();
    await expect(page.getByTestId('deformer-stack')).toBeVisible();
    await expect(page.getByTestId('stack-enabled-1')).not.toBeChecked();
    // the path workspace kept its own project
    await page.goto('/#/path');
    await expect(page.getByTestId('curve-xz')).toBeVisible();
  });
});
