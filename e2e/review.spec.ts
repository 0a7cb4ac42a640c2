import { expect, test, type Locator, type Page } from '@playwright/test';
import { centerOf, drag, keyCount, openEditor, shoot, waitForSave } from './helpers';

/** Whether `inner`'s box lies inside `outer`'s (to half a pixel). */
async function inside(inner: Locator, outer: Locator): Promise<boolean> {
  const a = (await inner.boundingBox())!, b = (await outer.boundingBox())!;
  return a.x >= b.x - 0.5 && a.y >= b.y - 0.5 && a.x + a.width <= b.x + b.width + 0.5 && a.y + a.height <= b.y + b.height + 0.5;
}

async function goToFrame(page: Page, frame: number): Promise<void> {
  await page.getByTestId('frame').fill(String(frame));
  await page.getByTestId('frame').press('Enter');
}

// issue 16: a new user's review; each test follows the steps that showed a defect
test.describe('review', () => {
  test('1: two tabs no longer overwrite each other: the second is told, and either choice loses nothing', async ({ context }) => {
    const a = await context.newPage(), b = await context.newPage();
    await openEditor(a);
    await openEditor(b);
    // in A add a key (Saved)
    const view = (await a.getByTestId('path-view-xz').boundingBox())!;
    await a.mouse.click(view.x + view.width * 0.9, view.y + view.height * 0.85);
    await expect.poll(() => keyCount(a)).toBe(7);
    await waitForSave(a);
    // B hears at once that A saved, before it edits
    await expect(b.getByTestId('conflict')).toContainText('changed in another tab');
    // in B rename the project: B does not save over A
    await b.locator('.project-name').fill('Renamed in B');
    await b.locator('.project-name').press('Enter');
    await expect(b.getByTestId('save-state')).toHaveText('Not saved: see above');
    await shoot(b, '40-two-tabs-conflict');
    // B keeps its own version: A's is kept as a copy, and A is told in turn
    await b.getByTestId('conflict-mine').click();
    await expect(b.getByTestId('conflict')).toHaveCount(0);
    await waitForSave(b);
    await expect(a.getByTestId('conflict')).toContainText('changed in another tab');
    // A opens B's version; A's own is in the kept copies, and opens again with its key
    await a.getByTestId('conflict-theirs').click();
    await expect(a.locator('.project-name')).toHaveValue('Renamed in B');
    await expect.poll(() => keyCount(a)).toBe(6);
    await expect(a.getByTestId('kept-copies')).toBeVisible();
    const copies = await a.getByTestId('kept-copies').locator('option').allTextContents();
    expect(copies.length).toBeGreaterThan(1);
    await a.getByTestId('kept-copies').selectOption({ index: 1 });
    await expect.poll(() => keyCount(a)).toBe(7);
    await expect(a.locator('.project-name')).toHaveValue('Sample flight');
  });

  test('2: the widget tells its host of project changes only, once each, with the project', async ({ page }) => {
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto('/widget.html');
    await expect(page.getByTestId('curve-xz')).toHaveAttribute('d', /M.*L/);
    const changes = page.getByTestId('host-changes');
    await page.getByTestId('closed').check();
    await expect(changes).toHaveText('1 change(s); the path has 6 keys.');
    await page.getByTestId('curve-kind').selectOption('kochanek-bartels');
    await expect(changes).toHaveText('2 change(s); the path has 6 keys.');
    // a view setting is not a change of the project
    await page.getByTestId('tick-count').fill('30');
    await page.getByTestId('tick-count').press('Enter');
    await page.waitForTimeout(300);
    await expect(changes).toHaveText('2 change(s); the path has 6 keys.');
    expect(errors).toEqual([]);
  });

  test('3: Frame fits a path however far its keys go, and zoom reaches it', async ({ page }) => {
    await openEditor(page);
    for (const x of ['1000', '100', '900000']) {
      await page.getByTestId('key-xz-2').click();
      await page.getByTestId('key-x').fill(x);
      await page.getByTestId('key-x').press('Enter');
      await page.getByTestId('path-frame').click();
      for (let i = 0; i < 6; i++) {
        await expect.poll(() => inside(page.getByTestId(`key-xz-${i}`), page.getByTestId('path-view-xz')), `x = ${x}, key ${i + 1}`).toBe(true);
      }
    }
    await shoot(page, '41-frame-far-key');
  });

  test('4: a speed key under the playhead can be grabbed', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-velocity-time').click();
    // the playhead at frame 0 stands on velocity key 1
    await goToFrame(page, 0);
    const key = page.getByTestId('velocity-key-0');
    const before = await key.locator('title').textContent();
    const start = await centerOf(key);
    await drag(page, start, { x: start.x, y: start.y - 30 });
    await expect(key.locator('title')).not.toHaveText(before!);
    await expect(page.getByTestId('timing-key-inspector')).toContainText('Velocity key 1');
  });

  test('5: a demo opens whole, without the previous project\'s orientation keys', async ({ page }) => {
    await openEditor(page);
    await expect(page.getByTestId('tab-rotation')).toContainText('4 keys');
    await page.getByTestId('tab-camera').click();
    await page.getByTestId('camera-demo').selectOption('road');
    await expect(page.getByTestId('tab-rotation')).toContainText('0 keys');
    await expect(page.getByTestId('duration')).toHaveCount(0);
    await page.getByTestId('tab-speed').click();
    await expect(page.getByTestId('duration')).toHaveValue('10');
  });

  test('6: keys from the ease keep the motion: at rest at the start and end, the same peak speed', async ({ page }) => {
    await openEditor(page);
    const peakOf = async () => (await page.getByTestId('velocity-curve').getAttribute('d'))!.split(/[ML]/).filter(Boolean).map((p) => Number(p.split(',')[1]));
    const ease = await peakOf();
    await page.getByTestId('timing-mode-distance-time').click();
    await page.getByTestId('keys-from-ease').click();
    await expect(page.getByTestId('distance-slopes')).toHaveValue('parabolic');
    const keyed = await peakOf();
    // y in px, smaller is faster; the plots share their scale only when the peaks agree
    expect(Math.abs(Math.min(...keyed) - Math.min(...ease))).toBeLessThan(1.5);
    // the first and last samples: as slow as the ease (the bottom of the strip)
    expect(Math.abs(keyed[0]! - ease[0]!)).toBeLessThan(1);
    expect(Math.abs(keyed[keyed.length - 1]! - ease[ease.length - 1]!)).toBeLessThan(1);
    // the end key's speed is typed like any other value
    await page.getByTestId('distance-key-0').click();
    await expect(page.getByTestId('distance-start-speed')).toHaveValue('0');
    await shoot(page, '42-keys-from-the-ease');
  });

  test('7: panels keep their size when their content changes', async ({ page }) => {
    await openEditor(page);
    const size = async () => JSON.stringify(await page.getByTestId('path-view-xz').boundingBox());
    const first = await size();
    for (const step of ['timing-mode-distance-time', 'timing-mode-velocity-time', 'tab-rotation', 'tab-camera', 'tab-speed']) {
      await page.getByTestId(step).click();
      expect(await size(), step).toBe(first);
    }
    // a new project: the second key removes a warning line, and nothing moves
    await page.getByTestId('new').click();
    const view = (await page.getByTestId('path-view-xz').boundingBox())!;
    await page.mouse.click(view.x + view.width * 0.3, view.y + view.height * 0.5);
    await expect(page.getByTestId('curve-error')).toHaveCount(1);
    // once layout has settled (three reads 150 ms apart agree): a frame mid-render may round a
    // pixel differently, and on a busy machine a drawing can wait longer than one gap
    const settled = async () => {
      for (let last = '', same = 0, i = 0; i < 30; i++) {
        const now = await size();
        same = now === last ? same + 1 : 0;
        if (same === 2) return now;
        last = now;
        await page.waitForTimeout(150);
      }
      throw new Error('the view kept changing size');
    };
    const oneKey = await settled();
    await page.mouse.click(view.x + view.width * 0.7, view.y + view.height * 0.4);
    await expect(page.getByTestId('curve-error')).toHaveCount(0);
    expect(await settled()).toBe(oneKey);
  });

  test('8: a binary file is refused in words, and the message covers no toolbar', async ({ page }) => {
    await openEditor(page);
    const png = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52]);
    await page.getByTestId('open-file').setInputFiles({ name: 'picture.png', mimeType: 'image/png', buffer: png });
    const notice = page.getByTestId('notice');
    await expect(notice).toContainText('picture.png is a PNG image, not an inbetween project');
    expect(await notice.textContent()).not.toMatch(/[\u0000-\u0008\ufffd]/);
    const noticeBox = (await notice.boundingBox())!;
    for (const id of ['curve-kind', 'path-frame', 'view-perspective', 'preview-frame', 'timing-mode-preset']) {
      const box = (await page.getByTestId(id).boundingBox())!;
      const overlaps = box.x < noticeBox.x + noticeBox.width && noticeBox.x < box.x + box.width && box.y < noticeBox.y + noticeBox.height && noticeBox.y < box.y + box.height;
      expect(overlaps, id).toBe(false);
    }
    await shoot(page, '43-binary-file-refused');
  });

  test('keys with times: "be at key 3 on frame 40", and the speed graph marks the path keys', async ({ page }) => {
    await openEditor(page);
    await goToFrame(page, 40);
    await page.getByTestId('key-xz-2').click();
    await page.getByTestId('key-time-pin').click();
    await expect(page.getByTestId('key-time-frame')).toHaveValue('40');
    await expect(page.getByTestId('timing-mode-key-times')).toHaveAttribute('aria-selected', 'true');
    await expect(page.getByTestId('timed-key-2')).toBeVisible();
    // at frame 40 the plane (the red dot in the Top view) is on key 3
    await goToFrame(page, 39);
    await goToFrame(page, 40);
    const dot = await centerOf(page.locator('[data-testid=path-view-xz] .object-dot'));
    const key = await centerOf(page.getByTestId('key-xz-2'));
    expect(Math.hypot(dot.x - key.x, dot.y - key.y)).toBeLessThan(1.5);
    await expect(page.getByTestId('path-key-marks')).toHaveAttribute('data-count', '6');
    // typed: key 5 at frame 70; dragged: key 3 later in time, one undo step
    await page.getByTestId('key-xz-4').click();
    await page.getByTestId('key-time-pin').click();
    await page.getByTestId('key-time-frame').fill('70');
    await page.getByTestId('key-time-frame').press('Enter');
    await expect(page.getByTestId('key-time-frame')).toHaveValue('70');
    const timed = await centerOf(page.getByTestId('timed-key-2'));
    await drag(page, timed, { x: timed.x + 60, y: timed.y });
    await expect(page.getByTestId('timed-key-2').locator('title')).not.toContainText('frame 40 ');
    await shoot(page, '45-key-times');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('timed-key-2').locator('title')).toContainText('frame 40 ');
  });

  test('the speed graph zooms and pans in time; keys still drag where they are drawn', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('timing-mode-distance-time').click();
    const graph = page.getByTestId('timing-graph');
    await expect(graph).toHaveAttribute('data-window', '0 4');
    const key = await centerOf(page.getByTestId('distance-key-1'));
    await page.mouse.move(key.x, key.y);
    for (let i = 0; i < 5; i++) await page.mouse.wheel(0, -200);
    await expect(graph).not.toHaveAttribute('data-window', '0 4');
    const [start, end] = (await graph.getAttribute('data-window'))!.split(' ').map(Number);
    expect(end! - start!).toBeLessThan(2);
    // zoomed about the pointer: the key under it stays (nearly) under it, and drags from there
    const zoomed = await centerOf(page.getByTestId('distance-key-1'));
    expect(Math.abs(zoomed.x - key.x)).toBeLessThan(3);
    const before = await page.getByTestId('distance-key-1').locator('title').textContent();
    await drag(page, zoomed, { x: zoomed.x + 40, y: zoomed.y });
    await expect(page.getByTestId('distance-key-1').locator('title')).not.toHaveText(before!);
    // Shift+wheel pans; Whole time shows it all again
    await page.keyboard.down('Shift');
    await page.mouse.wheel(0, 300);
    await page.keyboard.up('Shift');
    await expect(graph).not.toHaveAttribute('data-window', `${start} ${end}`);
    await shoot(page, '47-speed-graph-zoomed');
    await page.getByTestId('speed-fit').click();
    await expect(graph).toHaveAttribute('data-window', '0 4');
  });

  test('the view through the camera leaves the transport in view and working', async ({ page }) => {
    await openEditor(page);
    await page.keyboard.press('c');
    await expect(page.getByTestId('shot-canvas')).toBeVisible();
    for (const id of ['play', 'scrubber', 'frame']) await expect(page.getByTestId(id)).toBeInViewport({ ratio: 1 });
    // the overview ends above the transport: the play button takes the click, not the canvas
    const overview = (await page.getByTestId('preview-canvas').boundingBox())!;
    const play = (await page.getByTestId('play').boundingBox())!;
    expect(overview.y + overview.height).toBeLessThanOrEqual(play.y);
    await page.getByTestId('play').click();
    await expect.poll(() => page.getByTestId('time-readout').textContent()).not.toBe('0 s');
    await page.keyboard.press('Space');
    await shoot(page, '48-camera-view-and-transport');
  });

  test('spins past half a turn: Euler channels turn 0 to 360 degrees once, as typed', async ({ page }) => {
    await openEditor(page);
    await page.getByTestId('tab-rotation').click();
    await page.getByTestId('rotation-method').selectOption('euler');
    await page.getByTestId('rotation-key-1').click();
    const y = Number(await page.getByTestId('euler-y').inputValue());
    const speed = await page.getByTestId('angular-speed').getAttribute('d');
    const peak = async () => Number(await page.getByTestId('angular-speed-plot').getAttribute('data-peak-deg-per-sec'));
    const before = await peak();
    await page.getByTestId('euler-y').fill(String(y + 360));
    await page.getByTestId('euler-y').press('Enter');
    // the typed angle stays as typed, and the plane now turns a whole extra turn on the way
    await expect(page.getByTestId('euler-y')).toHaveValue(String(Math.round((y + 360) * 100) / 100));
    await expect(page.getByTestId('angular-speed')).not.toHaveAttribute('d', speed!);
    // key 2 (1.4 s) a turn further on: a turn more from key 1 (0 s), and a turn back to key 3
    // (2.7 s): on average 360 / 1.4 = 257 deg/s faster on the way there
    expect(await peak()).toBeGreaterThan(before + 100);
    await shoot(page, '46-euler-spin');
    await page.keyboard.press('Control+z');
    await expect(page.getByTestId('angular-speed')).toHaveAttribute('d', speed!);
  });

  for (const [width, height] of [[1280, 720], [1366, 768]] as const) {
    test(`9: at ${width} x ${height} every control is on screen, the speed plot included`, async ({ page }) => {
      await page.setViewportSize({ width, height });
      await openEditor(page);
      for (const tab of ['tab-speed', 'tab-rotation', 'tab-camera']) {
        await page.getByTestId(tab).click();
        // buttons, menus and fields of the editor: none cut off by the window or its panel
        const controls = page.locator('.editor button:visible, .editor select:visible, .editor input:visible:not([type=file])');
        for (const control of await controls.all()) {
          const box = await control.boundingBox();
          if (!box) continue;
          const name = (await control.getAttribute('data-testid')) ?? (await control.textContent()) ?? '';
          expect(box.x >= 0 && box.x + box.width <= width && box.y >= 0 && box.y + box.height <= height, `${tab}: ${name} at ${JSON.stringify(box)}`).toBe(true);
        }
      }
      await page.getByTestId('tab-speed').click();
      const graph = (await page.getByTestId('velocity-curve').boundingBox())!;
      expect(graph.y + graph.height).toBeLessThanOrEqual(height);
      await expect(page.locator('.frame-total')).toBeInViewport({ ratio: 1 });
      await shoot(page, `44-layout-${width}x${height}`);
    });
  }
});
