// The boxes' arrival in the worker: which box goes to the device next, and when. A pace is what
// tempus render --pace takes: "0" (as soon as the frame is computed), SECONDS per box, "vax" (the
// VAX-11/780 model's time for each box, docs/vax-pace.md) or "vax:SCALE" (that time times SCALE).
// Before box k the player waits its pace, as the program does, then hands it to `deliver`.
'use strict';

function parsePace(text) {
  const vax = /^vax(?::([0-9.eE+-]+))?$/.exec(text);
  if (vax) {
    const scale = vax[1] === undefined ? 1 : Number(vax[1]);
    if (!(scale > 0)) throw new Error(`pace '${text}': the scale after vax: must be a positive number`);
    return { vax: true, scale };
  }
  const seconds = Number(text);
  if (text === '' || !Number.isFinite(seconds) || seconds < 0) {
    throw new Error(`pace '${text}': expected seconds per box, vax or vax:SCALE`);
  }
  return { vax: false, seconds };
}

class Player {
  // deliver(k): box k of the order to the device; changed(): the state below changed.
  constructor(deliver, changed) {
    this.deliver = deliver;
    this.changed = changed;
    this.total = 0;
    this.next = 0;
    this.playing = false;
    this.timer = null;
    this.pace = parsePace('0');
    this.vaxSeconds = () => 0;  // the model's seconds for box k
  }
  reset(total) {
    this.cancel();
    this.playing = false;
    this.total = total;
    this.next = 0;
  }
  setPace(text) { this.pace = parsePace(text); }
  delay(k) { return this.pace.vax ? this.vaxSeconds(k) * this.pace.scale : this.pace.seconds; }
  play() {
    this.playing = this.next < this.total;
    this.schedule();
  }
  pause() {
    this.playing = false;
    this.cancel();
    this.changed();
  }
  // One box now, then paused.
  step() {
    this.playing = false;
    this.cancel();
    this.deliverNext();
  }
  cancel() {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }
  schedule() {
    this.cancel();
    if (this.playing && this.next < this.total) {
      this.timer = setTimeout(() => {
        this.timer = null;
        this.deliverNext();
        this.schedule();
      }, this.delay(this.next) * 1000);
    } else {
      this.playing = false;
    }
    this.changed();
  }
  deliverNext() {
    if (this.next >= this.total) return;
    const k = this.next++;
    if (this.next === this.total) this.playing = false;
    this.deliver(k);
  }
  state() {
    const phase = this.next === this.total ? 'done' : this.playing ? 'playing' : 'paused';
    return { phase, delivered: this.next, total: this.total, scheduled: this.timer !== null };
  }
}
