import { test } from "node:test";
import assert from "node:assert/strict";
import { gzipSync } from "node:zlib";
import { base64ToBytes, base64ToBytesJs, decodeBlob, decodeRun, gunzip, typedView, undeltaHeading, undeltaInt32,
         undeltaUint16, weightsOfBirth, genealogyBytes } from "../decode.js";
import { encodeRun } from "../tools/page_writer.mjs";
import { smallRun } from "./small_run.js";

const blob = (array) => gzipSync(Buffer.from(array.buffer)).toString("base64");

test("base64 decodes like Buffer, ignoring whitespace and padding", () => {
  const bytes = Uint8Array.from({ length: 1000 }, (_, i) => (i * 7919) & 0xff);
  for (const n of [0, 1, 2, 3, 4, 5, 999, 1000]) {
    const text = Buffer.from(bytes.subarray(0, n)).toString("base64");
    const wrapped = text.replace(/.{10}/g, "$&\n ");
    assert.deepEqual(base64ToBytesJs(wrapped), bytes.subarray(0, n), `length ${n}`);
    assert.deepEqual(base64ToBytes(wrapped), bytes.subarray(0, n), `length ${n} (native if any)`);
  }
  assert.throws(() => base64ToBytesJs("AB*C"), /unexpected character/);
});

test("gunzip inflates a node:zlib gzip stream, with or without its size", async () => {
  const text = "medea ".repeat(50000);
  const packed = gzipSync(Buffer.from(text));
  assert.equal(new TextDecoder().decode(await gunzip(packed)), text);
  assert.equal(new TextDecoder().decode(await gunzip(packed, text.length)), text);
  await assert.rejects(gunzip(packed, 1000), /more than the 1000 bytes expected/);
  await assert.rejects(gunzip(packed.subarray(0, 100), text.length));  // cut short
});

test("typedView reads little-endian elements and checks the length", () => {
  const bytes = Uint8Array.from([0x01, 0x02, 0xff, 0xff, 0x00, 0x80]);
  assert.deepEqual(Array.from(typedView(bytes, "int16", 3)), [0x0201, -1, -32768]);
  assert.deepEqual(Array.from(typedView(bytes, "uint16", 3)), [0x0201, 65535, 32768]);
  assert.throws(() => typedView(bytes, "int32", 2, "x"), /x: 6 bytes inflated, expected 2 x int32/);
  assert.throws(() => typedView(bytes, "complex", 1), /unknown element type/);
});

test("a blob decodes to its typed array", async () => {
  const values = Float64Array.from([0, 117, 2 ** 52 + 1, -3.5]);
  const meta = { blobs: { birth_id: { type: "float64", length: 4 } } };
  assert.deepEqual(await decodeBlob(meta, "birth_id", blob(values)), values);
  await assert.rejects(decodeBlob(meta, "weights", blob(values)), /not described/);
});

test("positions: running sum from the start code modulo 2^16, robot-major, / pos_scale", () => {
  // Robot 0: codes 0, 96, 65535, 32 (wraps past 65535); robot 1: 640, 640, 0, 1.
  const deltas = Int16Array.from([0, 96, -97, 33, 0, 0, -640, 1]);
  const x = undeltaUint16(deltas, Uint16Array.from([0, 640]), 2, 4, 64);
  assert.deepEqual(Array.from(x), [0, 1.5, 65535 / 64, 0.5, 10, 10, 0, 1 / 64]);
  // int8 differences decode the same way.
  const narrow = undeltaUint16(Int8Array.from([0, 5, -6, 1]), Uint16Array.from([65534]), 1, 4, 1);
  assert.deepEqual(Array.from(narrow), [65534, 3, 65533, 65534]);
});

