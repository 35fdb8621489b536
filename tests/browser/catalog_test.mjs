// The catalog page (`dyncomic catalog ... -o PAGE.html`, docs/catalog.md) in
// a real browser: headless Chromium (the system's, /usr/bin/chromium)
// driven by puppeteer-core, on a small library of real motions.
//
// usage: node catalog_test.mjs DYNCOMIC_EXE SHARED_DATA_DIR
// Exits 0 when every check holds, 1 when one fails; prints "SKIP: why" and
// exits 0 when Chromium, puppeteer-core or the shared data are absent.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { inkInBoxes, openOffline } from './support.mjs';

const [exe, shared] = process.argv.slice(2);
const chromium = process.env.DYNCOMIC_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(chromium)) {
  console.log(`SKIP: no Chromium at ${chromium} (install the Debian package chromium)`);
  process.exit(0);
}
let puppeteer;
try {
  puppeteer = (await import('puppeteer-core')).default;
} catch {
  console.log('SKIP: puppeteer-core is not installed (run npm ci in tests/browser)');
  process.exit(0);
}
if (!shared || !fs.existsSync(path.join(shared, 'bandai-1/data'))) {
  console.log(`SKIP: ${shared}/bandai-1 is absent (clone the project beside ../shared to run it)`);
  process.exit(0);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'dyncomic-catalog-'));
let failures = 0;
function check(ok, what) {
  if (ok) return;
  ++failures;
  console.log('FAIL: ' + what);
}
const run = (args) => execFileSync(exe, args, { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'pipe'] });
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

