// The browser tests, one CTest entry each: node cases.mjs CASE [ARG]. tests/web/CMakeLists.txt
// lists them. Each prints "PASS ..." and exits 0, or prints "FAIL: ..." and exits 1.
import { copyFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { canvasChange, canvasPixels, changedRegion, check, comparePixels, env, fail, readPng, run, traceMarks,
         waitFor, withPage } from './harness.mjs';

const [, , name, arg, arg2] = process.argv;

async function finished(page, url, what) {
  await page.goto(url);
  await waitFor(page, (p) => p.state.phase === 'done' && p.frames === p.state.total + 1, what);
}

// After every box of the figure has arrived, the canvas is the PNG tempus render writes with
// the same edits ("points=64,sampling=stratified,box=32": the URL's and the command line's).
async function pixels(figure, edits = '') {
  const pairs = edits ? edits.split(',').map((e) => e.split('=')) : [];
  const name = [figure, ...pairs.map(([k, v]) => `${k}-${v}`)].join('-');
  const png = join(env.work, `${name}.png`);
  run(env.tempus, ['render', `scenes/${figure}.surf`, ...pairs.flatMap(([k, v]) => [`--${k}`, v]), '-o', png]);
  await withPage(async (page, url) => {
    const query = pairs.map(([k, v]) => `&${k}=${v}`).join('');
    await finished(page, `${url}?preset=${figure}&pace=0${query}`, name);
    comparePixels(await canvasPixels(page), readPng(png), `${name} in the page against tempus render`);
  });
  console.log(`PASS ${name}: every value of the page's 512 x 512 device output equals tempus render's PNG`);
}

// One step at a time: each step changes exactly the next box of the native trace's order (with
// outlines on, the box's whole rectangle), and the finished canvas is the program's picture.
async function order(boxOrder) {
  const trace = join(env.work, `fig07-${boxOrder}.gmr`), png = join(env.work, `fig07-${boxOrder}.png`);
  run(env.tempus, ['render', 'scenes/fig07.surf', '--order', boxOrder, '--outlines', '--trace', trace, '-o', png]);
  const marks = traceMarks(trace);
  check(marks.length === 64, `the trace has ${marks.length} box marks, expected 64`);
  await withPage(async (page, url) => {
    await page.goto(`${url}?preset=fig07&order=${boxOrder}&outlines=1&play=0`);
    await waitFor(page, (p) => p.loaded && p.frames === 1 && p.state.phase === 'paused', 'the first frame');
    await canvasChange(page);
    for (let k = 0; k < marks.length; ++k) {
      await page.click('#step');
      await page.waitForFunction((n) => window.tempusPage.frames === n, { polling: 25, timeout: 300000 }, k + 2);
      const state = await page.evaluate(() => window.tempusPage.state);
      check(state.delivered === k + 1 && !state.scheduled, `step ${k}: ${JSON.stringify(state)}`);
      const region = await canvasChange(page);
      const m = marks[k];
      check(region && region.x === m.x && region.y === m.y && region.w === m.w && region.h === m.h,
            `step ${k}: the canvas changed ${JSON.stringify(region)}, the trace's box ${m.index} is ${JSON.stringify(m)}`);
    }
    comparePixels(await canvasPixels(page), readPng(png), `fig07 --order ${boxOrder} --outlines`);
  });
  console.log(`PASS --order ${boxOrder}: 64 steps, each the next box mark of the native trace`);
}

// Pause holds the arrival (no box is scheduled and none arrives after it); a step then adds
// exactly one box; restart erases the device and starts again from box 0.
async function pauseAndRestart() {
  const trace = join(env.work, 'fig07-rows.gmr');
  run(env.tempus, ['render', 'scenes/fig07.surf', '--outlines', '--trace', trace, '-o', join(env.work, 'rows.png')]);
  const marks = traceMarks(trace);
  await withPage(async (page, url) => {
    await page.goto(`${url}?preset=fig07&outlines=1&pace=1&play=0`);
    await waitFor(page, (p) => p.loaded && p.frames === 1, 'the first frame');
    const erased = await canvasPixels(page);
    await page.click('#play');
    await waitFor(page, (p) => p.state.phase === 'playing' && p.state.scheduled, 'playing');
    await page.click('#play');  // now "Pause"
    await waitFor(page, (p) => p.state.phase === 'paused' && !p.state.scheduled, 'paused');
    const held = await page.evaluate(() => ({ ...window.tempusPage.state, frames: window.tempusPage.frames }));
    const atPause = await canvasPixels(page);
    // A round trip through the worker: its answer comes after anything it had queued.
    await page.select('#pace', '0.05');
    await waitFor(page, (p) => p.state.phase === 'paused', 'the pace change answered');
    const still = await page.evaluate(() => ({ ...window.tempusPage.state, frames: window.tempusPage.frames }));
    check(still.delivered === held.delivered && still.frames === held.frames && !still.scheduled,
          `paused at ${JSON.stringify(held)}, then ${JSON.stringify(still)}`);
    await page.click('#step');
    await page.waitForFunction((n) => window.tempusPage.frames === n, { polling: 25, timeout: 300000 }, held.frames + 1);
    const stepped = await page.evaluate(() => window.tempusPage.state);
    check(stepped.delivered === held.delivered + 1 && stepped.phase === 'paused',
          `a step after the pause: ${JSON.stringify(stepped)}`);
    const m = marks[held.delivered];
    const region = changedRegion(atPause, await canvasPixels(page));
    check(region && region.x === m.x && region.y === m.y && region.w === m.w && region.h === m.h,
          `the step changed ${JSON.stringify(region)}, expected box ${JSON.stringify(m)}`);
    await page.click('#restart');
    await waitFor(page, (p) => p.state.delivered === 0 && p.box === null, 'restarted');
    check(changedRegion(erased, await canvasPixels(page)) === null, 'after a restart the device is erased');
  });
  console.log('PASS pause holds, a step adds one box, restart erases and starts at box 0');
}

// Figure 15 with 1,024 point sources under the exact union stays within the module's maximum
// memory, and its picture is the program's.
async function union1024() {
  const png = join(env.work, 'fig15-union-1024.png');
  run(env.tempus, ['render', 'scenes/fig15.surf', '--option', 'fusion=union', '--points', '1024', '-o', png]);
  await withPage(async (page, url) => {
    await finished(page, `${url}?preset=fig15&option=fusion=union&points=1024&pace=0`, 'fig15 union 1024');
    const memory = await page.evaluate(() => window.tempusPage.loaded.memory);
    check(memory.bytes <= memory.maximum, `the module's memory is ${memory.bytes} bytes, its maximum ${memory.maximum}`);
    comparePixels(await canvasPixels(page), readPng(png), 'fig15 --option fusion=union --points 1024');
    console.log(`PASS fig15 union n = 1024 in ${memory.bytes} bytes of the ${memory.maximum} allowed, the program's pixels`);
  });
}

// OBJ import is left out of the page, and a scene that uses it says so.
async function objImport() {
  await withPage(async (page, url) => {
    await page.goto(`${url}?scene=obj-import.surf`);
    await page.waitForFunction(() => window.tempusPage.error !== null, { polling: 25, timeout: 300000 });
    const error = await page.evaluate(() => window.tempusPage.error);
    check(/obj-import\.surf:\d+:\d+: error: cannot import OBJ file '[^']+': OBJ import is not in this build/.test(error),
          `the page's error: ${error}`);
  });
  console.log('PASS an OBJ object in the page is an error that says OBJ import is not in this build');
}

