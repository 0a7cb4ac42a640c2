import { expect, test } from '@playwright/test';
import { openShapeWorkspace, shoot, solidShown as shown, startSheets } from './helpers';

/**
 * The shape workspace's jobs and files (issue 12): the worker's percentage, an edit of t while
 * it makes a correspondence survives the job's end; an OBJ the test makes imported as a shape,
 * and a file that is not a mesh refused in words with the project kept.
 */

test('recursive sheets in the worker: a percentage as they go; t typed meanwhile is still t when they arrive', async ({ page }) => {
  const errors = await openShapeWorkspace(page);
  // sheets of the blob and the cube at detail 3 take seconds in the worker (long enough to type t meanwhile)
  await startSheets(page);
  await page.getByTestId('solid-t').fill('0.2');
  await page.getByTestId('solid-t').press('Enter');
  // typed while the job runs: the job has not ended yet; the worker says how far it is
  await expect(page.getByTestId('solid-working')).toBeVisible();
  await expect(page.getByTestId('solid-percent')).toHaveText(/^\d+ %$/);
  await expect(page.getByTestId('solid-working')).toContainText('dividing the sheets');
  // the bar and the number at one moment: the number is the bar's value in whole percent
  const [percent, value] = await page.evaluate(() => [
    Number(document.querySelector('[data-testid=solid-percent]')?.textContent?.split(' ')[0] ?? NaN),
    (document.querySelector('[data-testid=solid-progress]') as HTMLProgressElement | null)?.value ?? NaN,
  ]);
  expect(percent).toBe(Math.floor(100 * value!));
  expect(value).toBeGreaterThan(0);
  expect(value).toBeLessThan(1);
  await shoot(page, '89-shape-progress');
  await expect(page.getByTestId('solid-working')).toHaveCount(0, { timeout: 30_000 });
  await expect(page.getByTestId('solid-method-sheets')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => s && s.vertices > 1154 && s.t.toFixed(3)), { timeout: 20_000 }).toBe('0.200');
  // one undo takes the method back, t stays as typed
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-method-radial')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => shown(page).then((s) => s && s.vertices === 1154 && s.t.toFixed(3)), { timeout: 20_000 }).toBe('0.200');
  expect(errors).toEqual([]);
});

/** A UV sphere of radius r as OBJ text (faces counter-clockwise seen from outside), made here. */
function sphereObj(r: number, rings: number, segments: number): string {
  const lines = ['# made by the test', `v 0 ${r} 0`];
  for (let i = 1; i < rings; i++) {
    const phi = (Math.PI * i) / rings;
    for (let j = 0; j < segments; j++) {
      const theta = (2 * Math.PI * j) / segments;
      lines.push(`v ${(r * Math.sin(phi) * Math.cos(theta)).toFixed(6)} ${(r * Math.cos(phi)).toFixed(6)} ${(r * Math.sin(phi) * Math.sin(theta)).toFixed(6)}`);
    }
  }
  lines.push(`v 0 ${-r} 0`);
  const bottom = 2 + (rings - 1) * segments, at = (i: number, j: number) => 2 + (i - 1) * segments + (j % segments);
  for (let j = 0; j < segments; j++) lines.push(`f 1 ${at(1, j + 1)} ${at(1, j)}`);
  for (let i = 1; i < rings - 1; i++) {
    for (let j = 0; j < segments; j++) lines.push(`f ${at(i, j)} ${at(i, j + 1)} ${at(i + 1, j + 1)} ${at(i + 1, j)}`);
  }
  for (let j = 0; j < segments; j++) lines.push(`f ${bottom} ${at(rings - 1, j)} ${at(rings - 1, j + 1)}`);
  return lines.join('\n');
}

test('an OBJ made here imported as shape 2 (rays from its found kernel point), a file that is not a mesh refused with the project kept', async ({ page }) => {
  const errors = await openShapeWorkspace(page);
  const open = async (name: string, text: string) => {
    const chooser = page.waitForEvent('filechooser');
    await page.getByTestId('solid-open-1').click();
    await (await chooser).setFiles({ name, mimeType: 'text/plain', buffer: Buffer.from(text) });
  };
  const before = (await shown(page))!.sum;
  // 2 + 7 x 12 vertices, 2 x 7 x 12 triangles (the quads split in two)
  await open('ball.obj', sphereObj(1.3, 8, 12));
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('imported', { timeout: 20_000 });
  await expect(page.getByTestId('solid-shape-1').locator('option:checked')).toHaveText('ball.obj');
  await expect(page.getByTestId('solid-counts')).toContainText('shape 2: ball.obj');
  await expect(page.getByTestId('solid-counts')).toContainText('86');
  await expect(page.getByTestId('solid-counts')).toContainText('168');
  // t = 1 typed (keyed at 0 s): the in-between is the ball's samples, not the cube's
  await page.getByTestId('solid-t').fill('1');
  await page.getByTestId('solid-t').press('Enter');
  await expect.poll(() => shown(page).then((s) => s && s.vertices === 1154 && Math.abs(s.sum - before) > 1)).toBe(true);
  await shoot(page, '85-shape-imported');
  const imported = (await shown(page))!.sum;
  // not an OBJ: refused in words, shape 2 stays the ball
  await open('notes.obj', 'these are my notes, not a mesh\nv one two three\n');
  await expect(page.getByText(/Could not import notes\.obj: it .+\. The project was not changed\./)).toBeVisible();
  await shoot(page, '86-shape-bad-file');
  await expect(page.getByTestId('solid-shape-1').locator('option:checked')).toHaveText('ball.obj');
  expect((await shown(page))!.sum).toBe(imported);
  // undo takes the cube back
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('solid-shape-1')).toHaveValue('cube');
  expect(errors).toEqual([]);
});
