// The page's window: the controls, the canvas that shows the device's video output, and the
// figure's text. Everything is computed in the worker (worker.js); this only draws its frames.
//
// The URL can set what the controls set, and the edits tempus render takes on its command line:
// ?preset=fig15&order=serpentine&pace=vax:0.05&outlines=1&scale=2&play=0
// &option=fusion=union&points=1024&sampling=stratified&box=32&config=default&lut=identity&view=regions
// &volumes=parallelepiped:lamp:0 (&scene=FILE.surf renders another file of scenes/ instead of a preset).
//
// The knobs, once turned, replace the URL's edits: each light's n, sampling and seed, the fusion
// rule, the box size, the device and its colour map. A click on the picture asks for that cell's
// record (tempus inspect's text) and selects its box for the words panel; the scene.surf text
// area renders the page's own scene, its errors shown as surfsup check prints them. The volumes
// controls draw an object's shadow volumes (one point source's, a light's or every light's) as
// tempus render --volumes draws them.
'use strict';

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const canvas = $('screen');
const context = canvas.getContext('2d');
const worker = new Worker('worker.js');

// What the page reports, for its users and its tests: the worker's last state, the frames drawn,
// the last box drawn, the render's time and the module's memory.
const tempusPage = { state: { phase: 'starting', delivered: 0, total: 0, scheduled: false },
                     frames: 0, box: null, loaded: null, error: null, events: 0,
                     record: null, words: null, diagnostics: null, loads: 0 };
window.tempusPage = tempusPage;
// For docs/performance.md, by hand: times `repeats` frames of the loaded scene in the worker.
tempusPage.timeFrames = (repeats) => worker.postMessage({ type: 'timeFrames', repeats });

let figures = [];
let current = null;
let sceneOverride = params.get('scene');  // the URL's scene, until a figure is picked
let knobs = null;       // the knobs' edits once one is turned; until then the URL's
let ownText = null;     // the scene.surf text while it is the scene rendered
let wordsBox = null;    // the box the words panel shows
let volumes = params.get('volumes') || '';  // --volumes OBJECT[:LIGHT[:POINT]], or '' for none

function urlEdits() {
  const options = params.getAll('option').map((o) => {
    const eq = o.indexOf('=');
    return eq > 0 ? [o.slice(0, eq), o.slice(eq + 1)] : [o, ''];
  });
  return { options, points: Number(params.get('points') || 0), sampling: params.get('sampling') || '',
           box: Number(params.get('box') || 0) };
}

function edits() {
  if (!knobs) return urlEdits();
  const options = urlEdits().options.filter(([n]) => n !== 'fusion');
  options.push(['fusion', knobs.fusion]);
  return { options, points: 0, sampling: '', box: knobs.box, lights: knobs.lights };
}

function setPhase(phase) {
  tempusPage.state.phase = phase;
  document.body.dataset.phase = phase;
}

function showFigure(figure) {
  $('title').textContent = figure.title;
  $('caption').innerHTML = figure.caption;  // from docs/figures.md, made at build time
  $('notes').innerHTML = figure.notes.map((n) => `<p>${n}</p>`).join('');
  $('scene').textContent = `scenes/${figure.scene}`;
}

function describeEdits(e) {
  if (knobs) return '';  // said after the render, against the scene file (describeKnobs)
  const words = e.options.map(([n, v]) => `--option ${n}=${v}`);
  if (e.points) words.push(`--points ${e.points}`);
  if (e.sampling) words.push(`--sampling ${e.sampling}`);
  if (e.box) words.push(`--box ${e.box}`);
  const other = ['config', 'lut', 'view'].filter((k) => params.get(k)).map((k) => `--${k} ${params.get(k)}`);
  if (volumes) other.push(`--volumes ${volumes}`);
  return words.concat(other).join(' ');
}

// What the knobs changed from the scene file, as tempus render's options when one light is
// distributed (the figures), or light by light.
function describeKnobs(scene) {
  const words = [];
  const changed = scene.lights.filter((l) => l.distributed &&
    (l.points !== l.filePoints || l.sampling !== l.fileSampling || l.seed !== l.fileSeed));
  const one = scene.lights.filter((l) => l.distributed).length === 1;
  for (const l of changed) {
    const prefix = one ? '' : `(light ${l.name}) `;
    if (l.points !== l.filePoints) words.push(`${prefix}--points ${l.points}`);
    if (l.sampling !== l.fileSampling) words.push(`${prefix}--sampling ${l.sampling}`);
    if (l.seed !== l.fileSeed) words.push(`${prefix}--seed ${l.seed}`);
  }
  if (scene.fusion !== 'max') words.push(`--option fusion=${scene.fusion}`);
  if (knobs.boxChanged) words.push(`--box ${scene.boxSize}`);
  if (knobs.config !== 'default') words.push(`--config ${knobs.config}`);
  if (knobs.lut !== 'identity') words.push(`--lut ${knobs.lut}`);
  if (knobs.view) words.push(`--view ${knobs.view}`);
  if (volumes) words.push(`--volumes ${volumes}`);
  return words.join(' ');
}

