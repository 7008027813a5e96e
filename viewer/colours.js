// Colours of the page, all from meta.palette (the same ones `medea frame` writes in its SVG).
//
// Robots are drawn in batches, one path per colour, so each colouring maps a robot to a bucket
// (a small integer) and a bucket to a colour. Sigma and energy are continuous: they are
// quantised to RAMP_LEVELS buckets along the ramp, finer than the eye separates.

import { sunTrack } from "./sun.js";

export const RAMP_LEVELS = 48;
export const COLOUR_MODES = ["state", "lineage", "sigma", "energy", "region", "cluster"];

// The consensus regions of `medea consensus` (docs/consensus.md) at its default thresholds:
// toward the sun within NEAR x its reach (its distance to the arena's farthest corner), away
// from it beyond FAR x its reach.
export const REGION_NEAR = 0.25;
export const REGION_FAR = 0.75;
const ACTIVE_STATE = 0;

// 1 toward, 2 between, 3 away from a sun at (sx, sy) in a width x height arena; 0 without a sun.
export function regionOf(x, y, sx, sy, width, height) {
  if (Number.isNaN(sx)) return 0;
  const reach = Math.hypot(Math.max(sx, width - sx), Math.max(sy, height - sy));
  const d = Math.hypot(x - sx, y - sy);
  return d <= REGION_NEAR * reach ? 1 : d >= REGION_FAR * reach ? 3 : 2;
}

// The run's generation of frame `frame`, clamped to the generations the clusters cover (the
// run's end time belongs to its last generation).
export function clusterGeneration(run, frame) {
  const { time } = run.meta;
  const t = run.times ? run.times[frame] : run.meta.frames.times[frame];
  const g = Math.floor(t / (time.lifetime_steps * time.units_per_step));
  return Math.max(0, Math.min(g, run.clusters.generations - 1));
}

// Robot r's genome cluster at frame `frame` (1..k), or 0: no genome, or not the genome that was
// clustered at its generation's end (one born since).
export function clusterOf(run, frame, r) {
  const g = clusterGeneration(run, frame);
  const at = g * run.robots + r;
  const row = run.genome[r * run.frames + frame];
  return row >= 0 && run.clusters.genome[at] === row ? run.clusters.cluster[at] : 0;
}

export function clamp01(t) {
  return t < 0 ? 0 : t > 1 ? 1 : t;  // NaN stays NaN
}

export function parseHex(hex) {
  const m = /^#([0-9a-f]{6})$/i.exec(hex);
  if (!m) throw new Error(`not a #rrggbb colour: ${hex}`);
  const v = parseInt(m[1], 16);
  return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
}

export function toHex(rgb) {
  return "#" + rgb.map((c) => Math.round(c).toString(16).padStart(2, "0")).join("");
}

// Linear interpolation in RGB between the ramp's stops, t in [0, 1] (clamped).
export function rampColour(ramp, t) {
  const stops = ramp.map(parseHex);
  const segments = stops.length - 1;
  const pos = clamp01(t) * segments;
  const k = Math.min(Math.floor(pos), segments - 1);
  const f = pos - k;
  return toHex(stops[k].map((c, j) => c + (stops[k + 1][j] - c) * f));
}

// Where sigma sits on the ramp: logarithmic between meta.sigma.min and max, clamped.
export function sigmaFraction(sigma, min, max) {
  return clamp01((Math.log(sigma) - Math.log(min)) / (Math.log(max) - Math.log(min)));
}

// Energy blob codes are round(level / max * 255), so the ramp's t is code / 255.
export function energyFraction(code) {
  return clamp01(code / 255);
}

export function branchColour(palette, branch) {
  return branch >= 0 ? palette.branches[branch % palette.branches.length] : palette.no_branch;
}

// The colour scaled towards black: robot outlines and heading ticks.
export function darker(hex, factor = 0.55) {
  return toHex(parseHex(hex).map((c) => c * factor));
}

function rampBuckets(ramp) {
  return Array.from({ length: RAMP_LEVELS }, (_, k) => rampColour(ramp, k / (RAMP_LEVELS - 1)));
}

function rampBucket(t) {
  return Math.round(clamp01(t) * (RAMP_LEVELS - 1));
}

