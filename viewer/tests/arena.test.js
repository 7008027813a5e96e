import { test } from "node:test";
import assert from "node:assert/strict";
import { linkStride, MAX_LINKS_DRAWN, nearestRobot } from "../arena.js";
import { SpriteAtlas, HEADING_SPRITES } from "../robot_sprites.js";

test("a click picks the nearest robot within its reach, at the frame shown", () => {
  // Three robots over two frames (robot-major): at frame 1 robot 2 moves next to robot 0.
  const run = { robots: 3, frames: 2,
                x: Float32Array.from([10, 10, 50, 50, 90, 13]), y: Float32Array.from([10, 10, 10, 10, 10, 10]) };
  assert.equal(nearestRobot(run, 0, 11, 10, 5.5), 0);
  assert.equal(nearestRobot(run, 0, 15.4, 10, 5.5), 0);     // within radius + margin
  assert.equal(nearestRobot(run, 0, 15.6, 10, 5.5), -1);    // beyond
  assert.equal(nearestRobot(run, 1, 12, 10, 5.5), 2);       // robot 2 is nearer at frame 1
  assert.equal(nearestRobot(run, 1, 11, 10, 5.5), 0);
});

test("headings pick the sprite of the nearest of 32 directions", () => {
  const step = (2 * Math.PI) / HEADING_SPRITES;
  const atlas = { directions: HEADING_SPRITES };  // spriteOf needs only the atlas's directions
  const spriteOf = (kind, heading) => SpriteAtlas.prototype.spriteOf.call(atlas, kind, heading);
  assert.equal(spriteOf(0, 0), 0);
  assert.equal(spriteOf(0, 0.4 * step), 0);
  assert.equal(spriteOf(0, 0.6 * step), 1);
  assert.equal(spriteOf(2, 2 * Math.PI - 0.1 * step), 2 * HEADING_SPRITES);  // wraps to 0
  assert.equal(spriteOf(1, Math.PI), HEADING_SPRITES + HEADING_SPRITES / 2);
  assert.equal(spriteOf(1, -step), HEADING_SPRITES + HEADING_SPRITES - 1);
});

test("beyond MAX_LINKS_DRAWN links, every stride-th is drawn", () => {
  assert.equal(linkStride(0), 1);
  assert.equal(linkStride(MAX_LINKS_DRAWN), 1);
  assert.equal(linkStride(MAX_LINKS_DRAWN + 1), 2);
  assert.equal(linkStride(10 * MAX_LINKS_DRAWN), 10);
  assert.ok(Math.ceil(1234567 / linkStride(1234567)) <= MAX_LINKS_DRAWN);
});
