import { expect, test, type Page } from '@playwright/test';
import { centerOf, drag, openWidget, shoot } from './helpers';

/** What reached the host page: every change, input, select and time event at the element, the document and the window. */
async function listen(page: Page): Promise<void> {
  await page.evaluate(() => {
    const heard: { where: string; type: string; custom: boolean; detail: unknown }[] = [];
    (window as unknown as { heard: typeof heard }).heard = heard;
    const element = document.querySelector('inbetween-editor')!;
    for (const [where, target] of [['element', element], ['document', document], ['window', window]] as const) {
      for (const type of ['change', 'input', 'select', 'time']) {
        target.addEventListener(type, (event) => {
          const detail = (event as CustomEvent).detail;
          heard.push({ where, type, custom: event instanceof CustomEvent, detail: type === 'change' || type === 'input' ? detail?.name : detail });
        });
      }
    }
  });
}

type Heard = { where: string; type: string; custom: boolean; detail: unknown };
const heard = (page: Page): Promise<Heard[]> => page.evaluate(() => (window as unknown as { heard: Heard[] }).heard.splice(0));
/** The events the element itself heard, by type (each also bubbled to the document and the window). */
function atElement(events: Heard[], type: string): Heard[] {
  const here = events.filter((e) => e.where === 'element' && e.type === type);
  expect(events.filter((e) => e.where === 'window' && e.type === type)).toHaveLength(here.length);
  return here;
}

test.describe('widget', () => {
  test('<inbetween-editor> runs in its own shadow root inside a host page and reports changes', async ({ page }) => {
    await openWidget(page);
    // the editor's DOM is in the element's shadow root; the page's only .editor is its own
    expect(await page.evaluate(() => [document.querySelectorAll('.editor').length, document.querySelector('inbetween-editor')!.shadowRoot!.querySelectorAll('.editor').length])).toEqual([1, 1]);
    const key = await centerOf(page.getByTestId('key-xz-3'));
    await drag(page, key, { x: key.x + 30, y: key.y + 30 });
    // one drag, one change event (the live steps are 'input' events)
    await expect(page.getByTestId('host-changes')).toHaveText('1 change(s); the path has 6 keys.');
    await page.keyboard.press('Delete');
    await expect(page.getByTestId('host-changes')).toHaveText('2 change(s); the path has 5 keys.');
    await shoot(page, '09-widget-in-host-page');
    // a click on the host page gives the keyboard back to it: Ctrl+Z no longer undoes in the editor
    await page.getByRole('heading', { name: /host page/ }).click();
    await page.keyboard.press('Control+z');
    await page.waitForTimeout(200);
    await expect(page.getByTestId('host-changes')).toHaveText('2 change(s); the path has 5 keys.');
    // typing in the editor's own field types there (Space and Delete do not play or delete)
    const name = page.locator('.project-name');
    await name.click();
    await name.press('End');
    await name.pressSequentially(' two');
    await name.press('Enter');
    await expect(name).toHaveValue('Sample flight two');
    await expect(page.getByTestId('host-changes')).toHaveText('3 change(s); the path has 5 keys.');
  });

  test('the host hears change, input, select and time once each, with data, never the inner controls\' events', async ({ page }) => {
    await openWidget(page);
    await listen(page);
    // a checkbox: its own change and input events stay inside; the host hears the project's
    await page.getByTestId('closed').check();
    let events = await heard(page);
    expect(atElement(events, 'change')).toEqual([{ where: 'element', type: 'change', custom: true, detail: 'Sample flight' }]);
    expect(atElement(events, 'input')).toHaveLength(1);
    // a drag: live input events, one change at the end; the key is selected first
    const key = await centerOf(page.getByTestId('key-xz-2'));
    await drag(page, key, { x: key.x + 20, y: key.y - 25 });
    events = await heard(page);
    expect(atElement(events, 'change')).toHaveLength(1);
    expect(atElement(events, 'input').length).toBeGreaterThan(1);
    const selected = atElement(events, 'select');
    expect(selected).toHaveLength(1);
    expect(selected[0]!.detail).toMatchObject({ family: 'path', keyId: expect.any(String) });
    // typing in a number field and selecting its text: native input and select events, none outside
    await page.getByTestId('tick-count').selectText();
    await page.getByTestId('tick-count').pressSequentially('30');
    await page.getByTestId('tick-count').press('Enter');
    await page.waitForTimeout(200);
    events = await heard(page);
    expect(events.filter((e) => !e.custom)).toEqual([]);
    expect(events.filter((e) => e.type === 'change')).toEqual([]); // a view setting is not a change of the project
    // the playhead: seek() tells once, playback tells as it goes, pause stops the telling
    await page.evaluate(() => document.querySelector('inbetween-editor')!.seek(1.5));
    events = await heard(page);
    expect(atElement(events, 'time')).toEqual([{ where: 'element', type: 'time', custom: true, detail: { timeSec: 1.5, playing: false } }]);
    await page.evaluate(() => document.querySelector('inbetween-editor')!.play());
    await expect.poll(() => page.evaluate(() => (window as unknown as { heard: Heard[] }).heard.filter((e) => e.where === 'element').length)).toBeGreaterThan(2);
    await page.evaluate(() => document.querySelector('inbetween-editor')!.pause());
    const times = atElement(await heard(page), 'time').map((e) => (e.detail as { timeSec: number }).timeSec);
    expect(times.length).toBeGreaterThan(2);
    expect(times.every((t, i) => i === 0 || t > times[i - 1]!)).toBe(true);
    await page.waitForTimeout(200);
    expect(await heard(page)).toEqual([]);
    // the host's own setProject is no change by the user: no event; the project is the new one
    const renamed = await page.evaluate(() => {
      const element = document.querySelector('inbetween-editor')!;
      element.setProject({ ...element.getProject()!, name: 'Given by the host' });
      return element.getProject()!.name;
    });
    expect(renamed).toBe('Given by the host');
    await expect(page.locator('.project-name')).toHaveValue('Given by the host');
    expect((await heard(page)).filter((e) => e.type !== 'time')).toEqual([]);
    // a project that fails the schema is refused, naming the field
    const refused = await page.evaluate(() => {
      try {
        document.querySelector('inbetween-editor')!.setProject({ ...document.querySelector('inbetween-editor')!.getProject()!, fps: -3 });
        return 'accepted';
      } catch (error) {
        return (error as Error).message;
      }
    });
    expect(refused).toMatch(/fps/);
  });
});
