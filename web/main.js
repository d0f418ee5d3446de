// The page's window: the controls, the canvas that shows the device's video output, and the
// figure's text. Everything is computed in the worker (worker.js); this only draws its frames.
//
// The URL can set what the controls set, and the edits tempus render takes on its command line:
// ?preset=fig15&order=serpentine&pace=vax:0.05&outlines=1&scale=2&play=0
// &option=fusion=union&points=1024&sampling=stratified&box=32&config=default&lut=identity
// (&scene=FILE.surf renders another file of scenes/ instead of a preset).
'use strict';

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const canvas = $('screen');
const context = canvas.getContext('2d');
const worker = new Worker('worker.js');

// What the page reports, for its users and its tests: the worker's last state, the frames drawn,
// the last box drawn, the render's time and the module's memory.
const tempusPage = { state: { phase: 'starting', delivered: 0, total: 0, scheduled: false },
                     frames: 0, box: null, loaded: null, error: null, events: 0 };
window.tempusPage = tempusPage;
// For docs/performance.md, by hand: times `repeats` frames of the loaded scene in the worker.
tempusPage.timeFrames = (repeats) => worker.postMessage({ type: 'timeFrames', repeats });

let figures = [];
let current = null;
let sceneOverride = params.get('scene');  // the URL's scene, until a figure is picked

function edits() {
  const options = params.getAll('option').map((o) => {
    const eq = o.indexOf('=');
    return eq > 0 ? [o.slice(0, eq), o.slice(eq + 1)] : [o, ''];
  });
  return { options, points: Number(params.get('points') || 0), sampling: params.get('sampling') || '',
           box: Number(params.get('box') || 0) };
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
  const words = e.options.map(([n, v]) => `--option ${n}=${v}`);
  if (e.points) words.push(`--points ${e.points}`);
  if (e.sampling) words.push(`--sampling ${e.sampling}`);
  if (e.box) words.push(`--box ${e.box}`);
  const other = ['config', 'lut'].filter((k) => params.get(k)).map((k) => `--${k} ${params.get(k)}`);
  return words.concat(other).join(' ');
}

function load(play) {
  const e = edits();
  const scene = sceneOverride || current.scene;
  const request = { scene, ...e, order: $('order').value, config: params.get('config') || 'default',
                    lut: params.get('lut') || 'identity' };
  const what = describeEdits(e);
  $('edits').textContent = what ? `beyond the scene file: ${what}` : '';
  tempusPage.loaded = null;
  tempusPage.error = null;
  tempusPage.frames = 0;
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

function select(id, value) {
  if (value !== null && [...$(id).options].some((o) => o.value === value)) $(id).value = value;
}

function wire() {
  $('preset').onchange = () => {
    sceneOverride = null;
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
  $('outlines').checked = params.get('outlines') === '1';
  current = figures.find((f) => f.id === $('preset').value);
  showFigure(sceneOverride ? { title: sceneOverride, caption: '', notes: [], scene: sceneOverride } : current);
  wire();
  load(params.get('play') !== '0');
});
