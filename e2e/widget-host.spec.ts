import { expect, test } from '@playwright/test';
import { drag, openWidget, shoot } from './helpers';

type Widget = HTMLElementTagNameMap['inbetween-editor'];

test.describe('widget in a host page', () => {
  test('user text never becomes HTML: a project and its records named with markup show the markup as text', async ({ page }) => {
    await openWidget(page);
    const markup = '<img src=x onerror="window.pwned=1"><b>bold</b>';
    // the dope sheet lists animated records by name: the deformers' workspace on a saved tube
    await page.locator('inbetween-editor').evaluate((e: Widget) => {
      e.workspace = 'deform';
      e.setAttribute('project', '/samples/bending-tube.inbetween.json');
    });
    await expect(page.locator('.workspace-name')).toHaveText(/Deformers/);
    await page.getByTestId('tab-dopesheet').click();
    await expect(page.getByTestId('tab-dopesheet')).toHaveText('Dope sheet (2)');
    await page.evaluate((name) => {
      const element = document.querySelector('inbetween-editor')!;
      const project = element.getProject() as unknown as Record<string, unknown>;
      const renamed = Object.fromEntries(Object.entries(project).map(([key, value]) => [key,
        value && typeof value === 'object' && !Array.isArray(value)
          ? Object.fromEntries(Object.entries(value).map(([id, r]) => [id, r && typeof r === 'object' && 'name' in r ? { ...r, name } : r]))
          : value]));
      element.setProject({ ...renamed, name });
    }, markup);
    await expect(page.locator('.project-name')).toHaveValue(markup);
    await page.waitForTimeout(300);
    const found = await page.evaluate((text) => {
      const shadow = document.querySelector('inbetween-editor')!.shadowRoot!;
      return {
        images: shadow.querySelectorAll('img').length + document.querySelectorAll('img').length,
        bold: shadow.querySelectorAll('b').length,
        pwned: (window as unknown as { pwned?: number }).pwned ?? null,
        asText: shadow.textContent!.split(text).length - 1 > 0,
      };
    }, markup);
    await shoot(page, '09-widget-markup-as-text');
    expect(found).toEqual({ images: 0, bold: 0, pwned: null, asText: true });
  });

  test('attributes: workspace, readonly (the player), storage; the project stays through each', async ({ page }) => {
    await openWidget(page);
    const element = page.locator('inbetween-editor');
    // the player: the preview and the transport, nothing that edits
    await element.evaluate((e: Widget) => { e.readonly = true; });
    await expect(page.getByTestId('player')).toBeVisible();
    await page.waitForFunction(() => (document.querySelector('inbetween-editor')!.shadowRoot!.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement).width > 100);
    for (const gone of ['undo', 'curve-xz', 'view-top', 'preview-frame', 'tab-speed']) await expect(page.getByTestId(gone)).toHaveCount(0);
    await expect(page.locator('.project-name')).toHaveCount(0);
    await expect(page.getByTestId('play')).toBeVisible();
    await expect(page.getByTestId('scrubber')).toBeVisible();
    const before = await element.evaluate((e: Widget) => JSON.stringify(e.getProject()));
    // a drag across the preview orbits; clicks, Delete and Ctrl+Z change nothing
    const canvas = (await page.getByTestId('preview-canvas').boundingBox())!;
    const middle = { x: canvas.x + canvas.width / 2, y: canvas.y + canvas.height / 2 };
    await page.mouse.click(middle.x, middle.y);
    await drag(page, middle, { x: middle.x + 80, y: middle.y + 30 });
    await page.keyboard.press('Delete');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('r');
    // Space plays, in the player too, once it has the keyboard
    await page.keyboard.press('End');
    await expect(page.getByTestId('time-readout')).toHaveText('4 s');
    await shoot(page, '09-widget-player');
    expect(await element.evaluate((e: Widget) => JSON.stringify(e.getProject()))).toBe(before);
    // back to the editor, then another workspace: the same project each time
    await element.evaluate((e: Widget) => { e.readonly = false; e.workspace = 'timeline'; });
    await expect(page.locator('.workspace-name')).toHaveText(/Keyframes/);
    await expect(page.locator('.project-name')).toHaveValue('Sample flight');
    await expect(element.evaluate((e: Widget) => e.setAttribute('workspace', 'nowhere'))).resolves.toBeUndefined();
    await expect(page.getByRole('alert')).toHaveText(/no workspace "nowhere"/);
    // storage="browser": the project kept under the element's id, back after a reload
    const make = () => page.evaluate(() => {
      const kept = document.createElement('inbetween-editor');
      kept.id = 'kept';
      kept.setAttribute('storage', 'browser');
      document.body.append(kept);
      return kept.editor.then(() => kept.getProject()!.name);
    });
    expect(await make()).toBe('Sample flight');
    await page.evaluate(() => {
      const kept = document.getElementById('kept') as HTMLElementTagNameMap['inbetween-editor'];
      kept.setProject({ ...kept.getProject()!, name: 'Kept across reloads' });
    });
    await expect(page.locator('#kept').getByTestId('save-state')).toHaveText('Saved');
    await page.reload();
    expect(await make()).toBe('Kept across reloads');
  });

  test('host CSS does not reach inside, and the editor\'s CSS does not reach the host', async ({ page }) => {
    // (host.css gives the element the same width on both pages: the hostile margins would change the host's box)
    const layout = async (url: string) => {
      await openWidget(page, url);
      await page.waitForTimeout(300);
      return page.evaluate(() => {
        const element = document.querySelector('inbetween-editor')!;
        const origin = element.getBoundingClientRect();
        const shadow = element.shadowRoot!;
        const selectors = ['.topbar', '.project-name', '[data-testid=undo]', '[data-testid=curve-xz]', '[data-testid=key-xz-3]', '[data-testid=preview-canvas]', '.transport', '.tabs', '.panel-header h2'];
        return selectors.map((selector) => {
          const node = shadow.querySelector(selector)!;
          const box = node.getBoundingClientRect();
          const style = getComputedStyle(node);
          return [selector, Math.round(box.x - origin.x), Math.round(box.y - origin.y), Math.round(box.width), Math.round(box.height),
            style.fontFamily, style.fontSize, style.color, style.backgroundColor, style.letterSpacing, style.textTransform, style.lineHeight].join(' ');
        });
      });
    };
    const plain = await layout('/widget.html');
    // none of the editor's rules is in the page's own stylesheets; its own elements named like the editor's keep the page's look
    const host = await page.evaluate(() => ({
      adopted: document.adoptedStyleSheets.length,
      rules: [...document.styleSheets].flatMap((s) => [...s.cssRules]).filter((r) => /\.editor|\.panel|\.transport/.test((r as CSSStyleRule).selectorText ?? '')).length,
      probe: (() => {
        const style = getComputedStyle(document.querySelector('[data-testid=host-probe] button')!);
        return [style.fontFamily.includes('Georgia') || style.backgroundColor !== 'rgb(39, 43, 52)', style.backgroundColor];
      })(),
    }));
    expect(host.adopted).toBe(0);
    expect(host.rules).toBe(0);
    expect(host.probe[1]).not.toBe('rgb(39, 43, 52)');
    const hostile = await layout('/widget.html?hostile');
    await page.locator('inbetween-editor').scrollIntoViewIfNeeded();
    await shoot(page, '09-widget-hostile-host-css');
    expect(hostile).toEqual(plain);
    // the hostile sheet did apply to the page itself
    expect(await page.evaluate(() => getComputedStyle(document.body).textTransform)).toBe('uppercase');
  });

  test('two lattice editors on one page: B arms the box select of the one clicked last only', async ({ page }) => {
    await page.goto('/widget.html');
    await page.evaluate(() => {
      document.querySelector('inbetween-editor')!.remove();
      for (const id of ['one', 'two']) {
        const e = document.createElement('inbetween-editor');
        e.id = id;
        e.setAttribute('workspace', 'ffd');
        e.setAttribute('project', '/samples/bulge-then-bend.inbetween.json');
        e.style.height = '640px';
        document.body.append(e);
      }
    });
    const one = page.locator('#one'), two = page.locator('#two');
    for (const editor of [one, two]) {
      await expect(editor.getByTestId('stack-row-0')).toBeVisible();
      await editor.getByTestId('stack-row-0').click();
    }
    const cursor = (editor: typeof one) => editor.getByTestId('preview-canvas').evaluate((c) => (c as HTMLElement).style.cursor);
    // a click in the first editor's stack gives it the keyboard; B arms its box, not the second's
    await one.getByTestId('stack-row-0').click();
    await page.keyboard.press('b');
    await expect.poll(() => cursor(one)).toBe('crosshair');
    expect(await cursor(two)).not.toBe('crosshair');
    await page.keyboard.press('Escape');
    await expect.poll(() => cursor(one)).not.toBe('crosshair');
    await two.getByTestId('stack-row-0').click();
    await page.keyboard.press('b');
    await expect.poll(() => cursor(two)).toBe('crosshair');
    expect(await cursor(one)).not.toBe('crosshair');
  });
});

