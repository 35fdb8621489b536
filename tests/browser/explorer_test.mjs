// The explorer page (`dyncomic explore`, docs/explorer.md) in a real
// browser: headless Chromium (the system's, /usr/bin/chromium) driven by
// puppeteer-core, on real motions.
//
// usage: node explorer_test.mjs DYNCOMIC_EXE SHARED_DATA_DIR EXAMPLE_MOTION
// Exits 0 when every check holds, 1 when one fails; prints "SKIP: why" and
// exits 0 when Chromium or the shared data are absent (CTest reads the
// word SKIP and reports the test skipped).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { inkInBoxes, openOffline } from './support.mjs';

const [exe, shared, example] = process.argv.slice(2);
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
if (!shared || !fs.existsSync(shared)) {
  console.log(`SKIP: ${shared} is absent (clone the project beside ../shared to run it)`);
  process.exit(0);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'dyncomic-browser-'));
let failures = 0;
function check(ok, what) {
  if (ok) return;
  ++failures;
  console.log('FAIL: ' + what);
}
const run = (args) => execFileSync(exe, args, { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'pipe'] });

// The frame ranges of a plan's panels, in reading order.
function planRanges(plan) {
  const out = [];
  for (const page of plan.pages) for (const row of page.rows) for (const p of row.panels) out.push([p.first, p.last]);
  return out;
}

