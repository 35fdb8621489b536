// Speed of the explorer page (docs/explorer.md) in headless Chromium, read
// from the browser's performance timeline:
//   - time to interactive: the page's `dyncomic-interactive` mark (its first
//     view drawn, input answered), from the navigation's start;
//   - a slider step: from the slider's input event to the next frame drawn
//     (the script, style, layout and paint of the new comic), for steps of
//     one panel up and down the sequence at several lengths, each from a
//     settled page (the pictures in view drawn).
// usage: node bench/explore/explorer_bench.mjs PAGE.html [RUNS]
// Targets (on the 10-minute motion's page): interactive <= 1000 ms, a step
// <= 50 ms. Wall-clock times: on a shared machine, run it idle.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../tests/browser/package.json'));
const puppeteer = require('puppeteer-core');
const [html, runsText] = process.argv.slice(2);
const runs = Number(runsText || 3);
const browser = await puppeteer.launch({ executablePath: process.env.DYNCOMIC_CHROMIUM || '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--disable-gpu'] });
const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const interactive = [], loads = [], steps = [];
for (let run = 0; run < runs; ++run) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(pathToFileURL(path.resolve(html)).href, { waitUntil: 'load' });
  const t = await page.evaluate(() => ({
    interactive: performance.getEntriesByName('dyncomic-interactive')[0].startTime,
    load: performance.getEntriesByType('navigation')[0].loadEventEnd,
    leaves: window.dyncomic.leafCount(),
  }));
  interactive.push(t.interactive);
  loads.push(t.load);
  const times = await page.evaluate(async (leaves) => {
    const slider = document.getElementById('length');
    const out = [];
    const nextFrame = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    const settle = async () => { for (let i = 0; i < 5; ++i) await nextFrame(); await new Promise((r) => setTimeout(r, 200)); };
    for (const k of [2, 10, 50, Math.round(leaves / 4), Math.round(leaves / 2), leaves - 1]) {
      // Settle at k (its pictures drawn), then one step up and one back.
      window.dyncomic.setLength(k);
      await settle();
      for (const to of [k + 1, k]) {
        slider.value = to;
        performance.mark('step-start');
        slider.dispatchEvent(new Event('input'));
        await new Promise((r) => requestAnimationFrame(r));  // the frame that draws it
        performance.mark('step-end');
        out.push({ k: to, ms: performance.measure('step', 'step-start', 'step-end').duration });
        await settle();
      }
    }
    return out;
  }, t.leaves);
  steps.push(...times);
  await page.close();
}
await browser.close();
console.log(`${path.basename(html)}: ${runs} loads`);
console.log(`  interactive (mark dyncomic-interactive): median ${median(interactive).toFixed(0)} ms, max ${Math.max(...interactive).toFixed(0)} ms; load event ${median(loads).toFixed(0)} ms`);
console.log(`  slider step to the next frame: median ${median(steps.map((s) => s.ms)).toFixed(1)} ms, max ${Math.max(...steps.map((s) => s.ms)).toFixed(1)} ms over ${steps.length} steps`);
const worst = steps.reduce((a, b) => (b.ms > a.ms ? b : a));
const over = steps.filter((s) => s.ms > 50);
console.log(`  steps over 50 ms: ${over.length}${over.length ? ' (' + over.map((s) => s.k + ' panels ' + s.ms.toFixed(0) + ' ms').join(', ') + ')' : ''}`);
console.log(`  slowest step: to ${worst.k} panels, ${worst.ms.toFixed(1)} ms`);
