// The page's Web Worker: the WebAssembly module (page_module.cpp), the frame it renders and the
// device that receives the boxes, paced by the Player. The page's window only draws what this
// sends: after every box, the device's video output as RGBA pixels.
'use strict';
importScripts('player.js', 'tempus_page.js');

let module = null;
let page = null;
let outlines = false;
let request = null;
const player = new Player(deliverBox, sendState);
player.vaxSeconds = (k) => page.box(k, outlines).seconds;

const ready = createTempusPage({ locateFile: (file) => file, print: () => {}, printErr: () => {} }).then((m) => {
  module = m;
  module.FS.chdir('/scenes');  // `include` resolves as for the programs run from the repository
  page = new module.Page();
}, (error) => {
  postMessage({ type: 'error', text: `the module did not start: ${error}` });
  throw error;
});

function memory() {
  return { bytes: module.HEAPU8.buffer.byteLength, maximum: module.maximumMemory() };
}

function sendState(extra = {}) {
  postMessage({ type: 'state', state: { ...player.state(), ...extra } });
}

function sendFrame(box) {
  const view = page.video();
  const pixels = new Uint8ClampedArray(view);  // a copy the window can own
  postMessage({ type: 'frame', width: page.videoWidth(), height: page.videoHeight(), pixels, box,
                events: page.events(), state: player.state() }, [pixels.buffer]);
}

function deliverBox(k) {
  const box = page.box(k, outlines);
  page.deliver(k, outlines);
  if (k === player.total - 1) page.finish();
  sendFrame(box);
}

function restart() {
  player.reset(page.boxCount());
  page.restart();
  sendFrame(null);
}

function load(message) {
  request = message.request;
  outlines = message.outlines;
  player.setPace(message.pace);
  const diagnostics = page.load(request.scene, request);
  if (!page.ok()) {
    // The last good frame stays: its picture on the device, its records and its words.
    postMessage({ type: 'error', scene: true, text: diagnostics || 'the scene could not be read' });
    return;
  }
  const start = performance.now();
  const refusal = page.render(request);
  const renderMs = performance.now() - start;
  if (refusal) {
    postMessage({ type: 'error', text: refusal });
    return;
  }
  let vaxSeconds = 0;
  for (let k = 0; k < page.boxCount(); ++k) vaxSeconds += page.box(k, outlines).seconds;
  postMessage({ type: 'loaded', diagnostics, scene: page.describe(), boxes: page.boxCount(),
                renderMs, vaxSeconds, vaxSummary: page.frameCost(), memory: memory(), legend: page.legend(),
                volumes: request.volumes || '', wireframe: { segments: page.wireframeSegments(), listing: page.wireframeListing() },
                source: request.text === undefined ? readScene(request.scene) : null });
  restart();
  if (message.play) player.play();
}

// A file of the module's scenes/ folder as text (what the scene.surf text area starts from).
function readScene(name) {
  try {
    return module.FS.readFile(name, { encoding: 'utf8' });
  } catch (error) {
    return null;
  }
}

// The box numbered `index` (as the outlines number them, 0 at the top-left): its words as gmr27
// disasm lists them, their count and the VAX model's cost.
function boxWords(index) {
  let k = 0;
  while (k < page.boxCount() && page.box(k, false).index !== index) ++k;
  if (k === page.boxCount()) return { type: 'words', index, listing: '', count: 0, cost: null };
  const listing = page.boxListing(k);
  const count = listing.split('\n').filter((l) => l !== '' && !l.startsWith(';')).length;
  return { type: 'words', index, listing, count, cost: page.boxCost(k) };
}

const actions = {
  load,
  play: () => player.play(),
  pause: () => player.pause(),
  step: () => player.step(),
  restart: (m) => { restart(); if (m.play) player.play(); },
  pace: (m) => { player.setPace(m.pace); if (player.playing) player.schedule(); },
  outlines: (m) => { outlines = m.on; },
  inspect: (m) => postMessage({ type: 'record', x: m.x, y: m.y, text: page.inspect(m.x, m.y) }),
  words: (m) => postMessage(boxWords(m.index)),
  timeFrames: (m) => postMessage({ type: 'timed', milliseconds: page.timeFrames(m.repeats) }),
};

onmessage = (event) => {
  ready.then(() => {
    try {
      actions[event.data.type](event.data);
    } catch (error) {
      postMessage({ type: 'error', text: String(error && error.message ? error.message : error) });
    }
  });
};
