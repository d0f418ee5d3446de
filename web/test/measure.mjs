// By hand, for docs/performance.md (never a test): the page's download, the time from opening the
// page to the first complete Figure 15 in headless Chromium, and one frame of Figure 15 in the
// worker timed as the native benchmark frame/fig15_1thread times it.
// Usage: TEMPUS_PAGE_DIR=build/web/page TEMPUS_WORK_DIR=/tmp/m node web/test/measure.mjs
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { env, waitFor, withPage } from './harness.mjs';

const files = readdirSync(env.pageDir).map((f) => [f, statSync(join(env.pageDir, f)).size]);
for (const [f, size] of files) console.log(`${f}: ${size} bytes`);
console.log(`download: ${files.reduce((a, [, s]) => a + s, 0)} bytes in ${files.length} files`);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
await withPage(async (page, url) => {
  for (let run = 0; run < 3; ++run) {
    await page.goto(`${url}?preset=fig15&pace=0`);
    await waitFor(page, (p) => p.state.phase === 'done' && p.frames === p.state.total + 1, 'fig15');
    const ms = await page.evaluate(() => performance.now());
    const loaded = await page.evaluate(() => window.tempusPage.loaded);
    console.log(`run ${run}: Figure 15 complete ${ms.toFixed(0)} ms after the page opened; load and render in the worker ${loaded.renderMs.toFixed(0)} ms`);
  }
  await page.evaluate(() => window.tempusPage.timeFrames(21));
  await page.waitForFunction(() => window.tempusPage.timed, { polling: 100, timeout: 300000 });
  const timed = await page.evaluate(() => window.tempusPage.timed);
  console.log(`one frame of Figure 15 in the worker: median ${median(timed).toFixed(1)} ms of ${timed.length} (min ${Math.min(...timed).toFixed(1)})`);
});
