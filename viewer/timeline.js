// Frame index <-> control step <-> time <-> generation, and the playback clock.
//
// Times are in the log's units (meta.time.units_per_step per control step). Frame i shows the
// state at meta.frames.times[i]; times increase but need not be regular (a truncated log's last
// frame may be closer), so lookups by time are binary searches.

export const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16, 32, 64];
// At 1x the page plays this many control steps per second (an e-puck-like step rate).
export const STEPS_PER_SECOND_AT_1X = 60;

export function stepOfFrame(meta, times, frame) {
  return times[frame] / meta.time.units_per_step;
}

// The last frame at or before time t (frame 0 for a time before the first frame).
export function frameAtTime(times, t) {
  let lo = 0, hi = times.length - 1;
  if (!(t >= times[0])) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

export function frameAtStep(meta, times, step) {
  return frameAtTime(times, step * meta.time.units_per_step);
}

export function generationTime(meta) {
  return meta.time.lifetime_steps * meta.time.units_per_step;
}

// Generation g spans [g G, (g + 1) G); the run's end time belongs to its last generation.
export function generationOfTime(meta, t) {
  const g = Math.floor(t / generationTime(meta));
  return Math.max(0, Math.min(g, meta.time.generations - 1));
}

// The first frame at or after generation g's start (the last frame if none is).
export function frameOfGeneration(meta, times, g) {
  const start = g * generationTime(meta);
  const at = frameAtTime(times, start);
  return times[at] < start && at + 1 < times.length ? at + 1 : at;
}

// The playback clock: a time cursor that advances with wall-clock time while playing.
export class Playback {
  constructor(times, unitsPerStep) {
    this.times = times;
    this.unitsPerStep = unitsPerStep;
    this.frame = 0;
    this.time = times[0];      // the cursor, between frames while playing
    this.playing = false;
    this.speedIndex = SPEEDS.indexOf(1);
    this.lastNow = null;
  }

  get speed() { return SPEEDS[this.speedIndex]; }
  get lastFrame() { return this.times.length - 1; }

  play(now) {
    if (this.frame >= this.lastFrame) this.seek(0);  // play at the end starts over
    this.playing = true;
    this.lastNow = now;
  }

  pause() { this.playing = false; }

  toggle(now) { if (this.playing) this.pause(); else this.play(now); }

  // Advances the cursor to wall-clock time `now` (ms); returns the frame to show.
  tick(now) {
    if (!this.playing) return this.frame;
    const elapsed = Math.max(0, now - (this.lastNow ?? now));
    this.lastNow = now;
    this.time += (elapsed / 1000) * this.speed * STEPS_PER_SECOND_AT_1X * this.unitsPerStep;
    const end = this.times[this.lastFrame];
    if (this.time >= end) {
      this.time = end;
      this.playing = false;
    }
    this.frame = frameAtTime(this.times, this.time);
    return this.frame;
  }

  seek(frame) {
    this.frame = Math.max(0, Math.min(Math.round(frame), this.lastFrame));
    this.time = this.times[this.frame];
    return this.frame;
  }

  stepBy(frames) {
    this.pause();
    return this.seek(this.frame + frames);
  }

  faster() { this.speedIndex = Math.min(this.speedIndex + 1, SPEEDS.length - 1); }
  slower() { this.speedIndex = Math.max(this.speedIndex - 1, 0); }
  setSpeed(speed) {
    const k = SPEEDS.indexOf(speed);
    if (k >= 0) this.speedIndex = k;
  }
}
