// Writes run data in the page format of docs/viewer_format.md from absolute values: the same
// encoding `medea view` does in C++, for the synthetic fixture and the unit tests (node only).

import { gzipSync } from "node:zlib";

const TYPE_OF = {
  Int8Array: "int8", Uint8Array: "uint8", Int16Array: "int16", Uint16Array: "uint16",
  Int32Array: "int32", Uint32Array: "uint32", Float32Array: "float32", Float64Array: "float64",
};

// A typed array -> base64 of its gzip'd little-endian bytes, wrapped at 76 columns.
export function blobText(array) {
  const bytes = Buffer.from(array.buffer, array.byteOffset, array.byteLength);
  return gzipSync(bytes, { level: 6 }).toString("base64").replace(/.{76}/g, "$&\n");
}

// Robot-major absolute codes -> { deltas, starts }: per robot, the start code and the
// differences from one frame to the next modulo `modulus` (element 0 is 0), as int8 when every
// difference fits, else int16 (as `medea view` writes them).
export function deltaCodes(codes, robots, frames, modulus = 65536) {
  const wide = new Int16Array(robots * frames);
  const starts = new Uint16Array(robots);
  let fitsInt8 = true;
  for (let r = 0; r < robots; r++) {
    starts[r] = codes[r * frames] & (modulus - 1);
    for (let i = 1; i < frames; i++) {
      let d = (codes[r * frames + i] - codes[r * frames + i - 1]) & (modulus - 1);
      if (d >= modulus / 2) d -= modulus;
      wide[r * frames + i] = d;
      if (d < -128 || d > 127) fitsInt8 = false;
    }
  }
  return { deltas: fitsInt8 ? Int8Array.from(wide) : wide, starts };
}

export function deltaInt32(values, robots, frames) {
  const out = new Int32Array(robots * frames);
  for (let r = 0; r < robots; r++) {
    let prev = 0;
    for (let i = 0; i < frames; i++) {
      out[r * frames + i] = (values[r * frames + i] - prev) | 0;
      prev = values[r * frames + i];
    }
  }
  return out;
}

export function quantisePositions(values, scale) {
  return Uint16Array.from(values, (v) => Math.round(v * scale) & 0xffff);
}

export function quantiseHeadings(values, steps) {
  return Uint16Array.from(values, (h) => Math.round((h / (2 * Math.PI)) * steps) & (steps - 1));
}

// run: { meta (without blobs), x, y, heading (Float64Array robot-major), state (Uint8Array),
// genome (Int32Array), energy (Uint8Array or null), births: {id, parent, ...}, food: {...} }.
// Returns { meta, blobs: {name: base64 text} }.
export function encodeRun(run) {
  const robots = run.meta.robots.count, frames = run.meta.frames.count;
  const { pos_scale: scale, heading_steps: steps } = run.meta.quant;
  const x = deltaCodes(quantisePositions(run.x, scale), robots, frames);
  const y = deltaCodes(quantisePositions(run.y, scale), robots, frames);
  const heading = deltaCodes(quantiseHeadings(run.heading, steps), robots, frames, steps);
  const arrays = {
    x: x.deltas, x_start: x.starts, y: y.deltas, y_start: y.starts,
    heading: heading.deltas, heading_start: heading.starts,
    state: run.state,
    genome: deltaInt32(run.genome, robots, frames),
    birth_id: Float64Array.from(run.births.id),
    birth_parent: Int32Array.from(run.births.parent),
    birth_time: Float64Array.from(run.births.time),
    birth_robot: Uint32Array.from(run.births.robot),
    birth_depth: Uint32Array.from(run.births.depth),
    birth_sigma: Float32Array.from(run.births.sigma),
    birth_cause: Uint8Array.from(run.births.cause),
    birth_branch: Int32Array.from(run.births.branch),
    weights: Int16Array.from(run.births.weights),
  };
  if (run.energy) arrays.energy = run.energy;
  if (run.food) {
    arrays.food_item = Uint32Array.from(run.food.item);
    arrays.food_from = Float64Array.from(run.food.from);
    arrays.food_to = Float64Array.from(run.food.to);
  }
  const meta = { ...run.meta, births: arrays.birth_id.length, blobs: {} };
  const blobs = {};
  for (const [name, array] of Object.entries(arrays)) {
    meta.blobs[name] = { type: TYPE_OF[array.constructor.name], length: array.length };
    blobs[name] = blobText(array);
  }
  return { meta, blobs };
}

// The data scripts that replace <!--MEDEA-DATA--> in the page template.
export function dataScripts({ meta, blobs }) {
  const json = JSON.stringify(meta).replace(/</g, "\\u003c");
  const parts = [`<script id="medea-meta" type="application/json">${json}</script>`];
  for (const [name, text] of Object.entries(blobs)) {
    parts.push(`<script id="medea-blob-${name}" type="application/octet-stream">\n${text}\n</script>`);
  }
  return parts.join("\n");
}
