// What the browser tests share: a page opened offline, and how much ink a
// screenshot shows in each of its panels.
import fs from 'node:fs';
import { pathToFileURL } from 'node:url';

// Opens `file` in a new 1200 × 900 tab of `browser` and waits for its
// script API. Every request but the page itself and the data: URLs it makes
// is aborted and recorded in `requests`; console errors and warnings and
// uncaught exceptions go to `errors` (a page must make neither).
export async function openOffline(browser, file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 900 });
  const requests = [], errors = [];
  await page.setRequestInterception(true);
  page.on('request', (request) => {
    const url = request.url();
    if (url === pathToFileURL(file).href || url.startsWith('data:')) return request.continue();
    requests.push(url);
    request.abort();
  });
  page.on('console', (message) => { if (message.type() === 'error' || message.type() === 'warn') errors.push(message.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.dyncomic !== undefined);
  return { page, requests, errors };
}

// The number of pixels clearly darker or more coloured than the panel's
// paper (a channel below 160) in each box of `boxes` ({x, y, w, h}, page
// pixels) of the screenshot `png` (a file), `margin` px inside the box so
// that its frame does not count. Decoded by the page itself (a canvas), so
// no image library is needed.
export async function inkInBoxes(page, png, boxes, margin) {
  const url = 'data:image/png;base64,' + fs.readFileSync(png).toString('base64');
  return page.evaluate(async (url, boxes, margin) => {
    const image = new Image();
    image.src = url;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width; canvas.height = image.height;
    const g = canvas.getContext('2d', { willReadFrequently: true });
    g.drawImage(image, 0, 0);
    return boxes.map((b) => {
      const data = g.getImageData(Math.round(b.x + margin), Math.round(b.y + margin),
                                  Math.max(1, Math.round(b.w - 2 * margin)),
                                  Math.max(1, Math.round(b.h - 2 * margin))).data;
      let ink = 0;
      for (let i = 0; i < data.length; i += 4) if (Math.min(data[i], data[i + 1], data[i + 2]) < 160) ++ink;
      return ink;
    });
  }, url, boxes, margin);
}
