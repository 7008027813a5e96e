// The run's embedded data (docs/viewer_format.md) decoded into plain typed arrays.
//
// Each blob is base64 of a gzip stream of a little-endian array. Poses, headings and genomes are
// delta-coded per robot (robot-major: element r * frames + i is robot r at frame i); decoding
// turns them back into absolute values once, at load, so that drawing a frame only indexes.

export const FORMAT_VERSION = 1;

const BLOB_TYPES = {
  int8: Int8Array, uint8: Uint8Array, int16: Int16Array, uint16: Uint16Array,
  int32: Int32Array, uint32: Uint32Array, float32: Float32Array, float64: Float64Array,
};

// Base64 character -> 6-bit value; 64 for whitespace (skipped), 65 for anything else.
const BASE64_VALUES = (() => {
  const table = new Uint8Array(256).fill(65);
  const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (let i = 0; i < alphabet.length; i++) table[alphabet.charCodeAt(i)] = i;
  for (const c of " \t\r\n\f") table[c.charCodeAt(0)] = 64;
  return table;
})();

// Standard base64 (with or without '=' padding, whitespace ignored) -> bytes: natively where
// the platform has Uint8Array.fromBase64 (which skips ASCII whitespace), else in JS.
export function base64ToBytes(text) {
  if (typeof Uint8Array.fromBase64 === "function") return Uint8Array.fromBase64(text);
  return base64ToBytesJs(text);
}

export function base64ToBytesJs(text) {
  const out = new Uint8Array(Math.floor((text.length * 3) / 4) + 3);
  let bits = 0, nbits = 0, n = 0;
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    if (code === 61) break;  // '=': padding ends the data
    const v = code < 256 ? BASE64_VALUES[code] : 65;
    if (v === 64) continue;
    if (v === 65) throw new Error(`base64: unexpected character ${JSON.stringify(text[i])} at ${i}`);
    bits = ((bits << 6) | v) & 0xffffff;
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out[n++] = (bits >> nbits) & 0xff;
    }
  }
  return out.subarray(0, n);
}

// Inflates a gzip stream (RFC 1952) with the platform's DecompressionStream. Given the
// inflated size, the chunks go straight into one buffer of that size (no concatenation).
export async function gunzip(bytes, expectedBytes = -1) {
  const inflater = new DecompressionStream("gzip");
  const writer = inflater.writable.getWriter();
  const written = writer.write(bytes).then(() => writer.close());
  written.catch(() => {});  // a corrupt stream is reported by the reader below
  const reader = inflater.readable.getReader();
  if (expectedBytes < 0) {
    const chunks = [];
    for (let r = await reader.read(); !r.done; r = await reader.read()) chunks.push(r.value);
    const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
    let at = 0;
    for (const c of chunks) { out.set(c, at); at += c.length; }
    return out;
  }
  const out = new Uint8Array(expectedBytes);
  let at = 0;
  for (let r = await reader.read(); !r.done; r = await reader.read()) {
    if (at + r.value.length > expectedBytes) {
      reader.cancel().catch(() => {});
      throw new Error(`more than the ${expectedBytes} bytes expected`);
    }
    out.set(r.value, at);
    at += r.value.length;
  }
  return at === expectedBytes ? out : out.subarray(0, at);
}

// A typed array of `type` over the inflated bytes, checked against the expected element count.
export function typedView(bytes, type, length, name = "blob") {
  const Type = BLOB_TYPES[type];
  if (!Type) throw new Error(`${name}: unknown element type ${JSON.stringify(type)}`);
  if (bytes.byteLength !== length * Type.BYTES_PER_ELEMENT) {
    throw new Error(`${name}: ${bytes.byteLength} bytes inflated, ` +
                    `expected ${length} x ${type} (${length * Type.BYTES_PER_ELEMENT})`);
  }
  // Inflated buffers start at offset 0, so every element type is aligned; copy otherwise.
  const aligned = bytes.byteOffset % Type.BYTES_PER_ELEMENT === 0 ? bytes : bytes.slice();
  return new Type(aligned.buffer, aligned.byteOffset, length);
}