// The page with Figure 15 finished, as docs/images/teaching-page.png shows it (decoded pixels,
// exactly). TEMPUS_UPDATE_GOLDEN=1 writes the golden instead.
async function screenshot() {
  const golden = join(env.source, 'docs/images/teaching-page.png');
  const actual = join(env.work, 'teaching-page.png');
  await withPage(async (page, url) => {
    await finished(page, `${url}?preset=fig15&outlines=1&pace=0`, 'fig15');
    // The render's time is the one line that changes from run to run.
    await page.addStyleTag({ content: '#timing { visibility: hidden; }' });
    await page.screenshot({ path: actual });
  }, { width: 1400, height: 760 });
  if (process.env.TEMPUS_UPDATE_GOLDEN === '1') {
    copyFileSync(actual, golden);
    console.log(`PASS wrote ${golden}`);
    return;
  }
  check(existsSync(golden), `no golden ${golden}: run with TEMPUS_UPDATE_GOLDEN=1`);
  const a = readPng(actual), g = readPng(golden);
  check(a.width === g.width && a.height === g.height, `the screenshot is ${a.width}x${a.height}, the golden ${g.width}x${g.height}`);
  let differ = 0;
  for (let i = 0; i < a.data.length; ++i) differ += a.data[i] !== g.data[i] ? 1 : 0;
  check(differ === 0, `${differ} values of the screenshot differ from ${golden}; the page as made: ${actual}`);
  console.log('PASS the page screenshot equals docs/images/teaching-page.png');
}

const cases = { pixels: () => pixels(arg, arg2), order: () => order(arg), pause: pauseAndRestart,
                union1024, obj: objImport, screenshot };
if (!cases[name]) fail(`unknown case '${name}'`);
cases[name]().catch((e) => fail(e.stack || String(e)));
