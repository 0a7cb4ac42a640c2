import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { openMeshWorkspace, picture, settledPicture, shoot } from './helpers';

const openFfd = (page: Page) => openMeshWorkspace(page, '/#/ffd');

/** The project as the editor would save it now (Download). */
async function downloaded(page: Page): Promise<{ deformers: Record<string, { points: number[]; divisions: number[]; join: unknown }>; meshes: Record<string, { stack: string[]; travel: unknown }> }> {
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('download').click()]);
  return JSON.parse(await readFile((await download.path())!, 'utf8'));
}

async function atFrame(page: Page, frame: number): Promise<string> {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
  await expect(page.getByTestId('frame')).toHaveValue(String(frame));
  return settledPicture(page);
}

test.describe('ffd joins, travel and keyed demos', () => {
  test('join a lattice on a face (C1): the tree shows the pair, moving the new one carries the shared face and the layer beside it; undo', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('new').click();
    await page.getByTestId('add-deformer').selectOption('lattice');
    const start = await settledPicture(page);
    await page.getByTestId('lattice-join-face').selectOption('t1');
    await page.getByTestId('lattice-join-continuity').selectOption('C1');
    await page.getByTestId('lattice-join-add').click();
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(2);
    await expect(page.getByTestId('lattice-tree')).toContainText('⟷ C1');
    await expect(page.getByTestId('lattice-join')).toContainText('Joined to');
    // joined lattices keep their frame: fitting is not offered
    await expect(page.getByTestId('lattice-fit')).toBeDisabled();
    await page.getByRole('button', { name: 'All', exact: true }).click();
    for (let i = 0; i < 3; i++) await page.getByTestId('lattice-nudge-x-plus').click();
    await expect.poll(() => picture(page)).not.toBe(start);
    await shoot(page, '55-ffd-joined');
    const project = await downloaded(page);
    const [a, b] = project.meshes.m1!.stack.map((id) => project.deformers[id]!);
    // 4 x 4 x 4 points, j along y: a's top face (j = 3) is b's bottom face (j = 0); with C1 a's j = 2 layer moved
    // with them, 0.3 along x, while its j = 1 layer stayed (at rest all of a column (i, k) has one x)
    const at = (i: number, j: number, k: number) => 3 * ((i * 4 + j) * 4 + k);
    for (const [i, k] of [[0, 0], [2, 1], [3, 3]] as const) {
      expect(a!.points[at(i, 3, k)]).toBeCloseTo(b!.points[at(i, 0, k)]!, 9);
      expect(a!.points[at(i, 3, k)]! - a!.points[at(i, 1, k)]!).toBeCloseTo(0.3, 9);
      expect(a!.points[at(i, 2, k)]! - a!.points[at(i, 1, k)]!).toBeCloseTo(0.3, 9);
    }
    expect(b!.join).toMatchObject({ partnerFace: 't1', face: 't0', continuity: 'C1' });
    for (let i = 0; i < 4; i++) await page.keyboard.press('Control+z');
    await expect(page.locator('[data-testid^=stack-row-]')).toHaveCount(1);
    // the selection is not the project's: the joined lattice it named is gone, so pick the first again
    await page.getByTestId('stack-row-0').click();
    await expect.poll(() => picture(page)).toBe(start);
  });

  test('fit a lattice to a box-selected part of the mesh: only the upper half is held; undo', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('new').click();
    await page.getByTestId('add-deformer').selectOption('lattice');
    await page.getByTestId('view-front').click();
    await page.getByTestId('lattice-fit-part').click();
    await expect(page.getByTestId('lattice-part-hint')).toBeVisible();
    const canvas = (await page.getByTestId('preview-canvas').boundingBox())!;
    // the tube stands in the middle of the front view: a box over everything above the centre
    await page.mouse.move(canvas.x + 20, canvas.y + 4);
    await page.mouse.down();
    await page.mouse.move(canvas.x + canvas.width - 20, canvas.y + canvas.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect(page.getByTestId('lattice-part-hint')).toHaveCount(0);
    const project = await downloaded(page);
    const lattice = project.deformers[project.meshes.m1!.stack[0]!] as unknown as { origin: number[]; axes: number[][] };
    // the tube runs y 0..4: the part fitted starts well above the bottom and reaches the top (5 % margins)
    expect(lattice.origin[1]).toBeGreaterThan(1);
    expect(lattice.origin[1]! + lattice.axes[1]![1]!).toBeGreaterThan(4);
    await page.keyboard.press('Control+z');
    const back = await downloaded(page);
    expect((back.deformers[back.meshes.m1!.stack[0]!] as unknown as { origin: number[] }).origin[1]).toBeLessThan(0);
  });

  test('a mesh travelling through a fixed, pinched lattice deforms as it passes; the Path tab edits its path; it can stay put', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('mesh-demo').selectOption('through-a-pinch');
    await expect(page.getByTestId('demo-about')).toContainText('rides a path');
    await expect(page.getByTestId('mesh-travel-object')).not.toHaveValue('');
    const before = await atFrame(page, 0);
    const inside = await atFrame(page, 48);
    expect(inside).not.toBe(before);
    await shoot(page, '56-ffd-travel');
    await page.getByTestId('tab-path').click();
    await expect(page.getByTestId('curve-kind')).toHaveValue('catmull-rom');
    await expect(page.getByTestId('path-length')).toBeVisible();
    await page.getByTestId('mesh-travel-object').selectOption('');
    await expect.poll(() => picture(page)).not.toBe(inside);
    const project = await downloaded(page);
    expect(project.meshes.m1!.travel).toBeNull();
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('mesh-travel-object')).not.toHaveValue('');
  });

  test('a face keyed by a lattice changes with the playhead and is at rest again at the end; a path can be made through any lattice', async ({ page }) => {
    await openFfd(page);
    await page.getByTestId('mesh-demo').selectOption('face');
    await page.getByTestId('view-front').click();
    const rest = await atFrame(page, 0);
    expect(await atFrame(page, 24)).not.toBe(rest);
    expect(await atFrame(page, 72)).not.toBe(rest);
    expect(await atFrame(page, 96)).toBe(rest);
    // the whole shot as a glTF animation, played back by three.js at a sampled time as the engine has it
    const [glb] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-mesh-animation').click()]);
    expect(glb.suggestedFilename()).toMatch(/\.animated\.glb$/);
    await expect(page.getByTestId('mesh-animation-check')).toContainText('97 frames');
    await expect(page.getByTestId('mesh-animation-check')).toContainText('as the engine');
    await page.getByTestId('mesh-travel-make').click();
    await expect(page.getByTestId('tab-path')).toHaveAttribute('aria-selected', 'true');
    const project = await downloaded(page);
    expect(project.meshes.m1!.travel).toEqual({ objectId: 'o1' });
  });
});
