// Speed of the catalog page (docs/catalog.md) in headless Chromium, read
// from the browser's performance timeline:
//   - time to interactive: the page's `dyncomic-interactive` mark (the rows
//     in view drawn, input answered), from the navigation's start;
//   - a scroll step: from window.scrollBy(one screen) to the frame after the
//     page has drawn the rows that came into view (their trees read, their
//     pictures made), at several places of the page;
//   - a length step: a drawn row one panel longer, to the next frame;
//   - a filter step: a word in the filter box, to the next frame drawn.
// usage: node bench/explore/catalog_bench.mjs PAGE.html [RUNS]
// Targets (a 2,000-motion page): interactive <= 2000 ms, a scroll, length
// or filter step <= 100 ms. Wall-clock times: on a shared machine, run it idle.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../tests/browser/package.json'));
const puppeteer = require('puppeteer-core');
const [html, runsText] = process.argv.slice(2);
const runs = Number(runsText || 3);
const browser = await puppeteer.launch({ executablePath: process.env.DYNCOMIC_CHROMIUM || '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--disable-gpu'] });
const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const interactive = [], loads = [], scrolls = [], lengths = [], filters = [];
let rows = 0;
for (let run = 0; run < runs; ++run) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(pathToFileURL(path.resolve(html)).href, { waitUntil: 'load', timeout: 600000 });
  const t = await page.evaluate(() => ({
    interactive: performance.getEntriesByName('dyncomic-interactive')[0].startTime,
    load: performance.getEntriesByType('navigation')[0].loadEventEnd,
    rows: window.dyncomic.count(),
  }));
  rows = t.rows;
  interactive.push(t.interactive);
  loads.push(t.load);
  const times = await page.evaluate(async () => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    const settle = async () => { for (let i = 0; i < 3; ++i) await frame(); await new Promise((r) => setTimeout(r, 100)); };
    const out = { scrolls: [], lengths: [], filters: [] };
    const count = window.dyncomic.count();
    for (const at of [0, 0.25, 0.5, 0.75, 0.98]) {
      window.dyncomic.scrollTo(Math.floor(at * (count - 1)));
      await settle();
      for (let s = 0; s < 3; ++s) {
        const start = performance.now();
        window.scrollBy(0, window.innerHeight);
        // The scroll event's frame draws the rows; the one after shows them.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        out.scrolls.push(performance.now() - start);
        await settle();
      }
      const row = window.dyncomic.drawn()[2];
      if (row !== undefined) {
        for (const d of [1, -1]) {
          const start = performance.now();
          window.dyncomic.setLength(row, window.dyncomic.length(row) + d);
          await new Promise((r) => requestAnimationFrame(r));
          out.lengths.push(performance.now() - start);
          await settle();
        }
      }
    }
    const box = document.getElementById('filter');
    for (const text of ['walk', 'walk normal', 'bow', '']) {
      const start = performance.now();
      box.value = text;
      box.dispatchEvent(new Event('input'));
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      out.filters.push(performance.now() - start);
      await settle();
    }
    return out;
  });
  scrolls.push(...times.scrolls);
  lengths.push(...times.lengths);
  filters.push(...times.filters);
  await page.close();
}
await browser.close();
const line = (name, v) => `  ${name}: median ${median(v).toFixed(1)} ms, max ${Math.max(...v).toFixed(1)} ms over ${v.length}`;
console.log(`${path.basename(html)}: ${rows} rows, ${(fs.statSync(html).size / 1e6).toFixed(1)} MB, ${runs} loads`);
console.log(`  interactive (mark dyncomic-interactive): median ${median(interactive).toFixed(0)} ms, max ${Math.max(...interactive).toFixed(0)} ms; load event ${median(loads).toFixed(0)} ms`);
console.log(line('scroll step (one screen) to the frame after', scrolls));
console.log(line('length step to the next frame', lengths));
console.log(line('filter step to the frame after', filters));