// The knobs as the render left them, and beside them the scene file's own numbers (for a
// figure, the paper's).
function showKnobs(scene) {
  const box = $('light-knobs');
  box.textContent = '';
  scene.lights.forEach((l, i) => {
    const div = document.createElement('div');
    div.className = 'light-knob';
    if (!l.distributed) {
      div.textContent = `light ${i} '${l.name}': one point source`;
    } else {
      div.innerHTML = `<div>light ${i} '${l.name}'</div>
        <label>point sources n <input type="number" min="1" max="65536" id="points-${i}"></label>
        <label>sampling <select id="sampling-${i}"><option>random</option><option>lattice</option>
        <option>stratified</option></select></label>
        <label>seed <input type="text" inputmode="numeric" id="seed-${i}"></label>`;
    }
    box.append(div);
    if (l.distributed) {
      $(`points-${i}`).value = l.points;
      $(`sampling-${i}`).value = l.sampling;
      $(`seed-${i}`).value = l.seed;
      for (const id of [`points-${i}`, `sampling-${i}`, `seed-${i}`]) $(id).onchange = turnKnob;
    }
  });
  $('fusion').value = scene.fusion;
  select('box', String(scene.boxSize));
  const file = scene.lights.filter((l) => l.distributed)
    .map((l) => `${l.name}: n = ${l.filePoints}, ${l.fileSampling}, seed ${l.fileSeed}`);
  $('paper').textContent = `The scene file: ${file.length ? file.join('; ') : 'no distributed light'}; ` +
    `${scene.width} x ${scene.height}, boxes of ${scene.fileBoxSize}, fusion ${scene.fileFusion}.` +
    (current && !sceneOverride && !ownText ? ' The figure\'s caption and notes give the paper\'s numbers.' : '');
}

// The view's colours and what each means (the module's legend), or nothing for the picture.
function showLegend(entries) {
  const list = $('legend');
  list.textContent = '';
  for (const e of entries) {
    const item = document.createElement('li');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `rgb(${e.r}, ${e.g}, ${e.b})`;
    item.append(swatch, ` ${e.index}: ${e.meaning}`);
    list.append(item);
  }
}

// The volumes controls as the render left them: the scene's casters and lights, and the spec
// OBJECT[:LIGHT[:POINT]] drawn (a point source needs its light).
function showVolumes(loaded) {
  const scene = loaded.scene;
  const fill = (id, first, names) => {
    const s = $(id);
    s.textContent = '';
    for (const [value, text] of [first, ...names.map((n) => [n, n])]) {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = text;
      s.append(o);
    }
  };
  fill('volumes-object', ['', 'none'], scene.casters);
  fill('volumes-light', ['', 'every light'], scene.lights.map((l) => l.name));
  const [object = '', light = '', point = ''] = volumes ? volumes.split(':') : [];
  select('volumes-object', object);
  select('volumes-light', light);
  const l = scene.lights.find((x, i) => x.name === $('volumes-light').value || String(i) === light);
  if (l) select('volumes-light', l.name);
  $('volumes-point').value = point;
  $('volumes-point').disabled = !l;
  $('volumes-point').max = l ? String(l.points - 1) : '';
  const note = !volumes ? ''
    : loaded.wireframe.segments === 0 ? `--volumes ${volumes}: no edge of the volume is in view`
    : `--volumes ${volumes}: ${loaded.wireframe.segments} segments, drawn after the last box`;
  $('volumes-note').textContent = note;
  $('wireframe-summary').textContent = loaded.wireframe.listing
    ? `After the last box, the wireframe's ${loaded.wireframe.listing.split('\n').length - 1} command words:` : '';
  $('wireframe-listing').textContent = loaded.wireframe.listing;
}

// A volumes control changed: picking an object shows the volumes of its first light's point
// source 0; "every light" or an empty point source widens it.
function turnVolumes(event) {
  const object = $('volumes-object').value;
  if (event && event.target.id === 'volumes-object' && object && !volumes) {
    $('volumes-light').selectedIndex = Math.min(1, $('volumes-light').options.length - 1);
    $('volumes-point').value = '0';
  }
  const light = $('volumes-light').value, point = $('volumes-point').value.trim();
  volumes = !object ? '' : !light ? object : point === '' ? `${object}:${light}` : `${object}:${light}:${point}`;
  load(true);
}