// A colouring of the robots: `colours[b]` for bucket b, and `assign(frame, out)` filling out[r]
// with robot r's bucket at that frame. Lineage, sigma and energy of a robot without a genome
// use the palette's no_branch colour (bucket 0).
export function makeColouring(mode, run) {
  const { meta, frames, robots, state, genome, births, energy } = run;
  const palette = meta.palette;
  if (mode === "state" || (mode === "energy" && !energy) || (mode === "cluster" && !run.clusters)) {
    return {
      mode: "state", colours: palette.state.slice(),
      assign(frame, out) {
        for (let r = 0; r < robots; r++) out[r] = state[r * frames + frame];
      },
    };
  }
  if (mode === "lineage") {
    const n = palette.branches.length;
    return {
      mode, colours: [palette.no_branch, ...palette.branches],
      assign(frame, out) {
        for (let r = 0; r < robots; r++) {
          const g = genome[r * frames + frame];
          const b = g >= 0 ? births.branch[g] : -1;
          out[r] = b >= 0 ? 1 + (b % n) : 0;
        }
      },
    };
  }
  if (mode === "sigma") {
    const { min, max } = meta.sigma;
    const bucketOfRow = Uint16Array.from(births.sigma, (s) => 1 + rampBucket(sigmaFraction(s, min, max)));
    return {
      mode, colours: [palette.no_branch, ...rampBuckets(palette.ramp)],
      assign(frame, out) {
        for (let r = 0; r < robots; r++) {
          const g = genome[r * frames + frame];
          out[r] = g >= 0 ? bucketOfRow[g] : 0;
        }
      },
    };
  }
  if (mode === "energy") {
    return {
      mode, colours: [palette.no_branch, ...rampBuckets(palette.ramp)],
      assign(frame, out) {
        for (let r = 0; r < robots; r++) {
          const k = r * frames + frame;
          out[r] = genome[k] >= 0 ? 1 + rampBucket(energyFraction(energy[k])) : 0;
        }
      },
    };
  }
  if (mode === "region") {
    const sun = sunTrack(meta, run.times || Float64Array.from(meta.frames.times));
    const { width, height } = meta.arena;
    return {
      mode, colours: regionColours(palette),
      assign(frame, out) {
        for (let r = 0; r < robots; r++) {
          const k = r * frames + frame;
          out[r] = state[k] === ACTIVE_STATE
            ? regionOf(run.x[k], run.y[k], sun.x[frame], sun.y[frame], width, height) : 0;
        }
      },
    };
  }
  if (mode === "cluster") {
    return {
      mode, colours: [palette.no_branch, ...palette.branches],
      // The legend names the clusters of the frame's generation.
      legendKey: (frame) => clusterGeneration(run, frame),
      assign(frame, out) {
        for (let r = 0; r < robots; r++) out[r] = clusterOf(run, frame, r);
      },
    };
  }
  throw new Error(`unknown colour mode ${mode}`);
}

// No region (inactive, or no sun), toward, between, away: the ramp's bright end for the sun.
function regionColours(palette) {
  return [palette.no_branch, rampColour(palette.ramp, 1), rampColour(palette.ramp, 0.5),
          rampColour(palette.ramp, 0)];
}

// Legend entries: {label, colour} swatches, or {ramp, low, high} for a continuous scale. The
// cluster legend is that of frame `frame`'s generation.
export function legendOf(mode, run, frame = 0) {
  const { meta } = run;
  const palette = meta.palette;
  if (mode === "state" || (mode === "energy" && !run.energy) ||
      (mode === "cluster" && !run.clusters)) {
    return palette.state.map((colour, k) => ({ label: palette.state_names[k], colour }));
  }
  if (mode === "lineage") {
    // Colours repeat every palette.branches.length branches: one swatch per colour in use,
    // naming its branches (and the top genome when there is only one).
    const tops = (meta.genealogy && meta.genealogy.branches) || [], n = palette.branches.length;
    const entries = palette.branches.slice(0, Math.min(n, tops.length)).map((colour, k) => {
      const same = tops.map((_, b) => b).filter((b) => b % n === k);
      const label = same.length === 1 ? `branch ${k} (genome ${run.births.id[tops[k]]})`
                                      : `branches ${same.slice(0, 4).join(", ")}${same.length > 4 ? ", …" : ""}`;
      return { label, colour };
    });
    return [...entries, { label: "no branch / no genome", colour: palette.no_branch }];
  }
  if (mode === "region") {
    const [none, toward, between, away] = regionColours(palette);
    return [{ label: `toward the sun (within ${REGION_NEAR} of its reach)`, colour: toward },
            { label: "between", colour: between },
            { label: `away from the sun (beyond ${REGION_FAR} of its reach)`, colour: away },
            { label: "inactive / no sun", colour: none }];
  }
  if (mode === "cluster") {
    const g = clusterGeneration(run, frame);
    const n = palette.branches.length;
    const entries = run.clusters.sizes[g].map((size, c) => ({
      label: `${c === 0 ? `generation ${g}: ` : ""}cluster ${c + 1} ` +
             `(${size} genome${size === 1 ? "" : "s"})`,
      colour: palette.branches[c % n],
    }));
    return [...entries, { label: "not clustered / no genome", colour: palette.no_branch }];
  }
  const ramp = mode === "sigma"
    ? { ramp: palette.ramp, low: `σ ${meta.sigma.min}`, high: `σ ${meta.sigma.max}`, log: true }
    : { ramp: palette.ramp, low: "energy 0", high: `energy ${meta.energy.max}` };
  return [ramp, { label: "no genome", colour: palette.no_branch }];
}
