// A hand-made run of 3 robots over 5 frames (2-step lifetimes, so frames 0-1 are generation 0,
// 2-3 generation 1, 4 generation 2), with a genealogy whose branches are worked out by hand:
//
//   row: id   parent  depth  branch          extant at the last frame: rows 6, 7, 8
//    0:   0    -       0     -1  (MRCA)      root 0 has two child subtrees with extant
//    1:   1    -       0     -1              genomes (rows 3 and 4): branch 0 is row 3's,
//    2:   2    -       0     -1              branch 1 row 4's.
//    3:  10    0       1      0
//    4:  11    0       1      1              newick: ((21:1,22:1)11:1,20:2)0;
//    5:  12    1       1     -1
//    6:  20    3       2      0
//    7:  21    4       2      1
//    8:  22    4       2      1

export const PALETTE = {
  state: ["#2e9e4f", "#e0a526", "#8a8f99", "#c8323c"],
  state_names: ["active", "listening", "deaf", "exhausted"],
  branches: ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
             "#7f7f7f", "#bcbd22", "#17becf"],
  no_branch: "#b9bec7",
  ramp: ["#440154", "#3b528b", "#21918c", "#5ec962", "#fde725"],
  background: "#fbfbf8", wall: "#2b2b2b", obstacle: "#5a5a5a",
  sun: "#f5c518", food: "#7cc242", food_away: "#d9ead0",
  radio: "#6aa6ff", ray: "#d6336c",
};

export function smallRun() {
  const robots = 3, frames = 5;
  const x = new Float64Array(robots * frames), y = new Float64Array(robots * frames);
  const heading = new Float64Array(robots * frames);
  for (let r = 0; r < robots; r++) {
    for (let i = 0; i < frames; i++) {
      x[r * frames + i] = 10 + 20 * r + 1.3 * i;
      y[r * frames + i] = 25 + 5 * Math.sin(i + r);
      heading[r * frames + i] = (0.7 * i + r) % (2 * Math.PI);
    }
  }
  return {
    meta: {
      format: 1, title: "small, seed 1", scenario: "small", seed: 1, engine_version: "test",
      log: "small.mlog", truncated: null,
      time: { units_per_step: 1000, lifetime_steps: 2, seconds_per_step: null, generations: 3,
              end_time: 6000, asynchronous: false },
      arena: { width: 100, height: 50,
               obstacles: [{ ax: 40, ay: 10, bx: 60, by: 10, thickness: 4 }] },
      robots: { count: robots, radius: 2.5, sensor_range: 20, radio_radius: 15 },
      sun: { positions: [[90, 25], [10, 25]], changes: [[0, 0], [2000, 1]] },
      food: { radius: 5, items: [[20, 20], [70, 30]], from_time: 0 },
      energy: { max: 100 },
      sigma: { min: 0.01, max: 0.5 },
      frames: { count: frames, every: 1, first: 0, times: [0, 1000, 2000, 3000, 4000] },
      quant: { pos_scale: 64, heading_steps: 1024 },
      weights: { count: 2, scale: 0.001, names: ["proximity_0->translation", "bias->rotation"] },
      genealogy: { extant: [6, 7, 8], branches: [3, 4], newick: "((21:1,22:1)11:1,20:2)0;\n" },
      indicators: {
        columns: ["generation", "end_time", "active_robots", "mean_list_size", "sigma_q1",
                  "sigma_median", "sigma_q3", "energy_balance", "altruism_cost_mean"],
        rows: [[0, 2000, 3, 1.5, 0.1, 0.2, 0.3, 10, null],
               [1, 4000, 2, 1.0, 0.12, 0.15, 0.25, -5, null],
               [2, 6000, 3, 2.0, 0.11, 0.13, 0.2, 3, null]],
      },
      palette: PALETTE,
    },
    x, y, heading,
    state: Uint8Array.from([0, 0, 0, 0, 0, /**/ 0, 0, 0, 0, 0, /**/ 0, 0, 0, 1, 0]),
    genome: Int32Array.from([0, 0, 3, 3, 6, /**/ 1, 1, 4, 4, 7, /**/ 2, 2, 5, -1, 8]),
    energy: Uint8Array.from([255, 200, 150, 100, 50, 0, 10, 20, 30, 40, 128, 128, 128, 128, 128]),
    births: {
      id: [0, 1, 2, 10, 11, 12, 20, 21, 22],
      parent: [-1, -1, -1, 0, 0, 1, 3, 4, 4],
      time: [0, 0, 0, 2000, 2000, 2000, 4000, 4000, 4000],
      robot: [0, 1, 2, 0, 1, 2, 0, 1, 2],
      depth: [0, 0, 0, 1, 1, 1, 2, 2, 2],
      sigma: [0.1, 0.2, 0.3, 0.15, 0.12, 0.25, 0.2, 0.11, 0.13].map(Math.fround),
      cause: [0, 0, 0, 1, 1, 1, 1, 1, 1],
      branch: [-1, -1, -1, 0, 1, -1, 0, 1, 1],
      weights: Array.from({ length: 18 }, (_, k) => k * 10 - 80),
    },
    food: { item: [0, 1], from: [1000, 2500], to: [3000, 99999] },
  };
}
