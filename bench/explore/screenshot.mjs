// A screenshot of an explorer page (docs/explorer.png) or of a catalog page
// (docs/catalog.png; PANELS and PLAYHEAD are for the explorer):
//   node bench/explore/screenshot.mjs PAGE.html OUT.png [PANELS] [PLAYHEAD]
// Uses tests/browser's puppeteer-core and the system Chromium.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../tests/browser/package.json'));
const puppeteer = require('puppeteer-core');
const [html, out, panels, playhead] = process.argv.slice(2);
const browser = await puppeteer.launch({ executablePath: process.env.DYNCOMIC_CHROMIUM || '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--disable-gpu'] });
const page = await browser.newPage();
await page.setViewport({ width: 1100, height: 760 });
await page.goto(pathToFileURL(path.resolve(html)).href, { waitUntil: 'load' });
await page.evaluate((k, f) => {
  // A catalog page (docs/catalog.md) has rows, each its own length: shown as written.
  if (window.dyncomic.count) return;
  if (k) window.dyncomic.setLength(Number(k));
  if (f) window.dyncomic.setPlayhead(Number(f));
}, panels, playhead);
await page.screenshot({ path: out });
await browser.close();
