#!/usr/bin/env node
// A synthetic replay page in the exact format of docs/viewer_format.md, for looking at the page
// and measuring it before (or without) a real `medea view`:
//
//   node viewer/tools/make_fixture.mjs --out /tmp/fixture.html [--robots 100] [--frames 2000]
//        [--every 1] [--lifetime 200] [--food 24] [--obstacles] [--truncated] [--seed 1]
//        [--width 1024] [--height 530]
//        [--bundle build/viewer/viewer_bundle.html]
//
// Robots random-walk with a pull towards the sun of the moment (two suns that swap), harvest
// food, lose energy, and at each lifetime's end take a mutated copy of a nearby robot's genome,
// so the births table has branching lineages. Without --bundle the page is bundled first with
// `cmake -P viewer/bundle.cmake`.

import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { dataScripts, encodeRun } from "./page_writer.mjs";
import { branchesOf, extantNewick } from "./fixture_genealogy.mjs";

const VIEWER_DIR = join(dirname(fileURLToPath(import.meta.url)), "..");
const WEIGHT_COUNT = 67, WEIGHT_SCALE = 3.05e-5;

function parseArgs(argv) {
  const options = { robots: 100, frames: 2000, every: 1, lifetime: 200, food: 24, seed: 1,
                    obstacles: false, truncated: false, out: null, bundle: null, width: 1024, height: 530 };
  for (let k = 0; k < argv.length; k++) {
    const name = argv[k].replace(/^--/, "");
    if (!(name in options)) throw new Error(`unknown option ${argv[k]}`);
    if (typeof options[name] === "boolean") { options[name] = true; continue; }
    const value = argv[++k];
    if (value === undefined) throw new Error(`${argv[k - 1]} needs a value`);
    if (options[name] === null) { options[name] = value; continue; }  // a path
    options[name] = Number(value);
    if (!Number.isFinite(options[name]) || options[name] < 0) throw new Error(`${argv[k - 1]} must be a number`);
  }
  if (!options.out) throw new Error("--out FILE is required");
  return options;
}