// A knob turned: every knob's value becomes the render's edits.
function turnKnob() {
  const lights = tempusPage.loaded.scene.lights.map((l, i) => (l.distributed
    ? { points: Number($(`points-${i}`).value), sampling: $(`sampling-${i}`).value, seed: $(`seed-${i}`).value.trim() }
    : { points: 0, sampling: '', seed: '' }));
  const boxChanged = (knobs && knobs.boxChanged) || Number($('box').value) !== tempusPage.loaded.scene.fileBoxSize;
  knobs = { lights, fusion: $('fusion').value, box: Number($('box').value), boxChanged,
            config: $('config').value, lut: $('lut').value, view: $('view').value };
  load(true);
}

function load(play) {
  const e = edits();
  const scene = ownText !== null ? 'scene.surf' : sceneOverride || current.scene;
  const request = { scene, ...e, order: $('order').value, config: $('config').value, lut: $('lut').value,
                    view: $('view').value, volumes };
  if (ownText !== null) request.text = ownText;
  const what = describeEdits(e);
  $('edits').textContent = what ? `beyond the scene file: ${what}` : '';
  tempusPage.error = null;
  tempusPage.diagnostics = null;
  setPhase('rendering');
  $('status').textContent = `Rendering ${scene}\u2026`;
  $('timing').textContent = '';
  worker.postMessage({ type: 'load', request, pace: $('pace').value, outlines: $('outlines').checked, play });
}

function status() {
  const s = tempusPage.state, l = tempusPage.loaded;
  if (!l) return;
  const lines = [`box ${s.delivered} of ${s.total}: ${s.phase}`,
                 `a VAX-11/780 would take about ${formatSeconds(l.vaxSeconds)} (docs/vax-pace.md)`];
  if (tempusPage.events > 0) lines.push(`the device reported ${tempusPage.events} event(s)`);
  $('status').textContent = lines.join('\n');
  $('timing').textContent = `computed in ${(l.renderMs / 1000).toFixed(2)} s in this browser's worker`;
  $('play').textContent = s.phase === 'playing' ? 'Pause' : 'Play';
}

function formatSeconds(t) {
  return t >= 60 ? `${Math.floor(t / 60)} min ${Math.round(t % 60)} s` : `${t.toFixed(1)} s`;
}

function drawFrame(m) {
  if (canvas.width !== m.width || canvas.height !== m.height) {
    canvas.width = m.width;
    canvas.height = m.height;
  }
  context.putImageData(new ImageData(m.pixels, m.width, m.height), 0, 0);
  setScale();
}

function setScale() {
  const scale = Number($('scale').value);
  canvas.style.width = `${canvas.width * scale}px`;
  canvas.style.height = `${canvas.height * scale}px`;
}

worker.onmessage = (event) => {
  const m = event.data;
  if (m.type === 'loaded') {
    tempusPage.loaded = m;
    tempusPage.frames = 0;
    tempusPage.loads += 1;
    tempusPage.diagnostics = m.diagnostics;
    $('diagnostics').textContent = m.diagnostics;
    if (m.source !== null) $('scene-text').value = m.source;
    showKnobs(m.scene);
    showLegend(m.legend);
    showVolumes(m);
    if (knobs) $('edits').textContent = describeKnobs(m.scene) ? `beyond the scene file: ${describeKnobs(m.scene)}` : '';
    if (tempusPage.record) pick(tempusPage.record.x, tempusPage.record.y);
    showWords(wordsBox === null ? 0 : Math.min(wordsBox, m.boxes - 1));
  } else if (m.type === 'record') {
    tempusPage.record = { x: m.x, y: m.y, text: m.text };
    $('record').textContent = m.text;
    return;
  } else if (m.type === 'words') {
    tempusPage.words = m;
    $('words-summary').textContent = m.cost
      ? `${m.count} command words\nVAX-11/780 model, ${m.cost.text}\nthe frame: ${tempusPage.loaded.vaxSummary.replace(/^VAX-11\/780 model: /, '')}`
      : `no box ${m.index}`;
    $('word-listing').textContent = m.listing;
    return;
  } else if (m.type === 'frame') {
    drawFrame(m);
    tempusPage.frames += 1;
    tempusPage.box = m.box;
    tempusPage.events = m.events;
  } else if (m.type === 'timed') {
    tempusPage.timed = m.milliseconds;
    return;
  } else if (m.type === 'error') {
    tempusPage.error = m.text;
    if (m.scene) {
      // The scene's diagnostics; the last good picture stays on the device.
      tempusPage.diagnostics = m.text;
      $('diagnostics').textContent = m.text;
    }
    $('status').textContent = m.text;
    setPhase('error');
    return;
  }
  if (m.state) tempusPage.state = m.state;
  if (tempusPage.loaded) setPhase(tempusPage.state.phase);
  status();
};

