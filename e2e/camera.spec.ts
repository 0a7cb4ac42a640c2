import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { openEditor, redPixel, shoot } from './helpers';

async function shotImage(page: Page): Promise<string> {
  return page.getByTestId('shot-canvas').evaluate((canvas: HTMLCanvasElement) => canvas.toDataURL('image/png'));
}

/** The camera's up vector at the playhead, as the Camera panel reads it out. */
async function upNow(page: Page): Promise<number[]> {
  const text = (await page.getByTestId('camera-readout').textContent())!;
  return /up \(([^)]+)\)/.exec(text)![1]!.split(',').map(Number);
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
}


test.describe('camera', () => {
  test('orientation modes change the view through the camera; Frenet turns over at the S-curve\'s inflection, the others stay head up', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-camera').click();
    await page.getByTestId('camera-demo').selectOption('s-curve');
    await expect(page.getByTestId('demo-about')).toContainText('inflection');
    await page.getByTestId('shot-toggle').click();
    await expect(page.getByTestId('shot-canvas')).toBeVisible();

    // the demo flies Frenet: on either side of the middle inflection its up points to opposite sides
    await goToFrame(page, 60);
    const before = await upNow(page);
    const frenetShot = await shotImage(page);
    await goToFrame(page, 84);
    const after = await upNow(page);
    expect(Math.abs(before[1]!)).toBeLessThan(0.05);
    expect(before[0]! * after[0]! + before[2]! * after[2]!).toBeLessThan(-0.5);
    // the panel lists the frames where it turns over, and goes there on a click
    await expect(page.getByTestId('camera-flips')).toContainText('The shot turns over between two frames');
    await page.getByTestId('camera-flips').getByRole('button', { name: /frame 16 / }).click();
    await expect(page.getByTestId('frame')).toHaveValue('16');
    await shoot(page, '15-camera-frenet-s-curve');

    await page.getByTestId('camera-orientation').selectOption('rotation-minimizing');
    await expect(page.getByTestId('camera-flips')).toHaveCount(0);
    await goToFrame(page, 60);
    expect((await upNow(page))[1]).toBeGreaterThan(0.99);
    await expect.poll(() => shotImage(page)).not.toBe(frenetShot);
    await goToFrame(page, 84);
    expect((await upNow(page))[1]).toBeGreaterThan(0.99);
    await page.getByTestId('camera-orientation').selectOption('world-up');
    expect((await upNow(page))[1]).toBeGreaterThan(0.99);
    await shoot(page, '16-camera-rotation-minimizing');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('camera-orientation')).toHaveValue('rotation-minimizing');
  });

  test('a key can be dragged in 3D with the move gizmo, and the overview has orthographic views', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('key-xz-2').click();
    const before = await page.getByTestId('key-xz-2').locator('title').textContent();
    await page.getByTestId('move-toggle').click();
    await page.getByTestId('view-front').click();
    await expect.poll(() => redPixel(page, 'preview-canvas')).not.toBeNull();
    const arrow = (await redPixel(page, 'preview-canvas'))!;
    await page.mouse.move(arrow.x, arrow.y);
    await page.mouse.down();
    await page.mouse.move(arrow.x + 40, arrow.y, { steps: 8 });
    await page.mouse.up();
    await expect(page.getByTestId('key-xz-2').locator('title')).not.toHaveText(before!);
    await shoot(page, '17-move-gizmo-front-view');
    // one drag, one undo step
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('key-xz-2').locator('title')).toHaveText(before!);
    for (const view of ['top', 'side', 'perspective'] as const) {
      await page.getByTestId(`view-${view}`).click();
      await expect(page.getByTestId(`view-${view}`)).toHaveAttribute('aria-pressed', 'true');
    }
  });

  test('the camera move exports as glTF and as an AnimationClip, and both load back in three.js', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-camera').click();
    await page.getByTestId('camera-demo').selectOption('road');
    // the road demo: 10 s at 24 fps, 241 frames
    const [gltfDownload] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-gltf').click()]);
    await expect(page.getByTestId('export-check')).toContainText('glTF read back with three.js: 241 frames over 10 s; first and last poses match');
    const gltf = JSON.parse(await readFile((await gltfDownload.path())!, 'utf8'));
    expect(gltf.cameras).toHaveLength(1);
    expect(gltf.nodes[0].name).toBe('PathCamera');
    const sampler = gltf.animations[0].samplers[0];
    expect(gltf.accessors[sampler.input].count).toBe(241);
    expect(gltf.accessors[sampler.input].max[0]).toBeCloseTo(10, 5);

    // read by hand from the file's own buffer: the first and last keyed positions are the ends of the road
    const channel = gltf.animations[0].channels.find((c: { target: { path: string } }) => c.target.path === 'translation');
    const output = gltf.accessors[gltf.animations[0].samplers[channel.sampler].output];
    const view = gltf.bufferViews[output.bufferView];
    const bytes = Buffer.from(gltf.buffers[view.buffer].uri.split(',')[1], 'base64');
    const values = new Float32Array(bytes.buffer, bytes.byteOffset + (view.byteOffset ?? 0) + (output.byteOffset ?? 0), output.count * 3);
    expect(Array.from(values.slice(0, 3))).toEqual([-20, 0, 0].map((x) => expect.closeTo(x, 4)));
    expect(Array.from(values.slice(-3))).toEqual([15, 2, 0].map((x) => expect.closeTo(x, 4)));

    const [clipDownload] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clip').click()]);
    await expect(page.getByTestId('export-check')).toContainText('AnimationClip read back with three.js: 241 frames');
    const { AnimationClip } = await import('three');
    const clip = AnimationClip.parse(JSON.parse(await readFile((await clipDownload.path())!, 'utf8')));
    expect(clip.duration).toBeCloseTo(10, 6);
    expect(clip.tracks.map((t) => t.name).sort()).toEqual(['PathCamera.position', 'PathCamera.quaternion']);
    await shoot(page, '18-camera-export');
  });

  test('looking at a point aims the camera at it; a target path draws its own line', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-camera').click();
    await page.getByTestId('camera-look').selectOption('point');
    for (const [d, v] of [['x', '0'], ['y', '0'], ['z', '0']] as const) {
      await page.getByTestId(`look-point-${d}`).fill(v);
      await page.getByTestId(`look-point-${d}`).press('Enter');
    }
    await goToFrame(page, 30);
    const text = (await page.getByTestId('camera-readout').textContent())!;
    const position = /position \(([^)]+)\)/.exec(text)![1]!.split(',').map(Number);
    const looking = /looking \(([^)]+)\)/.exec(text)![1]!.split(',').map(Number);
    const toTarget = position.map((x) => -x);
    const norm = Math.hypot(...toTarget);
    // the readout has two decimals: the directions agree to about 0.01
    looking.forEach((x, i) => expect(x).toBeCloseTo(toTarget[i]! / norm, 1));

    // the point is drawn in the Path views and drags there: x moves, y (not in the top view) stays, one undo
    const diamond = (await page.getByTestId('target-xz-0').boundingBox())!;
    await page.mouse.move(diamond.x + diamond.width / 2, diamond.y + diamond.height / 2);
    await page.mouse.down();
    await page.mouse.move(diamond.x + diamond.width / 2 + 30, diamond.y + diamond.height / 2, { steps: 6 });
    await page.mouse.up();
    expect(Number(await page.getByTestId('look-point-x').inputValue())).toBeGreaterThan(0.5);
    await expect(page.getByTestId('look-point-y')).toHaveValue('0');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('look-point-x')).toHaveValue('0');

    await page.getByTestId('camera-look').selectOption('path');
    await expect(page.getByTestId('target-path')).toBeVisible();
    await expect(page.getByTestId('path-view-xy').locator('[data-testid^=target-xy-]')).toHaveCount(3);
    await page.getByTestId('shot-toggle').click();
    await shoot(page, '19-camera-target-path');
    await expect(page.getByTestId('camera-error')).toHaveCount(0);
  });

  test('what a new user tries: a dragged label leaves the keyboard to the editor, bad values are refused, the shot warns when upside down', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-camera').click();
    const fov = page.getByTestId('camera-fov');
    await expect(fov).toHaveValue('50');
    // scrub FOV by its label: one undo step, and Ctrl+Z goes to the editor, not to the field
    const label = (await page.locator('label.number-field', { has: fov }).locator('.number-label').boundingBox())!;
    await page.mouse.move(label.x + label.width / 2, label.y + label.height / 2);
    await page.mouse.down();
    await page.mouse.move(label.x + label.width / 2 + 20, label.y + label.height / 2, { steps: 5 });
    await page.mouse.move(label.x + label.width / 2 + 40, label.y + label.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect(fov).toHaveValue('70');
    expect(await fov.evaluate((input) => document.activeElement === input)).toBe(false);
    await page.keyboard.press('Control+z');
    await expect(fov).toHaveValue('50');

    // "0x20" is not a decimal number, however JavaScript reads it
    await fov.fill('0x20');
    await fov.press('Enter');
    await expect(page.getByRole('alert').filter({ hasText: '"0x20" is not a number; kept 50' })).toBeVisible();
    await expect(fov).toHaveValue('50');
    // an up vector of zero length is refused with a message
    await page.getByTestId('camera-up-y').fill('0');
    await page.getByTestId('camera-up-y').press('Enter');
    await expect(page.getByTestId('camera-refusal')).toContainText('cannot be (0, 0, 0)');
    await expect(page.getByTestId('camera-up-y')).toHaveValue('1');

    // a demo's text stays while its path is open, and goes with an undo
    await page.getByTestId('camera-demo').selectOption('helix');
    await expect(page.getByTestId('demo-about')).toContainText('helix');
    await expect(page.getByTestId('camera-orientation')).toHaveValue('world-up');
    await goToFrame(page, 52);
    await expect(page.getByTestId('horizon-tilt')).toHaveText('horizon tilted 0°');
    // rotation-minimizing carries the up along the view: by 2 s round the helix it has turned it over
    await page.getByTestId('camera-orientation').selectOption('rotation-minimizing');
    await expect(page.getByTestId('carried-up-note')).toBeVisible();
    await expect(page.getByTestId('upside-down')).toBeVisible();
    await page.getByTestId('shot-toggle').click();
    await shoot(page, '20-camera-upside-down-warning');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('upside-down')).toHaveCount(0);
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('demo-about')).toHaveCount(0);

    // a path the engine cannot build: the Camera panel says why there is nothing to export
    await page.getByTestId('curve-kind').selectOption('four-point');
    await expect(page.getByTestId('camera-error')).toContainText('No camera move until the path works');
    await expect(page.getByTestId('export-gltf')).toBeDisabled();
  });
});