const motions = [
  { file: path.join(shared, 'bandai-1/data/dataset-1_walk_normal_001.bvh'), name: 'walk' },
  { file: path.join(shared, 'cmu-131/131_03.bvh'), name: 'cmu' },
  { file: example, name: 'example' },
];

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--allow-file-access-from-files', '--no-first-run', '--no-default-browser-check'],
});
try {
  for (const motion of motions) {
    if (!fs.existsSync(motion.file)) { check(false, `${motion.file} is missing`); continue; }
    const html = path.join(work, motion.name + '.html');
    run(['explore', motion.file, '-o', html]);
    const bytes = fs.statSync(html).size;
    console.log(`${motion.name}: ${path.basename(motion.file)} page ${(bytes / 1024).toFixed(0)} KB`);
    if (motion.name === 'walk') check(bytes <= 300 * 1024, `a bandai-1 clip's page is ${bytes} bytes, more than 300 KB`);

    const { page, requests, errors } = await openOffline(browser, html);

    // §6.1: for every k the page's panels are `comic --panels k`'s.
    const leaves = await page.evaluate(() => window.dyncomic.leafCount());
    const ks = [];
    for (let k = 1; k <= leaves; ++k) ks.push(k);
    const screen = await page.evaluate((ks) => ks.map((k) => {
      window.dyncomic.setLength(k);
      return window.dyncomic.panels().map((p) => [p.first, p.last]);
    }), ks);
    let mismatches = 0;
    for (const k of ks) {
      const plan = JSON.parse(run(['comic', motion.file, '--panels', String(k), '--plan', '-']));
      if (JSON.stringify(planRanges(plan)) !== JSON.stringify(screen[k - 1])) {
        ++mismatches;
        if (mismatches <= 3) console.log(`  k=${k}: page ${JSON.stringify(screen[k - 1])} plan ${JSON.stringify(planRanges(plan))}`);
      }
    }
    check(mismatches === 0, `${motion.name}: ${mismatches} of ${leaves} lengths differ from comic --panels k`);
    console.log(`  ${leaves} lengths compared with comic --panels k: ${mismatches} differ`);

    // Expanding a panel shows its two children in its place.
    const expansion = await page.evaluate(() => {
      const d = window.dyncomic;
      d.setLength(1);
      const before = d.panels();
      const ok = d.expand(before[0].node);
      const after = d.panels();
      return { ok, before, after };
    });
    const [left, right] = expansion.after;
    check(expansion.ok && expansion.after.length === (leaves > 1 ? 2 : 1), `${motion.name}: expanding the root gives ${expansion.after.length} panels`);
    if (leaves > 1) {
      check(left.first === expansion.before[0].first && left.last + 1 === right.first && right.last === expansion.before[0].last,
            `${motion.name}: the root's children ${JSON.stringify(expansion.after)} do not split ${JSON.stringify(expansion.before)}`);
      // Clicking a panel expands it too; its collapse control folds the pair back.
      await page.evaluate(() => window.dyncomic.setLength(2));
      const shownBefore = await page.evaluate(() => window.dyncomic.panels().length);
      const target = await page.evaluate(() => window.dyncomic.panels().find((p) => p.last > p.first + 1 && document.querySelector(`.panel[data-node="${p.node}"]:not(.leaf)`))?.node ?? -1);
      if (target >= 0) {
        await page.click(`.panel[data-node="${target}"] .box`);
        const afterClick = await page.evaluate(() => window.dyncomic.panels().length);
        check(afterClick === shownBefore + 1, `${motion.name}: a click on panel ${target} gave ${afterClick} panels, not ${shownBefore + 1}`);
        await page.evaluate((t) => window.dyncomic.collapse(t), target);
        const afterCollapse = await page.evaluate(() => window.dyncomic.panels().length);
        check(afterCollapse === shownBefore, `${motion.name}: collapsing ${target} gave ${afterCollapse} panels`);
      }
      // Keyboard: + lengthens, − shortens, Enter on a focused panel expands it.
      await page.evaluate(() => window.dyncomic.setLength(2));
      await page.focus('body');
      await page.keyboard.press('Equal');
      check(await page.evaluate(() => window.dyncomic.panels().length) === Math.min(3, leaves), `${motion.name}: + did not lengthen`);
      await page.keyboard.press('Minus');
      check(await page.evaluate(() => window.dyncomic.panels().length) === 2, `${motion.name}: − did not shorten`);
      const first = await page.evaluate(() => window.dyncomic.panels()[0]);
      if (first.last > first.first) {
        const isLeaf = await page.$eval(`.panel[data-node="${first.node}"]`, (e) => e.classList.contains('leaf'));
        if (!isLeaf) {
          await page.focus(`.panel[data-node="${first.node}"]`);
          await page.keyboard.press('Enter');
          check(await page.evaluate(() => window.dyncomic.panels().length) === 3, `${motion.name}: Enter did not expand the focused panel`);
        }
      }
      // The playhead marks the panel that holds it.
      const mid = await page.evaluate(() => { const p = window.dyncomic.panels(); const m = p[p.length - 1]; window.dyncomic.setPlayhead(m.first); return m.node; });
      check(await page.$eval(`.panel[data-node="${mid}"]`, (e) => e.classList.contains('current')), `${motion.name}: the playhead's panel is not marked`);
    }

    // Fit (§6.3): a narrower window wraps the same panels into more rows.
    if (leaves >= 6) {
      const rowsAt = async (width) => {
        await page.setViewport({ width, height: 900 });
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        return page.evaluate(() => new Set([...document.querySelectorAll('#comic .panel')].map((e) => e.style.top)).size);
      };
      await page.evaluate((k) => window.dyncomic.setLength(k), Math.min(leaves, 8));
      const wide = await rowsAt(1600), narrow = await rowsAt(600);
      check(narrow > wide, `${motion.name}: ${wide} rows at 1600 px and ${narrow} at 600 px`);
      await page.setViewport({ width: 1200, height: 900 });
    }

    // The drag handle at the comic's end: dragging it right lengthens the comic.
    if (leaves >= 5) {
      await page.evaluate(() => { window.scrollTo(0, 0); window.dyncomic.setLength(2); });
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const box = await (await page.$('#comic .handle')).boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 3 * 24 + 4, box.y + box.height / 2, { steps: 4 });
      await page.mouse.up();
      const dragged = await page.evaluate(() => window.dyncomic.panels().length);
      check(dragged === 5, `${motion.name}: dragging the handle 3 steps gave ${dragged} panels, not 5`);
    }

    // Play: the playhead moves and the panel under it draws the figure.
    {
      await page.evaluate(() => window.dyncomic.setPlayhead(0));
      await page.click('#play');
      await new Promise((r) => setTimeout(r, 400));
      const played = await page.evaluate(() => ({ at: window.dyncomic.playhead(), live: document.querySelector('.panel.current .live')?.childElementCount ?? 0 }));
      await page.click('#play');
      check(played.at > 0 && played.live > 0, `${motion.name}: play reached frame ${played.at}, ${played.live} live strokes`);
    }

    // Back to print: the printed --cut command reproduces the screen's panels.
    const k = Math.max(1, Math.min(leaves, Math.round(leaves / 2)));
    const state = await page.evaluate((k) => {
      const d = window.dyncomic;
      d.setLength(k);
      const p = d.panels();
      for (const panel of p) if (d.expand(panel.node)) break;  // off the sequence: a hand-picked cut
      return { panels: d.panels().map((q) => [q.first, q.last]), cut: d.cut(), command: d.command() };
    }, k);
    const words = state.command.split(' ');
    check(words[0] === 'dyncomic' && words[1] === 'comic' && words.includes('--cut') && words.includes('-o'), `${motion.name}: the command ${state.command}`);
    const cutWord = words[words.indexOf('--cut') + 1];
    check(cutWord === state.cut, `${motion.name}: the command's cut ${cutWord} is not cut() ${state.cut}`);
    const pdf = path.join(work, motion.name + '.pdf');
    // Run what the page shows, but for the output name (the words are the
    // motion's path and plain options: no word needs a shell).
    const args = words.slice(1, words.indexOf('-o'));
    args[1] = motion.file;
    const printedPlan = JSON.parse(run([...args, '--plan', '-', '-o', pdf]));
    check(JSON.stringify(planRanges(printedPlan)) === JSON.stringify(state.panels), `${motion.name}: the printed comic's panels differ from the screen's`);
    check(fs.existsSync(pdf) && fs.statSync(pdf).size > 1000, `${motion.name}: no PDF printed`);
    // The plan file the page offers holds the same cut, for --cut @FILE.
    const planFile = await page.evaluate(() => new Promise((resolve) => {
      const click = HTMLAnchorElement.prototype.click;
      HTMLAnchorElement.prototype.click = function () {
        HTMLAnchorElement.prototype.click = click;
        resolve({ href: this.href, name: this.download });
      };
      document.getElementById('download').click();
    }));
    const planText = decodeURIComponent(planFile.href.slice(planFile.href.indexOf(',') + 1));
    const planPath = path.join(work, planFile.name);
    fs.writeFileSync(planPath, planText);
    const fromFile = JSON.parse(run(['comic', motion.file, '--cut', '@' + planPath, '--plan', '-']));
    check(JSON.stringify(planRanges(fromFile)) === JSON.stringify(state.panels), `${motion.name}: the plan file ${planFile.name} does not print the screen's panels`);

    // Ink in every panel of a screenshot of the default view.
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => window.dyncomic !== undefined);
    await page.evaluate(() => window.dyncomic.setLength(Math.min(6, window.dyncomic.leafCount())));
    // Pictures are drawn as panels come into view: two frames later they are.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const boxes = await page.evaluate(() => [...document.querySelectorAll('#comic .panel')].map((e) => {
      const r = e.querySelector('.box').getBoundingClientRect();
      return { x: r.x, y: r.y + window.scrollY, w: r.width, h: r.height };
    }));
    const shot = path.join(work, motion.name + '.png');
    await page.screenshot({ path: shot, fullPage: true });
    const inked = await inkInBoxes(page, shot, boxes, 8);
    check(inked.length > 0 && inked.every((n) => n > 50), `${motion.name}: panels without ink: ${JSON.stringify(inked)}`);
    console.log(`  ink in ${inked.length} panels: ${inked.join(' ')} pixels`);

    check(requests.length === 0, `${motion.name}: network requests ${JSON.stringify(requests)}`);
    check(errors.length === 0, `${motion.name}: console errors ${JSON.stringify(errors)}`);
    await page.close();
  }

  // A hostile title does nothing: it shows as text, runs no script.
  {
    const hostile = '<img src=x onerror="window.__pwned=1"></script><script>window.__pwned=2</script>\u2028&amp;';
    const html = path.join(work, 'hostile.html');
    run(['explore', example, '-o', html, '--title', hostile]);
    const page = await browser.newPage();
    const requests = [], errors = [];
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      if (request.url() === pathToFileURL(html).href || request.url().startsWith('data:')) return request.continue();
      requests.push(request.url());
      request.abort();
    });
    page.on('pageerror', (error) => errors.push(String(error)));
    page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
    await page.goto(pathToFileURL(html).href, { waitUntil: 'load' });
    await page.waitForFunction(() => window.dyncomic !== undefined);
    const seen = await page.evaluate(() => ({ pwned: window.__pwned, h1: document.getElementById('title').textContent, images: document.images.length }));
    check(seen.pwned === undefined && seen.images === 0, `hostile title ran: ${JSON.stringify(seen)}`);
    check(seen.h1 === hostile, `hostile title shows as ${JSON.stringify(seen.h1)}`);
    check(requests.length === 0 && errors.length === 0, `hostile title: requests ${requests} errors ${errors}`);
    console.log('hostile title: shown as text, nothing ran');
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