worker.onerror = (event) => {
  tempusPage.error = `the worker failed: ${event.message}`;
  $('status').textContent = tempusPage.error;
  setPhase('error');
};

// The cell under canvas pixel (cx, cy): the image sits at the bottom left of the device's video
// output (device line 0 is the bottom line), so image row y is cy - (video height - image height).
function cellAt(cx, cy) {
  const scene = tempusPage.loaded && tempusPage.loaded.scene;
  if (!scene) return null;
  return { x: cx, y: cy - (canvas.height - Math.min(scene.height, canvas.height)) };
}

// Asks for cell (x, y)'s record and shows its box's words.
function pick(x, y) {
  worker.postMessage({ type: 'inspect', x, y });
  const scene = tempusPage.loaded.scene;
  if (x >= 0 && y >= 0 && x < scene.width && y < scene.height) {
    const across = Math.ceil(scene.width / scene.boxSize);
    showWords(Math.floor(y / scene.boxSize) * across + Math.floor(x / scene.boxSize));
  }
}

function showWords(index) {
  wordsBox = index;
  $('box-number').value = index;
  worker.postMessage({ type: 'words', index });
}

function select(id, value) {
  if (value !== null && [...$(id).options].some((o) => o.value === value)) $(id).value = value;
}

function wire() {
  $('preset').onchange = () => {
    sceneOverride = null;
    ownText = null;
    knobs = null;
    volumes = '';  // another scene's objects
    current = figures.find((f) => f.id === $('preset').value);
    showFigure(current);
    load(true);
  };
  $('order').onchange = () => load(true);
  $('pace').onchange = () => worker.postMessage({ type: 'pace', pace: $('pace').value });
  $('outlines').onchange = () => worker.postMessage({ type: 'outlines', on: $('outlines').checked });
  $('scale').onchange = setScale;
  $('play').onclick = () => {
    const phase = tempusPage.state.phase;
    worker.postMessage(phase === 'done' ? { type: 'restart', play: true } : { type: phase === 'playing' ? 'pause' : 'play' });
  };
  $('step').onclick = () => worker.postMessage({ type: 'step' });
  $('restart').onclick = () => worker.postMessage({ type: 'restart', play: tempusPage.state.phase === 'playing' });
  for (const id of ['fusion', 'box', 'config', 'lut', 'view']) $(id).onchange = turnKnob;
  for (const id of ['volumes-object', 'volumes-light', 'volumes-point']) $(id).onchange = turnVolumes;
  canvas.onclick = (event) => {
    const r = canvas.getBoundingClientRect();
    const cx = Math.floor((event.clientX - r.left) * canvas.width / r.width);
    const cy = Math.floor((event.clientY - r.top) * canvas.height / r.height);
    if (tempusPage.loaded && tempusPage.loaded.scene.zoom > 1 && tempusPage.state.phase === 'done') {
      $('record').textContent = 'The device shows this figure zoomed: pick a cell before the last box (Restart), ' +
                                'or in the unzoomed figure.';
      return;
    }
    const cell = cellAt(cx, cy);
    if (cell) pick(cell.x, cell.y);
  };
  $('box-number').onchange = () => showWords(Number($('box-number').value));
  $('render-own').onclick = () => {
    ownText = $('scene-text').value;
    sceneOverride = null;
    $('scene').textContent = 'scene.surf (the text below)';
    load(true);
  };
}

fetch('figures.json').then((r) => r.json()).then((notes) => {
  figures = notes.figures;
  for (const f of figures) {
    const option = document.createElement('option');
    option.value = f.id;
    option.textContent = f.title.replace(/:.*$/, '').replace(/ \(.*$/, '');
    $('preset').append(option);
  }
  select('preset', params.get('preset') || 'fig15');
  select('order', params.get('order'));
  select('pace', params.get('pace'));
  select('scale', params.get('scale'));
  select('config', params.get('config'));
  select('lut', params.get('lut'));
  select('view', params.get('view'));
  $('outlines').checked = params.get('outlines') === '1';
  current = figures.find((f) => f.id === $('preset').value);
  showFigure(sceneOverride ? { title: sceneOverride, caption: '', notes: [], scene: sceneOverride } : current);
  wire();
  load(params.get('play') !== '0');
});