// Mulberry32: a small reproducible stream.
function randomStream(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const OBSTACLES = [
  { ax: 294, ay: 86, bx: 349, by: 162, thickness: 11 }, { ax: 486, ay: 142, bx: 603, by: 333, thickness: 11 },
  { ax: 729, ay: 296, bx: 874, by: 463, thickness: 11 }, { ax: 216, ay: 436, bx: 351, by: 363, thickness: 11 },
];

class Births {
  constructor() {
    this.id = []; this.parent = []; this.time = []; this.robot = []; this.depth = [];
    this.sigma = []; this.cause = []; this.weights = [];
  }

  add(parentRow, time, robot, random) {
    const row = this.id.length;
    this.id.push(row === 0 ? 0 : this.id[row - 1] + 1 + Math.floor(random() * 3));
    this.parent.push(parentRow);
    this.time.push(time);
    this.robot.push(robot);
    this.depth.push(parentRow >= 0 ? this.depth[parentRow] + 1 : 0);
    const base = parentRow >= 0 ? this.sigma[parentRow] : 0.05 + 0.2 * random();
    this.sigma.push(Math.min(0.5, Math.max(0.01, base * Math.exp(0.3 * (random() - 0.5)))));
    this.cause.push(parentRow >= 0 ? 1 : 0);
    for (let k = 0; k < WEIGHT_COUNT; k++) {
      const w = parentRow >= 0 ? this.weights[parentRow * WEIGHT_COUNT + k] * WEIGHT_SCALE : random() * 2 - 1;
      const mutated = Math.max(-0.99, Math.min(0.99, w + (random() - 0.5) * this.sigma[row]));
      this.weights.push(Math.round(mutated / WEIGHT_SCALE));
    }
    return row;
  }
}

function simulate(o) {
  const random = randomStream(o.seed);
  const n = o.robots, frames = o.frames, W = o.width, H = o.height, radius = 2.5;
  const x = new Float64Array(n * frames), y = new Float64Array(n * frames), heading = new Float64Array(n * frames);
  const state = new Uint8Array(n * frames), genome = new Int32Array(n * frames), energy = new Uint8Array(n * frames);
  const suns = [[W - 50, H / 2], [50, H / 2]];
  const sunPeriod = Math.max(1, Math.floor((frames * o.every) / 3));
  const sunAt = (step) => Math.floor(step / sunPeriod) % 2;
  const foodItems = Array.from({ length: o.food }, () => [20 + random() * (W - 40), 20 + random() * (H - 40)]);
  const foodBack = new Float64Array(o.food);
  const food = { item: [], from: [], to: [] };
  const births = new Births();
  const cx = Float64Array.from({ length: n }, () => radius + random() * (W - 2 * radius));
  const cy = Float64Array.from({ length: n }, () => radius + random() * (H - 2 * radius));
  const ch = Float64Array.from({ length: n }, () => random() * 2 * Math.PI);
  const carried = Int32Array.from({ length: n }, (_, r) => births.add(-1, 0, r, random));
  const level = new Float64Array(n).fill(800);
  const st = new Uint8Array(n);
  let step = 0;
  for (let i = 0; i < frames; i++) {
    for (let r = 0; r < n; r++) {
      const k = r * frames + i;
      x[k] = cx[r]; y[k] = cy[r]; heading[k] = ((ch[r] % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
      state[k] = st[r]; genome[k] = carried[r]; energy[k] = Math.round((level[r] / 800) * 255);
    }
    for (let s = 0; s < o.every && i + 1 < frames; s++, step++) {
      const [sx, sy] = suns[sunAt(step)];
      for (let r = 0; r < n; r++) {
        if (st[r] !== 0) continue;
        const toSun = Math.atan2(sy - cy[r], sx - cx[r]);
        let turn = Math.atan2(Math.sin(toSun - ch[r]), Math.cos(toSun - ch[r]));
        ch[r] += 0.05 * turn * (r % 3 === 0 ? 0 : 1) + (random() - 0.5) * 0.6;
        cx[r] += 1.4 * Math.cos(ch[r]); cy[r] += 1.4 * Math.sin(ch[r]);
        if (cx[r] < radius || cx[r] > W - radius) { ch[r] = Math.PI - ch[r]; cx[r] = Math.min(W - radius, Math.max(radius, cx[r])); }
        if (cy[r] < radius || cy[r] > H - radius) { ch[r] = -ch[r]; cy[r] = Math.min(H - radius, Math.max(radius, cy[r])); }
        level[r] = Math.max(0, level[r] - 1);
        if (level[r] === 0) st[r] = 3;
      }
      for (let f = 0; f < o.food; f++) {
        if (foodBack[f] > step * 1000) continue;
        for (let r = 0; r < n; r++) {
          if (st[r] === 0 && Math.hypot(cx[r] - foodItems[f][0], cy[r] - foodItems[f][1]) <= 5) {
            level[r] = Math.min(800, level[r] + 150);
            foodBack[f] = (step + 1 + 300) * 1000;
            food.item.push(f); food.from.push((step + 1) * 1000); food.to.push(foodBack[f]);
            break;
          }
        }
      }
      if ((step + 1) % o.lifetime === 0) endLifetimes(step + 1);
    }
  }

  // Each robot that is not deaf takes a mutated genome of a random robot nearby (or listens).
  function endLifetimes(at) {
    const next = carried.slice();
    for (let r = 0; r < n; r++) {
      if (st[r] === 2) continue;
      if (random() < 0.01) { st[r] = 2; next[r] = -1; continue; }
      let source = -1;
      for (let tries = 0; tries < 8 && source < 0; tries++) {
        const c = Math.floor(random() * n);
        if (carried[c] >= 0 && st[c] === 0 && Math.hypot(cx[c] - cx[r], cy[c] - cy[r]) < 200) source = c;
      }
      if (source < 0) { next[r] = -1; st[r] = 1; continue; }
      next[r] = births.add(carried[source], at * 1000, r, random);
      st[r] = 0;
      level[r] = 800;
    }
    carried.set(next);
  }

  return { x, y, heading, state, genome, energy, births, food, foodItems, suns, sunPeriod, steps: step };
}

function indicatorsOf(sim, o) {
  const columns = ["generation", "end_time", "active_robots", "mean_list_size", "mean_sigma", "sigma_q1",
                   "sigma_median", "sigma_q3", "births", "energy_balance", "altruism_cost_mean"];
  const generations = Math.max(1, Math.ceil(sim.steps / o.lifetime));
  const rows = [];
  for (let g = 0; g < generations; g++) {
    const from = g * o.lifetime * 1000, to = (g + 1) * o.lifetime * 1000;
    const sigmas = sim.births.sigma.filter((_, r) => sim.births.time[r] >= from && sim.births.time[r] < to).sort((a, b) => a - b);
    const q = (p) => (sigmas.length ? sigmas[Math.floor(p * (sigmas.length - 1))] : null);
    const frame = Math.min(o.frames - 1, Math.floor(to / 1000 / o.every));
    let active = 0;
    for (let r = 0; r < o.robots; r++) active += sim.state[r * o.frames + frame] === 0 ? 1 : 0;
    const mean = sigmas.length ? sigmas.reduce((a, b) => a + b, 0) / sigmas.length : null;
    rows.push([g, to, active, 1 + active / 20, mean, q(0.25), q(0.5), q(0.75), sigmas.length,
               (active - o.robots / 2) * 10, null]);
  }
  return { columns, rows };
}

function pageRun(sim, o) {
  const frames = o.frames;
  const times = Array.from({ length: frames }, (_, i) => i * o.every * 1000);
  if (o.truncated && frames > 2) times[frames - 1] = times[frames - 2] + Math.max(1, Math.floor(o.every / 2)) * 1000;
  const extant = [...new Set(Array.from({ length: o.robots }, (_, r) => sim.genome[r * frames + frames - 1]).filter((g) => g >= 0))];
  const { branch, tops } = branchesOf(sim.births.parent, extant);
  const generations = Math.max(1, Math.ceil((frames - 1) * o.every / o.lifetime));
  const changes = [];
  for (let t = 0, k = 0; t <= times[frames - 1]; t += sim.sunPeriod * 1000, k++) changes.push([t, k % 2]);
  return {
    meta: {
      format: 1, title: `fixture of ${o.robots} robots, seed ${o.seed}`, scenario: "fixture", seed: o.seed,
      engine_version: "fixture", log: "fixture.mlog",
      truncated: o.truncated ? "the log is truncated at offset 123456 (a synthetic fixture)" : null,
      time: { units_per_step: 1000, lifetime_steps: o.lifetime, seconds_per_step: null, generations,
              end_time: generations * o.lifetime * 1000, asynchronous: false },
      arena: { width: o.width, height: o.height, obstacles: o.obstacles ? OBSTACLES : [] },
      robots: { count: o.robots, radius: 2.5, sensor_range: 64, radio_radius: 32 },
      sun: { positions: sim.suns, changes },
      food: o.food ? { radius: 5, items: sim.foodItems, from_time: 0 } : null,
      energy: { max: 800 },
      sigma: { min: 0.01, max: 0.5 },
      frames: { count: frames, every: o.every, first: 0, times },
      quant: { pos_scale: Math.min(8, 65535 / Math.max(o.width, o.height)), heading_steps: 1024 },
      weights: { count: WEIGHT_COUNT, scale: WEIGHT_SCALE,
                 names: Array.from({ length: WEIGHT_COUNT }, (_, k) => k < 64 ? `input_${k % 16}->hidden_${k >> 4}` : `bias->out_${k - 64}`) },
      genealogy: { extant, branches: tops, newick: extantNewick(sim.births.parent, sim.births.id, sim.births.depth, extant) },
      indicators: indicatorsOf(sim, o),
      palette: PALETTE,
    },
    x: sim.x, y: sim.y, heading: sim.heading, state: sim.state, genome: sim.genome, energy: sim.energy,
    births: { ...sim.births, branch: Array.from(branch) },
    food: o.food ? sim.food : null,
  };
}

const PALETTE = {
  state: ["#2e9e4f", "#e0a526", "#8a8f99", "#c8323c"],
  state_names: ["active", "listening", "deaf", "exhausted"],
  branches: ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"],
  no_branch: "#b9bec7",
  ramp: ["#440154", "#3b528b", "#21918c", "#5ec962", "#fde725"],
  background: "#fbfbf8", wall: "#2b2b2b", obstacle: "#5a5a5a",
  sun: "#f5c518", food: "#7cc242", food_away: "#d9ead0", radio: "#6aa6ff", ray: "#d6336c",
};

function bundledPage(bundle) {
  if (bundle) return readFileSync(bundle, "utf8");
  const out = join(mkdtempSync(join(tmpdir(), "medea-viewer-")), "viewer_bundle.html");
  execFileSync("cmake", [`-DIN=${VIEWER_DIR}`, `-DOUT=${out}`, "-P", join(VIEWER_DIR, "bundle.cmake")]);
  return readFileSync(out, "utf8");
}

function main() {
  let o;
  try {
    o = parseArgs(process.argv.slice(2));
  } catch (error) {
    console.error(`make_fixture: ${error.message}`);
    process.exit(2);
  }
  const sim = simulate(o);
  const page = bundledPage(o.bundle).replace("<!--MEDEA-DATA-->", () => dataScripts(encodeRun(pageRun(sim, o))));
  writeFileSync(o.out, page);
  console.log(`${o.out}: ${o.robots} robots x ${o.frames} frames, ${sim.births.id.length} births, ` +
              `${(page.length / 1e6).toFixed(1)} MB`);
}

main();
