import { test } from "node:test";
import assert from "node:assert/strict";
import { LinkFinder } from "../links.js";

// A reproducible pseudo-random stream (xorshift32), so failures can be replayed.
function stream(seed) {
  let s = seed >>> 0;
  return () => {
    s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0;
    return s / 2 ** 32;
  };
}

function bruteForce(px, py, active, n, radius) {
  const out = [];
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      const dx = px[j] - px[i], dy = py[j] - py[i];
      if (active[i] && active[j] && dx * dx + dy * dy <= radius * radius) out.push(`${i}-${j}`);
    }
  }
  return out.sort();
}

function found(finder, px, py, active, n) {
  const { pairs, count } = finder.find(px, py, active, n);
  const out = [];
  for (let k = 0; k < count; k++) {
    const a = Math.min(pairs[2 * k], pairs[2 * k + 1]), b = Math.max(pairs[2 * k], pairs[2 * k + 1]);
    out.push(`${a}-${b}`);
  }
  return out.sort();
}

test("grid links equal the brute-force pairs of active robots", () => {
  const random = stream(12);
  const finder = new LinkFinder(300, 200, 20);
  for (const n of [0, 1, 50, 700]) {
    const px = Float32Array.from({ length: n }, () => random() * 300);
    const py = Float32Array.from({ length: n }, () => random() * 200);
    const active = Uint8Array.from({ length: n }, () => (random() < 0.7 ? 1 : 0));
    const expected = bruteForce(px, py, active, n, 20);
    if (n === 700) assert.ok(expected.length > 1000, `only ${expected.length} pairs`);
    assert.deepEqual(found(finder, px, py, active, n), expected, `${n} robots`);
  }
});

test("a pair exactly at the radius is linked; cell borders and the arena's edges work", () => {
  const finder = new LinkFinder(100, 100, 10);
  // Pairs across a cell border, on the far edges, and one just beyond the radius.
  const px = Float32Array.from([9.5, 19.5, 100, 100, 50, 60.001, 0, 0]);
  const py = Float32Array.from([5, 5, 100, 90, 50, 50, 0, 10]);
  const active = new Uint8Array(8).fill(1);
  assert.deepEqual(found(finder, px, py, active, 8), ["0-1", "2-3", "6-7"]);
  assert.deepEqual(found(finder, px, py, active, 8), bruteForce(px, py, active, 8, 10));
});