// Inflates and types the blob `name` of the page, given its base64 text.
export async function decodeBlob(meta, name, base64Text) {
  const spec = meta.blobs && meta.blobs[name];
  if (!spec) throw new Error(`blob ${name} is not described in meta.blobs`);
  const Type = BLOB_TYPES[spec.type];
  if (!Type) throw new Error(`${name}: unknown element type ${JSON.stringify(spec.type)}`);
  const expectedBytes = spec.length * Type.BYTES_PER_ELEMENT;
  let bytes;
  try {
    bytes = await gunzip(base64ToBytes(base64Text), expectedBytes);
  } catch (error) {
    throw new Error(`${name}: ${error.message}`);
  }
  return typedView(bytes, spec.type, spec.length, name);
}

// Positions: per robot, the running sum of its differences from its start code, modulo
// `modulus` (2^16 for positions), divided by `scale`. Differences come as int8 or int16.
export function undeltaUint16(deltas, starts, robots, frames, scale, modulus = 65536) {
  const out = new Float32Array(robots * frames);
  const inv = 1 / scale, mask = modulus - 1;
  for (let r = 0; r < robots; r++) {
    const base = r * frames;
    let q = starts[r];
    for (let i = 0; i < frames; i++) {
      q = (q + deltas[base + i]) & mask;
      out[base + i] = q * inv;
    }
  }
  return out;
}

// Headings in radians, [0, 2 pi): the same running sum, with `steps` codes to a turn.
export function undeltaHeading(deltas, starts, robots, frames, steps) {
  return undeltaUint16(deltas, starts, robots, frames, steps / (2 * Math.PI), steps);
}

// Genome rows: ordinary int32 running sums per robot, in place (the deltas are not kept).
export function undeltaInt32(deltas, robots, frames) {
  const out = deltas;
  for (let r = 0; r < robots; r++) {
    const base = r * frames;
    let g = 0;
    for (let i = 0; i < frames; i++) {
      g = (g + deltas[base + i]) | 0;
      out[base + i] = g;
    }
  }
  return out;
}

function checkMeta(meta) {
  if (!meta || meta.format !== FORMAT_VERSION) {
    throw new Error(`page data format ${meta && meta.format} is not ${FORMAT_VERSION}: ` +
                    "the page and its data come from different medea versions");
  }
}

const BIRTH_BLOBS = ["birth_id", "birth_parent", "birth_time", "birth_robot", "birth_depth",
                     "birth_sigma", "birth_cause", "birth_branch", "weights"];

// Each generation's genome cluster per robot, and the births row of the genome clustered.
const CLUSTER_BLOBS = ["cluster", "cluster_genome"];

async function decodeBlobs(meta, names, blobText) {
  const raw = {};
  await Promise.all(names.map(async (name) => {
    const text = blobText(name);
    if (text == null) throw new Error(`the page has no blob ${name}`);
    raw[name] = await decodeBlob(meta, name, text);
  }));
  const perRobot = meta.robots.count * meta.frames.count;
  for (const name of ["x", "y", "heading", "state", "genome", "energy"]) {
    if (raw[name] && raw[name].length !== perRobot) {
      throw new Error(`blob ${name}: ${raw[name].length} elements, expected ` +
                      `${meta.robots.count} x ${meta.frames.count}`);
    }
  }
  if (meta.clusters) {
    for (const name of CLUSTER_BLOBS) {
      if (raw[name] && raw[name].length !== meta.clusters.generations * meta.robots.count) {
        throw new Error(`blob ${name}: ${raw[name].length} elements, expected ` +
                        `${meta.clusters.generations} x ${meta.robots.count}`);
      }
    }
  }
  return raw;
}

