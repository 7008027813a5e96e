import { test } from "node:test";
import assert from "node:assert/strict";
import { frameAtStep, frameAtTime, frameOfGeneration, generationOfTime, Playback, SPEEDS,
         stepOfFrame } from "../timeline.js";

// Every 10 steps from step 0; the truncated log's last frame comes 3 steps after the one before.
const meta = { time: { units_per_step: 1000, lifetime_steps: 25, generations: 4 } };
const times = Float64Array.from([0, 10000, 20000, 30000, 40000, 50000, 60000, 70000, 80000, 83000]);

test("frames map to steps and back, with an irregular last frame", () => {
  assert.equal(stepOfFrame(meta, times, 3), 30);
  assert.equal(stepOfFrame(meta, times, 9), 83);
  assert.equal(frameAtStep(meta, times, 30), 3);
  assert.equal(frameAtStep(meta, times, 39), 3);      // the last frame at or before
  assert.equal(frameAtStep(meta, times, 82), 8);
  assert.equal(frameAtStep(meta, times, 83), 9);
  assert.equal(frameAtStep(meta, times, 1e9), 9);
  assert.equal(frameAtTime(times, -5), 0);
});

test("times map to generations of lifetime_steps, clamped to the run", () => {
  assert.equal(generationOfTime(meta, 0), 0);
  assert.equal(generationOfTime(meta, 24999), 0);
  assert.equal(generationOfTime(meta, 25000), 1);
  assert.equal(generationOfTime(meta, 99999), 3);
  assert.equal(generationOfTime(meta, 100000), 3);   // the run's end is in its last generation
});

test("jumping to a generation lands on its first frame", () => {
  assert.equal(frameOfGeneration(meta, times, 0), 0);
  assert.equal(frameOfGeneration(meta, times, 1), 3);  // starts at step 25: frame of step 30
  assert.equal(frameOfGeneration(meta, times, 2), 5);  // step 50 exactly
  assert.equal(frameOfGeneration(meta, times, 3), 8);  // step 75: frame of step 80
  assert.equal(frameOfGeneration(meta, times, 9), 9);  // beyond the end: the last frame
});

test("playback advances 60 steps a second at 1x and stops at the end", () => {
  const clock = new Playback(times, 1000);
  clock.play(1000);
  assert.equal(clock.tick(1500), 3);       // 0.5 s -> step 30
  clock.setSpeed(0.25);
  assert.equal(clock.tick(2500), 4);       // 1 s at 0.25x -> 15 steps more: step 45
  clock.setSpeed(64);
  assert.equal(clock.tick(2600), 9);       // 0.1 s at 64x = 384 steps: past the end
  assert.equal(clock.playing, false);
  clock.play(3000);                        // play at the end starts over
  assert.equal(clock.frame, 0);
  assert.equal(clock.playing, true);
});

test("step, seek and speed changes stay in range", () => {
  const clock = new Playback(times, 1000);
  clock.play(0);
  assert.equal(clock.stepBy(1), 1);
  assert.equal(clock.playing, false);       // stepping pauses
  assert.equal(clock.stepBy(-5), 0);
  assert.equal(clock.seek(99), 9);
  assert.equal(clock.tick(5000), 9);        // paused: the clock stands
  for (let k = 0; k < 20; k++) clock.faster();
  assert.equal(clock.speed, SPEEDS.at(-1));
  assert.equal(clock.speed, 64);
  for (let k = 0; k < 20; k++) clock.slower();
  assert.equal(clock.speed, 0.25);
});
