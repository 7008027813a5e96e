import { test } from "node:test";
import assert from "node:assert/strict";
import { distanceDensity, timeBinOfFrame } from "../density.js";
import { sunIndexAt, sunTrack } from "../sun.js";

test("distances to the sun are binned by time and distance", () => {
  // Two robots over 4 frames; the sun at (0, 0), (0, 0), none, then (10, 0).
  const x = Float32Array.from([0, 6, 0, 20, /**/ 3, 19.9, 0, 10]);
  const y = Float32Array.from([0, 0, 0, 0, /**/ 4, 0, 0, 30]);
  const d = distanceDensity({
    x, y, robots: 2, frames: 4,
    sunX: Float64Array.from([0, 0, NaN, 10]), sunY: Float64Array.from([0, 0, NaN, 0]),
    timeBins: 2, distanceBins: 4, maxDistance: 20,
  });
  // Distances: robot 0: 0, 6, -, 10; robot 1: 5, 19.9, -, 30 (beyond: the last bin).
  assert.deepEqual(Array.from(d.counts), [1, 2, 0, 1, /**/ 0, 0, 1, 1]);
  assert.equal(d.max, 2);
  assert.equal(timeBinOfFrame(d, 1, 4), 0);
  assert.equal(timeBinOfFrame(d, 2, 4), 1);
});

test("there are never more time bins than frames", () => {
  const d = distanceDensity({
    x: Float32Array.from([1, 2, 3]), y: new Float32Array(3), robots: 1, frames: 3,
    sunX: new Float64Array(3), sunY: new Float64Array(3),
    timeBins: 100, distanceBins: 4, maxDistance: 4,
  });
  assert.equal(d.timeBins, 3);
  assert.deepEqual(Array.from(d.counts), [0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
});

test("the sun of the moment is the last change at or before it", () => {
  const changes = [[1000, 0], [5000, 1], [9000, 0]];
  assert.equal(sunIndexAt(changes, 999), -1);
  assert.equal(sunIndexAt(changes, 1000), 0);
  assert.equal(sunIndexAt(changes, 4999), 0);
  assert.equal(sunIndexAt(changes, 5000), 1);
  assert.equal(sunIndexAt(changes, 1e9), 0);
  const track = sunTrack({ sun: { positions: [[1, 2], [3, 4]], changes } },
                         Float64Array.from([0, 1000, 6000]));
  assert.deepEqual(Array.from(track.x), [NaN, 1, 3]);
  assert.deepEqual(Array.from(track.y), [NaN, 2, 4]);
});