// Six real motions, with titles, descriptions and tags to filter by.
const data = path.join(shared, 'bandai-1/data');
const library = [
  ['dataset-1_walk_normal_001.bvh', 'Walk, normal', 'a plain walk forward', 'walk locomotion'],
  ['dataset-1_run_normal_001.bvh', 'Run, normal', 'running, "quoted", with a comma', 'run locomotion'],
  ['dataset-1_bow_active_001.bvh', 'Bow, active', 'a quick bow', 'gesture greeting'],
  ['dataset-1_bye_normal_001.bvh', 'Bye', 'waving good-bye', 'gesture wave'],
  ['dataset-1_kick_normal_001.bvh', 'Kick', 'a front kick', 'fight'],
  ['dataset-1_walk-left_normal_001.bvh', 'Walk left', 'a walk to the left', 'walk locomotion'],
];
const csvField = (text) => '"' + text.replaceAll('"', '""') + '"';
const manifest = (repeat) => {
  let out = 'path,title,description,tags\n';
  for (let r = 0; r < repeat; ++r) {
    for (const [file, title, description, tags] of library)
      out += [path.join(data, file), title + (repeat > 1 ? ' #' + r : ''), description, tags].map(csvField).join(',') + '\n';
  }
  return out;
};
for (const [file] of library) {
  if (!fs.existsSync(path.join(data, file))) {
    console.log(`SKIP: ${file} is absent from ${data}`);
    process.exit(0);
  }
}
fs.writeFileSync(path.join(work, 'six.csv'), manifest(1));
fs.writeFileSync(path.join(work, 'sixty.csv'), manifest(10));
const cache = path.join(work, 'cache');
const html = path.join(work, 'lib.html');
const planPath = path.join(work, 'lib.json');
// --sort duration: the page keeps the book's order, which is not the manifest's.
run(['catalog', '--manifest', path.join(work, 'six.csv'), '-o', html, '--plan', planPath, '--cache', cache, '--quiet', '--sort', 'duration']);
const plan = JSON.parse(fs.readFileSync(planPath, 'utf8'));
console.log(`six motions: page ${(fs.statSync(html).size / 1024).toFixed(0)} KB`);

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--allow-file-access-from-files', '--no-first-run', '--no-default-browser-check'],
});
const open = (file) => openOffline(browser, file);
const twoFrames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
try {
  const { page, requests, errors } = await open(html);
  const rows = await page.evaluate(() => window.dyncomic.count());
  check(rows === plan.motions.length && rows === library.length, `${rows} rows, the plan has ${plan.motions.length}`);

  // Every row starts as the book's comic: the plan's panels, in the book's order.
  for (let i = 0; i < rows; ++i) {
    const shown = await page.evaluate((i) => ({ m: window.dyncomic.motion(i), p: window.dyncomic.panels(i) }), i);
    const planned = plan.motions[i];
    check(shown.m.path === planned.path, `row ${i} is ${shown.m.path}, the book's ${planned.path}`);
    check(same(shown.p.map((p) => [p.first, p.last]), planned.panels.map((p) => [p.first, p.last])),
          `row ${i} (${path.basename(planned.path)}): panels ${JSON.stringify(shown.p.map((p) => [p.first, p.last]))}, the plan's ${JSON.stringify(planned.panels.map((p) => [p.first, p.last]))}`);
    // What the document shows of it: as many panels as the plan.
    const drawnPanels = await page.evaluate((i) => document.querySelectorAll(`.row[data-row="${i}"] .panel`).length, i);
    check(drawnPanels === planned.panels.length, `row ${i}: ${drawnPanels} panels in the document, ${planned.panels.length} planned`);
  }

  // §6.1: a row of length k is `comic --panels k`'s comic of that motion,
  // for k = 1, 2, the book's length ± 1 and every leaf.
  let compared = 0;
  for (let i = 0; i < rows; ++i) {
    const file = plan.motions[i].path;
    const leaves = await page.evaluate((i) => window.dyncomic.leafCount(i), i);
    const initial = plan.motions[i].panels.length;
    const ks = [...new Set([1, 2, initial - 1, initial + 1, leaves].filter((k) => k >= 1 && k <= leaves))];
    for (const k of ks) {
      const screen = await page.evaluate((i, k) => { window.dyncomic.setLength(i, k); return window.dyncomic.panels(i).map((p) => [p.first, p.last]); }, i, k);
      const comic = JSON.parse(run(['comic', file, '--panels', String(k), '--plan', '-']));
      const ranges = [];
      for (const p of comic.pages) for (const r of p.rows) for (const q of r.panels) ranges.push([q.first, q.last]);
      check(same(screen, ranges), `row ${i} (${path.basename(file)}) k=${k}: page ${JSON.stringify(screen)}, comic --panels ${JSON.stringify(ranges)}`);
      ++compared;
      const inDocument = await page.evaluate((i) => document.querySelectorAll(`.row[data-row="${i}"] .panel`).length, i);
      check(inDocument === k, `row ${i} k=${k}: ${inDocument} panels in the document`);
    }
    await page.evaluate((i, k) => window.dyncomic.setLength(i, k), i, initial);
  }
  console.log(`  ${compared} lengths compared with comic --panels k`);

  // Dragging a row's right edge three steps lengthens it by three; the
  // keyboard on the edge and the row's + and − buttons step it by one.
  {
    // The row of most leaves, from 2 panels.
    const leafCounts = await page.evaluate(() => [...Array(window.dyncomic.count()).keys()].map((i) => window.dyncomic.leafCount(i)));
    const i = leafCounts.indexOf(Math.max(...leafCounts));
    check(leafCounts[i] >= 6, `the longest row has ${leafCounts[i]} leaves`);
    const initial = await page.evaluate((i) => window.dyncomic.length(i), i);
    await page.evaluate((i) => window.dyncomic.setLength(i, 2), i);
    const before = 2;
    const edge = await page.$(`.row[data-row="${i}"] .edge`);
    const box = await edge.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 3 * 24 + 4, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    const dragged = await page.evaluate((i) => window.dyncomic.length(i), i);
    check(dragged === before + 3, `dragging row ${i}'s edge 3 steps: ${before} → ${dragged} panels`);
    // The edge is at the end of the longer comic now: two steps back.
    const moved = await (await page.$(`.row[data-row="${i}"] .edge`)).boundingBox();
    await page.mouse.move(moved.x + moved.width / 2, moved.y + moved.height / 2);
    await page.mouse.down();
    await page.mouse.move(moved.x + moved.width / 2 - 2 * 24 - 4, moved.y + moved.height / 2, { steps: 4 });
    await page.mouse.up();
    const back = await page.evaluate((i) => window.dyncomic.length(i), i);
    check(back === before + 1, `dragging row ${i}'s edge 2 steps back: ${back} panels, not ${before + 1}`);
    await page.focus(`.row[data-row="${i}"] .edge`);
    await page.keyboard.press('ArrowRight');
    check(await page.evaluate((i) => window.dyncomic.length(i), i) === before + 2, 'ArrowRight on the edge did not lengthen');
    await page.keyboard.press('Home');
    check(await page.evaluate((i) => window.dyncomic.length(i), i) === 1, 'Home on the edge did not give 1 panel');
    await page.click(`.row[data-row="${i}"] .longer`);
    check(await page.evaluate((i) => window.dyncomic.length(i), i) === 2, 'the row\'s + did not lengthen');
    await page.click(`.row[data-row="${i}"] .shorter`);
    check(await page.evaluate((i) => window.dyncomic.length(i), i) === 1, 'the row\'s − did not shorten');
    const label = await page.$eval(`.row[data-row="${i}"] .edge`, (e) => [e.getAttribute('role'), e.getAttribute('aria-label'), e.getAttribute('aria-valuenow')]);
    check(label[0] === 'slider' && label[1].length > 10 && label[2] === '1', `the edge's accessible name and value: ${JSON.stringify(label)}`);
    await page.evaluate((i, k) => window.dyncomic.setLength(i, k), i, initial);
  }

  // The filter: titles, descriptions and tags; the rows it leaves out are not drawn.
  {
    const expect = (words) => plan.motions.map((m, i) => [i, library.find((e) => path.join(data, e[0]) === m.path)])
      .filter(([, e]) => words.every((w) => (e[1] + '\n' + e[2] + '\n' + e[3]).toLowerCase().includes(w))).map(([i]) => i);
    for (const text of ['locomotion', 'WALK', 'greeting', 'good-bye', 'walk left', 'comma', 'no such motion']) {
      await page.click('#filter', { clickCount: 3 });
      await page.keyboard.press('Backspace');
      await page.type('#filter', text);
      await twoFrames(page);
      const state = await page.evaluate(() => ({ shown: window.dyncomic.shown(), drawn: window.dyncomic.drawn(),
        inDocument: [...document.querySelectorAll('#rows .row')].map((e) => Number(e.dataset.row)).sort((a, b) => a - b),
        count: document.getElementById('count').textContent }));
      const wanted = expect(text.toLowerCase().split(/\s+/));
      check(same(state.shown, wanted), `filter "${text}": rows ${JSON.stringify(state.shown)}, expected ${JSON.stringify(wanted)}`);
      check(same(state.inDocument, wanted), `filter "${text}": rows in the document ${JSON.stringify(state.inDocument)}`);
      check(state.count.startsWith(String(wanted.length)), `filter "${text}": the count says ${state.count}`);
    }
    check(await page.evaluate(() => window.dyncomic.filter('')) === rows, 'clearing the filter does not show every row');
  }

  // Ink in every drawn panel of a screenshot.
  {
    await page.evaluate(() => window.scrollTo(0, 0));
    await twoFrames(page);
    const boxes = await page.evaluate(() => [...document.querySelectorAll('#rows .panel')].map((e) => {
      const r = e.getBoundingClientRect();
      return { x: r.x, y: r.y + window.scrollY, w: r.width, h: r.height };
    }).filter((b) => b.y + b.h < 900 && b.x + b.w < 1200));
    const shot = path.join(work, 'lib.png');
    await page.screenshot({ path: shot });
    const inked = await inkInBoxes(page, shot, boxes, 6);
    check(inked.length > 0 && inked.every((n) => n > 30), `panels without ink: ${JSON.stringify(inked)}`);
    console.log(`  ink in ${inked.length} panels on screen`);
  }
  check(requests.length === 0, `network requests ${JSON.stringify(requests)}`);
  check(errors.length === 0, `console errors ${JSON.stringify(errors)}`);
  await page.close();

  // Sixty rows (the six, ten times, from the cache): only the rows near the
  // window are in the document, and scrolling brings the others in.
  {
    const big = path.join(work, 'sixty.html');
    run(['catalog', '--manifest', path.join(work, 'sixty.csv'), '-o', big, '--cache', cache, '--quiet']);
    const { page, requests, errors } = await open(big);
    const first = await page.evaluate(() => ({ count: window.dyncomic.count(), drawn: window.dyncomic.drawn() }));
    check(first.count === 60, `sixty rows: the page has ${first.count}`);
    check(first.drawn.length > 0 && first.drawn.length < 40 && first.drawn[0] === 0, `sixty rows: drawn at the top ${JSON.stringify(first.drawn)}`);
    await page.evaluate(() => window.dyncomic.scrollTo(50));
    await twoFrames(page);
    const later = await page.evaluate(() => ({ drawn: window.dyncomic.drawn(), inDocument: document.querySelectorAll('#rows .row').length }));
    check(later.drawn.includes(50) && !later.drawn.includes(0) && later.inDocument === later.drawn.length,
          `sixty rows: drawn after scrolling to row 50 ${JSON.stringify(later.drawn)}`);
    check(requests.length === 0 && errors.length === 0, `sixty rows: requests ${requests} errors ${errors}`);
    console.log(`  sixty rows: ${first.drawn.length} drawn at the top, ${later.drawn.length} at row 50`);
    await page.close();
  }
} finally {
  await browser.close();
  fs.rmSync(work, { recursive: true, force: true });
}
if (failures) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('all checks hold');
