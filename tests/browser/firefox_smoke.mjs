// The explorer and catalog pages in Firefox: a smoke check that each opens
// from disk (file://) in headless Firefox ESR and its script draws the
// comic. Firefox takes a screenshot of the loaded page (--screenshot); the
// check reads the PNG and counts strongly coloured pixels below the header:
// the trajectories, drawn by the page's script from its data only, so an
// error in the script leaves none.
//
// usage: node firefox_smoke.mjs DYNCOMIC_EXE EXAMPLE_MOTION
// Exits 0 when both pages are drawn, 1 when one is not; prints "SKIP: why"
// and exits 0 when firefox-esr is absent.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

const [exe, example] = process.argv.slice(2);
const firefox = process.env.DYNCOMIC_FIREFOX || '/usr/bin/firefox-esr';
if (!fs.existsSync(firefox)) {
  console.log(`SKIP: no Firefox at ${firefox} (install the Debian package firefox-esr)`);
  process.exit(0);
}
// Pixels whose channels differ by more than this are colour, not grey ink or paper.
const COLOURED = 80;
// Below the pages' headers (title, controls), CSS px of the 1200 × 900 window.
const BELOW_HEADER = 100;
// A drawn page has thousands; a page whose script failed has none.
const MIN_COLOURED = 200;

// The RGB(A) pixels of an 8-bit PNG (what Firefox writes), unfiltered.
function readPng(file) {
  const bytes = fs.readFileSync(file);
  let at = 8, width = 0, height = 0, channels = 0;
  const data = [];
  while (at < bytes.length) {
    const length = bytes.readUInt32BE(at);
    const type = bytes.toString('latin1', at + 4, at + 8);
    const body = bytes.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || (body[9] !== 2 && body[9] !== 6) || body[12] !== 0) throw new Error('not an 8-bit RGB(A) PNG');
      channels = body[9] === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      data.push(body);
    }
    at += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 0xff;
    }
  }
  return { width, height, channels, pixels: out };
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'dyncomic-firefox-'));
let failures = 0;
try {
  const pages = {
    explorer: ['explore', example, '-o', path.join(work, 'explorer.html')],
    catalog: ['catalog', example, example, '-o', path.join(work, 'catalog.html'), '--no-cache', '--quiet'],
  };
  for (const [name, args] of Object.entries(pages)) {
    execFileSync(exe, args, { stdio: ['ignore', 'ignore', 'pipe'] });
    const html = args[args.indexOf('-o') + 1];
    const png = path.join(work, name + '.png');
    const profile = path.join(work, 'profile-' + name);
    fs.mkdirSync(profile);
    execFileSync(firefox, ['--headless', '--no-remote', '--profile', profile, '--window-size=1200,900', '--screenshot', png, pathToFileURL(html).href],
                 { stdio: ['ignore', 'ignore', 'ignore'], timeout: 150000, env: { ...process.env, HOME: work, MOZ_HEADLESS: '1' } });
    if (!fs.existsSync(png)) {
      ++failures;
      console.log(`FAIL: ${name}: Firefox wrote no screenshot`);
      continue;
    }
    const image = readPng(png);
    let coloured = 0;
    for (let y = BELOW_HEADER; y < image.height; ++y) {
      for (let x = 0; x < image.width; ++x) {
        const i = (y * image.width + x) * image.channels;
        const r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
        if (Math.max(r, g, b) - Math.min(r, g, b) > COLOURED) ++coloured;
      }
    }
    console.log(`${name}: ${image.width} × ${image.height} screenshot, ${coloured} coloured pixels below the header`);
    if (coloured < MIN_COLOURED) {
      ++failures;
      console.log(`FAIL: ${name}: the page's comic is not drawn in Firefox (${coloured} coloured pixels)`);
    }
  }
} finally {
  fs.rmSync(work, { recursive: true, force: true });
}
if (failures) process.exit(1);
console.log('both pages drawn in Firefox');
