// What every browser test shares: the page's folder served on 127.0.0.1 by a static server in
// this process, Debian's chromium headless driven by puppeteer-core (which downloads no
// browser), the native programs run for the reference, and PNGs decoded here, outside the
// browser. Waits are for states the page reports (window.tempusPage), never for time.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, createReadStream, existsSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { PNG } from 'pngjs';
import puppeteer from 'puppeteer-core';

export const env = {
  pageDir: process.env.TEMPUS_PAGE_DIR,
  tempus: process.env.TEMPUS_PROGRAM,
  gmr27: process.env.GMR27_PROGRAM,
  surfsup: process.env.SURFSUP_PROGRAM,
  source: process.env.TEMPUS_SOURCE_DIR,
  work: process.env.TEMPUS_WORK_DIR,
};
mkdirSync(env.work, { recursive: true });

export function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

export function check(condition, message) {
  if (!condition) fail(message);
}

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json',
                '.wasm': 'application/wasm', '.data': 'application/octet-stream' };

function serve(folder) {
  const root = resolve(folder);
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^\/+/, '');
    const file = join(root, path === '' ? 'index.html' : path);
    if (!file.startsWith(root) || !existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'Content-Type': TYPES[extname(file)] || 'application/octet-stream' });
    createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Runs `body(page, url)` with the page served and a fresh headless chromium; always cleans up.
export async function withPage(body, viewport = { width: 1400, height: 900 }) {
  check(env.pageDir && existsSync(join(env.pageDir, 'tempus_page.wasm')),
        `the page is not built in '${env.pageDir}': cmake --preset web && cmake --build --preset web`);
  const server = await serve(env.pageDir);
  const profile = mkdtempSync(join(tmpdir(), 'tempus-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: '/usr/bin/chromium', headless: true, userDataDir: profile, protocolTimeout: 600000,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--font-render-hinting=none'],
  });
  try {
    const page = await browser.newPage();
    await page.setViewport(viewport);
    page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
    await body(page, `http://127.0.0.1:${server.address().port}/`);
  } finally {
    await browser.close();
    server.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

// Waits until the page's reported state satisfies `predicate` (a function of window.tempusPage);
// an error the page reports ends the wait at once.
export async function waitFor(page, predicate, what) {
  const handle = await page.waitForFunction(
    (source) => {
      const p = window.tempusPage;
      if (!p) return false;
      if (p.error) return { error: p.error };
      return new Function('p', `return (${source})(p)`)(p) ? { ok: true } : false;
    },
    { timeout: 300000, polling: 25 }, predicate.toString());
  const result = await handle.jsonValue();
  if (result.error) fail(`${what}: the page reported: ${result.error}`);
}

// The canvas's pixels as RGBA, exactly (getImageData of the unscaled canvas).
export async function canvasPixels(page) {
  const r = await page.evaluate(() => {
    const c = document.getElementById('screen');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    return { width: c.width, height: c.height, data: Array.from(d.data) };
  });
  return { width: r.width, height: r.height, data: Uint8Array.from(r.data) };
}

// Runs a native program (the reference); its arguments' paths are relative to the repository.
export function run(program, args) {
  const r = spawnSync(program, args, { cwd: env.source, encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 });
  check(r.status === 0, `${program} ${args.join(' ')} exited ${r.status}: ${r.stderr}`);
  return r.stdout;
}

export function readPng(path) {
  return PNG.sync.read(readFileSync(path));
}

// Every value of the RGBA canvas against the RGB(A) PNG; names the first difference.
export function comparePixels(canvas, png, what) {
  check(canvas.width === png.width && canvas.height === png.height,
        `${what}: the canvas is ${canvas.width}x${canvas.height}, the PNG ${png.width}x${png.height}`);
  let differ = 0, first = null;
  for (let i = 0; i < canvas.width * canvas.height; ++i) {
    for (let c = 0; c < 3; ++c) {
      if (canvas.data[4 * i + c] !== png.data[4 * i + c]) {
        if (!first) first = `pixel (${i % canvas.width}, ${Math.floor(i / canvas.width)}) channel ${c}: page ${canvas.data[4 * i + c]}, program ${png.data[4 * i + c]}`;
        ++differ;
      }
    }
  }
  check(differ === 0, `${what}: ${differ} values differ; the first: ${first}`);
}

// The box marks of a native trace, in delivery order, from gmr27 disasm.
export function traceMarks(trace) {
  return run(env.gmr27, ['disasm', trace]).split('\n')
    .map((l) => /^; box (\d+): x (\d+) y (\d+) w (\d+) h (\d+)$/.exec(l)).filter(Boolean)
    .map((m) => ({ index: +m[1], x: +m[2], y: +m[3], w: +m[4], h: +m[5] }));
}

// The bounding rectangle of the canvas's pixels that changed since the last call (computed in the
// page, so that no megabyte crosses to the test per step), or null; the first call only records.
export async function canvasChange(page) {
  return page.evaluate(() => {
    const c = document.getElementById('screen');
    const now = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const before = window.testCanvasBefore;
    window.testCanvasBefore = now;
    if (!before) return null;
    let x0 = Infinity, y0 = Infinity, x1 = -1, y1 = -1;
    for (let i = 0; i < now.length; i += 4) {
      if (now[i] !== before[i] || now[i + 1] !== before[i + 1] || now[i + 2] !== before[i + 2]) {
        const x = (i / 4) % c.width, y = Math.floor(i / 4 / c.width);
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
    }
    return x1 < 0 ? null : { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 };
  });
}

// The bounding rectangle of the pixels that differ between two canvases, or null.
export function changedRegion(before, after) {
  let x0 = Infinity, y0 = Infinity, x1 = -1, y1 = -1;
  for (let y = 0; y < after.height; ++y) {
    for (let x = 0; x < after.width; ++x) {
      const i = 4 * (y * after.width + x);
      if (before.data[i] !== after.data[i] || before.data[i + 1] !== after.data[i + 1] || before.data[i + 2] !== after.data[i + 2]) {
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
    }
  }
  return x1 < 0 ? null : { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 };
}
