import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { dopePoint, openEditor, shoot } from './helpers';

const goToFrame = async (page: Page, frame: number) => {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
};
const typeInto = async (page: Page, testId: string, value: string) => {
  await page.getByTestId(testId).fill(value);
  await page.getByTestId(testId).press('Enter');
};

test.describe('keyed fields', () => {
  test('a path key\'s x and the camera\'s FOV keyed at two frames: the path changes shape as the playhead moves, the dope sheet lists both, undo takes a key back', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('key-xz-1').click();
    const x0 = Number(await page.getByTestId('key-x').inputValue());
    // frame 0: key x as it is; frame 48: type a new x, which keys it there (the number is animated now)
    await page.getByTestId('key-key-x').click();
    await expect(page.getByTestId('key-key-x')).toHaveAttribute('data-state', 'key');
    const curveAt0 = await page.getByTestId('curve-xz').getAttribute('d');
    await goToFrame(page, 48);
    await expect(page.getByTestId('key-key-x')).toHaveAttribute('data-state', 'animated');
    await typeInto(page, 'key-x', String(x0 + 3));
    await expect(page.getByTestId('key-key-x')).toHaveAttribute('data-state', 'key');
    const curveAt48 = await page.getByTestId('curve-xz').getAttribute('d');
    expect(curveAt48).not.toBe(curveAt0);
    // half way between the keys the key is part of the way over (auto-clamped keys: the middle by symmetry)
    await goToFrame(page, 24);
    await expect.poll(async () => Number(await page.getByTestId('key-x').inputValue())).toBeCloseTo(x0 + 1.5, 2);
    await goToFrame(page, 0);
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', curveAt0!);

    // the camera's FOV, keyed with I over its field at frame 0 and typed at frame 96
    await page.getByTestId('tab-camera').click();
    const fov0 = Number(await page.getByTestId('camera-fov').inputValue());
    await page.getByTestId('camera-fov').hover();
    await page.keyboard.press('i');
    await expect(page.getByTestId('key-camera-fov')).toHaveAttribute('data-state', 'key');
    await goToFrame(page, 96);
    await typeInto(page, 'camera-fov', String(fov0 + 30));
    await goToFrame(page, 48);
    await expect.poll(async () => Number(await page.getByTestId('camera-fov').inputValue())).toBeCloseTo(fov0 + 15, 1);

    await page.getByTestId('tab-dopesheet').click();
    await expect(page.getByTestId('dopesheet-count')).toContainText('3 rows, 8 keys');
    await expect(page.locator('[data-testid=dope-rows] > li')).toContainText(['Camera:', 'FOV', 'Object:', 'orientation', 'Path:', 'key 2 x']);
    await shoot(page, '70-keyed-path-and-camera');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('dopesheet-count')).toContainText('3 rows, 7 keys');
  });
});

test.describe('dope sheet lanes', () => {
  test('the egg\'s key outlines are a row of the dope sheet: dragging the last one 4 frames earlier retimes the splat, undo puts it back', async ({ page }) => {
    await page.goto('/#/timeline');
    await page.getByTestId('tab-dopesheet').click();
    const row = page.locator('[data-testid^="dope-row-shape/"]').first();
    await expect(row).toContainText('outline: 5 keys');
    const frames = (await row.getAttribute('data-key-frames'))!.split(' ').map(Number);
    const lastFrame = Math.round(frames[frames.length - 1]! * 24);
    const from = await dopePoint(page, (await row.getAttribute('data-testid'))!, lastFrame);
    const to = await dopePoint(page, (await row.getAttribute('data-testid'))!, lastFrame - 4);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => Math.round(Number((await row.getAttribute('data-key-frames'))!.split(' ')[4]) * 24)).toBe(lastFrame - 4);
    await shoot(page, '71-dopesheet-shape-lane');
    await page.keyboard.press('Control+z');
    await expect(row).toHaveAttribute('data-key-frames', frames.join(' '));
  });
});

test.describe('keyed FOV export', () => {
  test('a keyed FOV goes out as a yfov KHR_animation_pointer channel, key for key; an AnimationMixer plays it back as the engine; the Khronos validator finds no error; the clip keeps it on every frame', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-camera').click();
    await typeInto(page, 'camera-fov', '30');
    await page.getByTestId('key-camera-fov').click();
    await goToFrame(page, 96);
    await typeInto(page, 'camera-fov', '80');
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-gltf').click()]);
    await expect(page.getByTestId('export-check')).toContainText('the keyed FOV as a CUBICSPLINE yfov channel (KHR_animation_pointer) plays as the engine');
    const bytes = await readFile((await download.path())!);
    const gltf = JSON.parse(bytes.toString('utf8'));
    expect(gltf.extensionsUsed).toContain('KHR_animation_pointer');
    const channel = gltf.animations[0].channels.find((c: { target: { path: string } }) => c.target.path === 'pointer');
    expect(channel.target.extensions.KHR_animation_pointer.pointer).toBe('/cameras/0/perspective/yfov');
    const sampler = gltf.animations[0].samplers[channel.sampler];
    // two keys, three numbers each (in-tangent, value, out-tangent): 30 and 80 degrees in radians
    const output = gltf.accessors[sampler.output];
    const view = gltf.bufferViews[output.bufferView];
    const data = Buffer.from(gltf.buffers[0].uri.split(',')[1], 'base64');
    const values = Array.from(new Float32Array(data.buffer, data.byteOffset + view.byteOffset, output.count));
    expect(values).toHaveLength(6);
    expect(values[1]).toBeCloseTo((30 * Math.PI) / 180, 6);
    expect(values[4]).toBeCloseTo((80 * Math.PI) / 180, 6);
    // auto-clamped keys are flat at both ends: every tangent 0
    for (const i of [0, 2, 3, 5]) expect(values[i]).toBeCloseTo(0, 9);
    const { validateBytes } = await import('gltf-validator');
    const report = await validateBytes(new Uint8Array(bytes), { externalResourceFunction: () => Promise.reject(new Error('no external files')) });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 5))).toBe(0);
    await shoot(page, '72-keyed-fov-export');
    // the clip keeps it on every frame, and an AnimationMixer plays that as the engine too
    await Promise.all([page.waitForEvent('download'), page.getByTestId('export-clip').click()]);
    await expect(page.getByTestId('export-check')).toContainText('the keyed FOV on every frame plays as the engine');
  });
});