// What the first frame needs: poses, states, food. `genome`, `energy`, `births` stay null
// until attachGenealogy fills them in.
export async function decodePoses(meta, blobText) {
  checkMeta(meta);
  const robots = meta.robots.count, frames = meta.frames.count;
  const names = ["x", "y", "heading", "x_start", "y_start", "heading_start", "state"];
  if (meta.food) names.push("food_item", "food_from", "food_to");
  const raw = await decodeBlobs(meta, names, blobText);
  const scale = meta.quant.pos_scale;
  return {
    meta, robots, frames,
    times: Float64Array.from(meta.frames.times),
    x: undeltaUint16(raw.x, raw.x_start, robots, frames, scale),
    y: undeltaUint16(raw.y, raw.y_start, robots, frames, scale),
    heading: undeltaHeading(raw.heading, raw.heading_start, robots, frames,
                            meta.quant.heading_steps),
    state: raw.state,
    genome: null, energy: null, births: null, clusters: null,
    food: meta.food ? { item: raw.food_item, from: raw.food_from, to: raw.food_to } : null,
  };
}

// The rest: the genome each robot carries, energies, and the births table. Decoding can start
// after the first frame is drawn (decodeGenealogyBlobs), and joins the run (attachGenealogy).
function genealogyBlobNames(meta) {
  const names = ["genome", ...BIRTH_BLOBS];
  if (meta.energy) names.push("energy");
  if (meta.clusters) names.push(...CLUSTER_BLOBS);
  return names;
}

export function decodeGenealogyBlobs(meta, blobText) {
  return decodeBlobs(meta, genealogyBlobNames(meta), blobText);
}

// How many bytes the genealogy's blobs inflate to (what the second stage costs).
export function genealogyBytes(meta) {
  let bytes = 0;
  for (const name of genealogyBlobNames(meta)) {
    const spec = meta.blobs && meta.blobs[name];
    const Type = spec && BLOB_TYPES[spec.type];
    if (Type) bytes += spec.length * Type.BYTES_PER_ELEMENT;
  }
  return bytes;
}

export function attachGenealogy(run, raw) {
  const { robots, frames } = run;
  run.genome = undeltaInt32(raw.genome, robots, frames);
  run.energy = raw.energy || null;
  run.births = {
    count: raw.birth_id.length,
    id: raw.birth_id, parent: raw.birth_parent, time: raw.birth_time, robot: raw.birth_robot,
    depth: raw.birth_depth, sigma: raw.birth_sigma, cause: raw.birth_cause,
    branch: raw.birth_branch, weights: raw.weights,
  };
  run.clusters = raw.cluster
    ? { cluster: raw.cluster, genome: raw.cluster_genome,
        generations: run.meta.clusters.generations, sizes: run.meta.clusters.sizes }
    : null;
  return run;
}

// The whole run: `blobText(name)` returns the base64 text of blob `name` (or null if absent).
export async function decodeRun(meta, blobText) {
  const poses = await decodePoses(meta, blobText);
  return attachGenealogy(poses, await decodeGenealogyBlobs(meta, blobText));
}

// The weights of birth row `row`, scaled back to floats.
export function weightsOfBirth(run, row) {
  if (!run.meta.weights) return new Float64Array(0);
  const count = run.meta.weights.count, scale = run.meta.weights.scale;
  const out = new Float64Array(count);
  const q = run.births.weights;
  for (let k = 0; k < count; k++) out[k] = q[row * count + k] * scale;
  return out;
}

// The data scripts of a page document (ids medea-meta and medea-blob-NAME): the meta and a
// blobText(name) reader for the decoders above.
export function pageData(doc) {
  const metaNode = doc.getElementById("medea-meta");
  if (!metaNode) throw new Error("this page has no run data (no medea-meta script)");
  const meta = JSON.parse(metaNode.textContent);
  const blobText = (name) => {
    const node = doc.getElementById(`medea-blob-${name}`);
    return node ? node.textContent : null;
  };
  return { meta, blobText };
}