test("headings: heading_steps codes to a turn, in [0, 2 pi)", () => {
  const h = undeltaHeading(Int8Array.from([0, 127, -1, 2]), Uint16Array.from([256]), 1, 4, 1024);
  const expected = [Math.PI / 2, (383 / 1024) * 2 * Math.PI, (382 / 1024) * 2 * Math.PI,
                    (384 / 1024) * 2 * Math.PI];
  expected.forEach((v, i) => assert.ok(Math.abs(h[i] - v) < 1e-6, `frame ${i}: ${h[i]}`));
  const wrapped = undeltaHeading(Int8Array.from([0, 3]), Uint16Array.from([1022]), 1, 2, 1024);
  assert.ok(Math.abs(wrapped[1] - (1 / 1024) * 2 * Math.PI) < 1e-6);  // 1022 + 3 wraps to 1
});

test("genomes: ordinary int32 running sums per robot", () => {
  const g = undeltaInt32(Int32Array.from([5, 0, -6, 3, -1, 1, 0, 7]), 2, 4);
  assert.deepEqual(Array.from(g), [5, 5, -1, 2, -1, 0, 0, 7]);
});

test("a whole run decodes back to what was encoded", async () => {
  const run = smallRun();
  const page = encodeRun(run);
  const decoded = await decodeRun(page.meta, (name) => page.blobs[name] ?? null);
  assert.equal(decoded.robots, 3);
  assert.equal(decoded.frames, 5);
  const step = 1 / run.meta.quant.pos_scale;
  for (let k = 0; k < run.x.length; k++) {
    assert.ok(Math.abs(decoded.x[k] - run.x[k]) <= step / 2 + 1e-9, `x[${k}]`);
    assert.ok(Math.abs(decoded.y[k] - run.y[k]) <= step / 2 + 1e-9, `y[${k}]`);
    const dh = Math.abs(decoded.heading[k] - run.heading[k]);
    // Within half a heading step of the encoded value.
    assert.ok(Math.min(dh, 2 * Math.PI - dh) <= Math.PI / run.meta.quant.heading_steps + 1e-6,
              `heading[${k}]`);
  }
  assert.deepEqual(Array.from(decoded.genome), Array.from(run.genome));
  assert.deepEqual(Array.from(decoded.state), Array.from(run.state));
  assert.deepEqual(Array.from(decoded.births.parent), run.births.parent);
  assert.deepEqual(Array.from(decoded.births.id), run.births.id);
  assert.deepEqual(Array.from(decoded.food.from), run.food.from);
  assert.deepEqual(Array.from(decoded.times), run.meta.frames.times);
  const w = weightsOfBirth(decoded, 1);
  assert.ok(Math.abs(w[0] - run.births.weights[2] * run.meta.weights.scale) < 1e-12);
});

test("decodeRun refuses another format or a missing or short blob", async () => {
  const page = encodeRun(smallRun());
  const text = (name) => page.blobs[name] ?? null;
  await assert.rejects(decodeRun({ ...page.meta, format: 2 }, text), /format 2 is not 1/);
  await assert.rejects(decodeRun(page.meta, (n) => (n === "state" ? null : text(n))),
                       /no blob state/);
  assert.equal(page.meta.blobs.x.type, "int8");  // small steps: one byte per difference
  const short = { ...page.meta, blobs: { ...page.meta.blobs, x: { type: "int8", length: 14 } } };
  await assert.rejects(decodeRun(short, text), /x: more than the 14 bytes expected/);
  const long = { ...page.meta, blobs: { ...page.meta.blobs, x: { type: "int8", length: 16 } } };
  await assert.rejects(decodeRun(long, text), /x: 15 bytes inflated, expected 16 x int8/);
});

test("genealogyBytes adds up the inflated sizes of the second stage's blobs", () => {
  const { meta } = encodeRun(smallRun());
  // genome 15 x int32, 9 births x (8 + 4 + 8 + 4 + 4 + 4 + 1 + 4), weights 18 x int16, energy 15.
  assert.equal(genealogyBytes(meta), 60 + 9 * 37 + 36 + 15);
  assert.equal(genealogyBytes({ ...meta, energy: null }), 60 + 9 * 37 + 36);
});
