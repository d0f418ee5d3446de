// The browser tests, one CTest entry each: node cases.mjs CASE [ARG]. tests/web/CMakeLists.txt
// lists them. Each prints "PASS ..." and exits 0, or prints "FAIL: ..." and exits 1.
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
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

// The page with Figure 15 finished, the shadow volumes of the lamp's point source 0 drawn, a
// penumbra cell picked and its box's words shown, as
// docs/images/teaching-page.png shows it (decoded pixels, exactly). TEMPUS_UPDATE_GOLDEN=1 writes
// the golden instead.
async function screenshot() {
  const golden = join(env.source, 'docs/images/teaching-page.png');
  const actual = join(env.work, 'teaching-page.png');
  await withPage(async (page, url) => {
    await finished(page, `${url}?preset=fig15&outlines=1&pace=0&volumes=parallelepiped:lamp:0`, 'fig15');
    await clickCell(page, 180, 360);
    await waitFor(page, (p) => p.words !== null && p.words.index === 42, 'the words of box 42');
    // The render's time is the one line that changes from run to run.
    await page.addStyleTag({ content: '#timing { visibility: hidden; }' });
    await page.screenshot({ path: actual });
  }, { width: 1400, height: 1300 });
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

// The darkness level of light 0 in a record's text, and its n (lit: no Sf record, or level 0).
function region(record) {
  const m = /darkness level (\d+) of n = (\d+)/.exec(record);
  if (!m || m[1] === '0') return 'lit';
  return m[1] === m[2] ? 'umbra' : 'penumbra';
}

// Clicks canvas pixel (x, y) (the canvas at 1x) and returns the record the page shows for it.
async function clickCell(page, x, y) {
  const before = await page.evaluate(() => window.tempusPage.record);
  await page.evaluate(() => { window.tempusPage.record = null; });
  const r = await page.evaluate(() => {
    const b = document.getElementById('screen').getBoundingClientRect();
    return { left: b.left, top: b.top };
  });
  // The browser gives the click whole CSS pixels: the first whole one inside the cell.
  await page.mouse.click(Math.ceil(r.left + x), Math.ceil(r.top + y));
  await waitFor(page, (p) => p.record !== null, `the record of (${x}, ${y})`);
  const record = await page.evaluate(() => window.tempusPage.record);
  check(record.x === x && record.y === y, `clicked (${x}, ${y}) at canvas (${r.left}, ${r.top}), the page picked (${record.x}, ${record.y}) (before: ${JSON.stringify(before)})`);
  const shown = await page.$eval('#record', (e) => e.textContent);
  check(shown === record.text, 'the record panel shows the record');
  return record.text;
}

// Cells of each figure in its lit part, its penumbra and its umbra (the native record says which).
const CELLS = { fig07: [[300, 360, 'lit'], [200, 330, 'penumbra'], [250, 300, 'umbra']],
                fig15: [[100, 450, 'lit'], [180, 360, 'penumbra'], [250, 300, 'umbra']] };

async function checkRecords(page, figure, args, what) {
  for (const [x, y, kind] of CELLS[figure]) {
    const native = run(env.tempus, ['inspect', `scenes/${figure}.surf`, String(x), String(y), ...args]);
    check(region(native) === kind, `${what}: tempus inspect (${x}, ${y}) is ${region(native)}, expected ${kind}`);
    const shown = await clickCell(page, x, y);
    check(shown === native, `${what}: the page's record of (${x}, ${y}) differs from tempus inspect's:\n${shown}\n--- tempus inspect:\n${native}`);
  }
}

// Waits for the render that follows a change: `loads` renders more than `before`, all boxes in.
async function rendered(page, before, what) {
  await page.waitForFunction((n) => window.tempusPage.loads > n || window.tempusPage.error !== null,
                             { polling: 25, timeout: 300000 }, before);
  await waitFor(page, (p) => p.state.phase === 'done' && p.frames === p.state.total + 1, what);
}

// The knobs, the cell records, the words panel, the VAX figures and the page's own scene, in one
// page load, each against the native programs.
async function knobs() {
  const trace = join(env.work, 'fig15.gmr'), png15 = join(env.work, 'fig15.png');
  const vax = spawnSync(env.tempus, ['render', 'scenes/fig15.surf', '--pace', 'vax:0.000001', '--trace', trace, '-o', png15],
                        { cwd: env.source, encoding: 'utf8' });
  check(vax.status === 0, `tempus render --pace vax exited ${vax.status}: ${vax.stderr}`);
  const summary = /^tempus: (VAX-11\/780 model: .*)$/m.exec(vax.stderr);
  check(summary, `no model line in tempus render --pace vax's output: ${vax.stderr}`);
  const listing = run(env.gmr27, ['disasm', trace]).split('\n');
  await withPage(async (page, url) => {
    await finished(page, `${url}?preset=fig15&pace=0`, 'fig15');
    // The records of fig15's lit, penumbra and umbra cells.
    await checkRecords(page, 'fig15', [], 'fig15');
    // The words panel shows the picked cell's box: (250, 300) is box 35 (row 4, column 3).
    await waitFor(page, (p) => p.words !== null && p.words.index === 35, 'the words of box 35');
    const words = await page.evaluate(() => window.tempusPage.words);
    const start = listing.indexOf(listing.find((l) => l.startsWith('; box 35:')));
    let end = start + 1;
    while (end < listing.length && !listing[end].startsWith(';') && listing[end] !== '') ++end;
    const native = listing.slice(start, end).join('\n') + '\n';
    check(words.listing === native, `box 35's words differ from gmr27 disasm of the trace (${words.listing.length} and ${native.length} characters)`);
    check(words.count === end - start - 1, `the words panel counts ${words.count} words, the trace has ${end - start - 1}`);
    check((await page.$eval('#word-listing', (e) => e.textContent)) === native, 'the panel shows the listing');
    const loaded = await page.evaluate(() => window.tempusPage.loaded);
    check(loaded.vaxSummary === summary[1], `the page's model: ${loaded.vaxSummary}\ntempus render's: ${summary[1]}`);
    check(words.cost.total > 0 && words.cost.text.startsWith('box 35: ') &&
          (await page.$eval('#words-summary', (e) => e.textContent)).includes(summary[1].replace('VAX-11/780 model: ', '')), `box 35's cost: ${JSON.stringify(words.cost)}`);
    console.log(`PASS fig15: 3 records, box 35's ${words.count} words and the model (${summary[1]}) as the programs give them`);

    // n = 64 stratified: the knobs of light 0, then the picture and the records.
    let loads = await page.evaluate(() => window.tempusPage.loads);
    await page.evaluate(() => {
      document.getElementById('points-0').value = '64';
      const s = document.getElementById('sampling-0');
      s.value = 'stratified';
      s.dispatchEvent(new Event('change'));
    });
    await rendered(page, loads, 'fig15 n = 64 stratified');
    const stratified = ['--points', '64', '--sampling', 'stratified'];
    const png64 = join(env.work, 'fig15-64-stratified.png');
    run(env.tempus, ['render', 'scenes/fig15.surf', ...stratified, '-o', png64]);
    comparePixels(await canvasPixels(page), readPng(png64), 'the knobs n = 64 stratified against tempus render');
    const edits = await page.$eval('#edits', (e) => e.textContent);
    check(edits === 'beyond the scene file: --points 64 --sampling stratified', `the edits line: ${edits}`);
    check((await page.$eval('#paper', (e) => e.textContent)).includes('lamp: n = 30, random, seed 15'),
          'the scene file\'s numbers stay beside the knobs');
    await checkRecords(page, 'fig15', stratified, 'fig15 n = 64 stratified');

    // And the exact union.
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.select('#fusion', 'union');
    await rendered(page, loads, 'fig15 n = 64 stratified, union');
    const union = [...stratified, '--option', 'fusion=union'];
    const pngUnion = join(env.work, 'fig15-64-stratified-union.png');
    run(env.tempus, ['render', 'scenes/fig15.surf', ...union, '-o', pngUnion]);
    comparePixels(await canvasPixels(page), readPng(pngUnion), 'the knobs n = 64 stratified, fusion union against tempus render');
    await checkRecords(page, 'fig15', union, 'fig15 n = 64 stratified, union');
    console.log('PASS the knobs n = 64 stratified and fusion union: the program\'s pixels and records');

    // Figure 7's cells.
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.select('#preset', 'fig07');
    await rendered(page, loads, 'fig07');
    await checkRecords(page, 'fig07', [], 'fig07');
    console.log('PASS fig07: 3 records as tempus inspect prints them');

    // The page's own scene: an error is shown as surfsup check shows it, the picture stays;
    // the text fixed renders again.
    const good = await page.$eval('#scene-text', (e) => e.value);
    check(good === readFileSync(join(env.source, 'scenes/fig07.surf'), 'utf8'), 'the text area holds scenes/fig07.surf');
    const bad = good.replace(/points 10/, 'points 0 bogus');
    check(bad !== good, 'fig07.surf has "points 10"');
    const own = join(env.work, 'own');
    mkdirSync(own, { recursive: true });
    writeFileSync(join(own, 'scene.surf'), bad);
    if (!existsSync(join(own, 'figures'))) symlinkSync(join(env.source, 'scenes/figures'), join(own, 'figures'));
    const checked = spawnSync(env.surfsup, ['check', 'scene.surf'], { cwd: own, encoding: 'utf8' });
    check(checked.status === 2 && /scene\.surf:\d+:\d+: error: /.test(checked.stderr), `surfsup check: ${checked.status} ${checked.stderr}`);
    const picture = await canvasPixels(page);
    await page.$eval('#scene-text', (e, t) => { e.value = t; }, bad);
    await page.click('#render-own');
    await page.waitForFunction(() => window.tempusPage.error !== null, { polling: 25, timeout: 300000 });
    const shown = await page.$eval('#diagnostics', (e) => e.textContent);
    check(shown === checked.stderr, `the page's errors:\n${shown}\nsurfsup check's:\n${checked.stderr}`);
    check(changedRegion(picture, await canvasPixels(page)) === null, 'the last good picture stays');
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.$eval('#scene-text', (e, t) => { e.value = t; }, good);
    await page.click('#render-own');
    await rendered(page, loads, 'scene.surf fixed');
    const png07 = join(env.work, 'fig07.png');
    run(env.tempus, ['render', 'scenes/fig07.surf', '-o', png07]);
    comparePixels(await canvasPixels(page), readPng(png07), 'scene.surf (fig07\'s text) against tempus render');
    console.log('PASS scene.surf: its errors as surfsup check prints them, the picture kept; fixed, it renders');

    // A false-colour view with its legend: the regions of Figure 7 (scene.surf holds its text).
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.select('#view', 'regions');
    await rendered(page, loads, 'scene.surf --view regions');
    const pngRegions = join(env.work, 'fig07-regions.png');
    run(env.tempus, ['render', 'scenes/fig07.surf', '--view', 'regions', '-o', pngRegions]);
    comparePixels(await canvasPixels(page), readPng(pngRegions), 'the view regions against tempus render --view regions');
    const legend = await page.$$eval('#legend li', (items) => items.map((i) => i.textContent.trim()));
    check(legend.length === 4 && legend[0] === '0: lit (dl = 0)' && legend[1] === '1: penumbra (0 < dl < n)' &&
          legend[2] === '2: umbra (dl = n)' && legend[3] === '255: nothing tiled', `the legend: ${JSON.stringify(legend)}`);
    console.log('PASS --view regions: the program\'s pixels, and its legend');

    // The shadow volumes of one point source: picking the caster starts at its light's point
    // source 0; then point source 3. The picture and the words after the last box are tempus
    // render --volumes's (here with the view still on).
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.select('#volumes-object', 'parallelepiped');
    await rendered(page, loads, 'scene.surf --volumes parallelepiped');
    check((await page.evaluate(() => window.tempusPage.loaded.volumes)) === 'parallelepiped:lamp:0',
          `picking the caster asks for ${await page.evaluate(() => window.tempusPage.loaded.volumes)}`);
    loads = await page.evaluate(() => window.tempusPage.loads);
    await page.$eval('#volumes-point', (e) => { e.value = '3'; e.dispatchEvent(new Event('change')); });
    await rendered(page, loads, 'scene.surf --volumes parallelepiped:lamp:3');
    const volumeArgs = ['--view', 'regions', '--volumes', 'parallelepiped:lamp:3'];
    const pngVolumes = join(env.work, 'fig07-volumes.png'), traceVolumes = join(env.work, 'fig07-volumes.gmr');
    run(env.tempus, ['render', 'scenes/fig07.surf', ...volumeArgs, '--trace', traceVolumes, '-o', pngVolumes]);
    comparePixels(await canvasPixels(page), readPng(pngVolumes), 'the volumes of point source 3 against tempus render --volumes');
    check(changedRegion(readPng(pngRegions), await canvasPixels(page)) !== null, 'the wireframe is drawn over the view');
    const edited = await page.$eval('#edits', (e) => e.textContent);
    check(edited.endsWith('--view regions --volumes parallelepiped:lamp:3'), `the edits line: ${edited}`);
    // The native trace after its last box mark: that box's words, then the wireframe's.
    const volumeListing = run(env.gmr27, ['disasm', traceVolumes]).split('\n');
    const lastMark = volumeListing.findLastIndex((l) => l.startsWith('; box '));
    const lastIndex = Number(/^; box (\d+):/.exec(volumeListing[lastMark])[1]);
    // The words panel's answer to the load comes first; then box lastIndex's.
    await waitFor(page, (p) => p.words !== null, 'the words after the load');
    await page.$eval('#box-number', (e, n) => {
      window.tempusPage.words = null;
      e.value = String(n);
      e.dispatchEvent(new Event('change'));
    }, lastIndex);
    await page.waitForFunction((n) => window.tempusPage.words !== null && window.tempusPage.words.index === n,
                               { polling: 25, timeout: 300000 }, lastIndex);
    const lastWords = await page.evaluate(() => window.tempusPage.words.listing);
    const wireframe = await page.evaluate(() => window.tempusPage.loaded.wireframe);
    const tail = volumeListing.slice(lastMark).join('\n');
    check(wireframe.segments > 0 && lastWords + wireframe.listing === tail,
          `the last box's words and the wireframe's (${wireframe.listing.length} characters) differ from gmr27 disasm of the trace after its last mark`);
    check((await page.$eval('#wireframe-listing', (e) => e.textContent)) === wireframe.listing, 'the words panel shows the wireframe\'s words');
    console.log(`PASS --volumes parallelepiped:lamp:3: the program's pixels, and its ${wireframe.listing.split('\n').length - 1} wireframe words after the last box`);
  });
}

const cases = { pixels: () => pixels(arg, arg2), order: () => order(arg), pause: pauseAndRestart,
                union1024, obj: objImport, screenshot, knobs };
if (!cases[name]) fail(`unknown case '${name}'`);
cases[name]().catch((e) => fail(e.stack || String(e)));
