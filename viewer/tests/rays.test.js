import { test } from "node:test";
import assert from "node:assert/strict";
import { castRays, rayVsCapsule, rayVsDisc } from "../rays.js";

const near = (actual, expected, what) =>
  assert.ok(Math.abs(actual - expected) < 1e-9, `${what}: ${actual} is not ${expected}`);

// Robot 0 at (10, 25) heading along +x, 10 px from the left wall; robot 1 at (20, 25) ahead;
// a capsule under it from (5, 40) to (15, 40), 4 px thick (its strip is y in [38, 42]).
const world = {
  width: 100, height: 50, radius: 2.5, range: 20,
  obstacles: [{ ax: 5, ay: 40, bx: 15, by: 40, thickness: 4 }],
};
const robots = { x: Float32Array.from([10, 20]), y: Float32Array.from([25, 25]), n: 2 };

test("the 8 rays of a hand-worked case", () => {
  const { hits, origins } = castRays(world, robots, 0, 0);
  near(origins[0], 12.5, "ray 0 starts at the body's edge");
  const diagonal = 10 * Math.SQRT2 - 2.5;  // from the edge at 135 / 225 degrees to x = 0
  const expected = [
    5,         // 0: robot 1's disc, 17.5 - 12.5
    20,        // 45: passes beyond the capsule's end disc (an infinite strip would give 15.9)
    10.5,      // 90 (down): the capsule's strip at y = 38, from y = 27.5
    diagonal,  // 135: the left wall
    7.5,       // 180: the left wall
    diagonal,  // 225: the left wall
    20,        // 270: the top wall is 22.5 away, beyond the range
    20,        // 315: misses robot 1, the top wall is beyond the range
  ];
  expected.forEach((e, k) => near(hits[k], e, `ray ${k}`));
});

test("rays turn with the heading (y points down)", () => {
  const { hits } = castRays(world, robots, 0, Math.PI / 2);
  near(hits[0], 10.5, "ray 0 now points down at the capsule");
  near(hits[6], 5, "ray 6 (270 degrees from the heading) points at robot 1");
  const other = castRays(world, robots, 1, Math.PI);
  near(other.hits[0], 5, "robot 1 looking back at robot 0");
});

test("disc and capsule primitives: inside, tangent, behind, end caps", () => {
  near(rayVsDisc(0, 0, 1, 0, 100, 10, 0, 2), 8, "straight at a disc");
  near(rayVsDisc(0, 0, 1, 0, 100, 10, 2, 2), 10, "tangent");
  assert.equal(rayVsDisc(0, 0, 1, 0, 100, -10, 0, 2), -1);
  assert.equal(rayVsDisc(0, 0, 1, 0, 5, 10, 0, 2), -1);
  assert.equal(rayVsDisc(0, 0, 1, 0, 5, 1, 0, 2), 0);
  assert.equal(rayVsCapsule(5, 0, 1, 0, 100, 0, 0, 10, 0, 1), 0);     // inside the strip
  near(rayVsCapsule(-10, 0, 1, 0, 100, 0, 0, 10, 0, 1), 9, "along the axis: the end disc");
  near(rayVsCapsule(5, -10, 0, 1, 100, 0, 0, 10, 0, 1), 9, "across the side");
  assert.equal(rayVsCapsule(5, -10, 0, -1, 100, 0, 0, 10, 0, 1), -1);  // moving away
});
