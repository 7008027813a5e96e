import { test } from "node:test";
import assert from "node:assert/strict";
import { branchColour, clusterGeneration, clusterOf, darker, energyFraction, legendOf,
         makeColouring, parseHex, rampColour, RAMP_LEVELS, regionOf,
         sigmaFraction } from "../colours.js";
import { PALETTE, smallRun } from "./small_run.js";

test("the ramp interpolates linearly in RGB between its stops", () => {
  assert.equal(rampColour(["#000000", "#ffffff"], 0.5), "#808080");
  assert.equal(rampColour(PALETTE.ramp, 0), "#440154");
  assert.equal(rampColour(PALETTE.ramp, 0.5), "#21918c");   // the middle stop exactly
  assert.equal(rampColour(PALETTE.ramp, 1), "#fde725");
  // Halfway between stops 0 and 1: (0x44+0x3b)/2, (0x01+0x52)/2, (0x54+0x8b)/2, rounded.
  assert.equal(rampColour(PALETTE.ramp, 0.125), "#402a70");
  assert.equal(rampColour(PALETTE.ramp, -3), "#440154");     // clamped
  assert.equal(rampColour(PALETTE.ramp, 7), "#fde725");
});

test("sigma sits on the ramp logarithmically, energy linearly", () => {
  assert.equal(sigmaFraction(0.01, 0.01, 0.5), 0);
  assert.equal(sigmaFraction(0.5, 0.01, 0.5), 1);
  assert.ok(Math.abs(sigmaFraction(Math.sqrt(0.01 * 0.5), 0.01, 0.5) - 0.5) < 1e-12);
  assert.equal(sigmaFraction(0.001, 0.01, 0.5), 0);
  assert.equal(sigmaFraction(2, 0.01, 0.5), 1);
  assert.equal(energyFraction(0), 0);
  assert.equal(energyFraction(51), 0.2);
  assert.equal(energyFraction(255), 1);
});

test("branch b takes branches[b % length]; no branch its own colour", () => {
  assert.equal(branchColour(PALETTE, 0), "#1f77b4");
  assert.equal(branchColour(PALETTE, 1), "#ff7f0e");
  assert.equal(branchColour(PALETTE, 10), "#1f77b4");
  assert.equal(branchColour(PALETTE, 13), "#d62728");
  assert.equal(branchColour(PALETTE, -1), "#b9bec7");
  assert.deepEqual(parseHex(darker("#804020", 0.5)), [64, 32, 16]);
});

// The colour each robot gets at a frame under a colouring.
function coloursAt(run, mode, frame) {
  const colouring = makeColouring(mode, run);
  const buckets = new Uint8Array(run.robots);
  colouring.assign(frame, buckets);
  return Array.from(buckets, (b) => colouring.colours[b]);
}

test("robots are coloured by their genome's branch of the final tree", () => {
  const run = { ...smallRun(), robots: 3, frames: 5 };
  // Frame 4: rows 6 (branch 0), 7 and 8 (branch 1). Frame 3: robot 2 has no genome.
  assert.deepEqual(coloursAt(run, "lineage", 4), ["#1f77b4", "#ff7f0e", "#ff7f0e"]);
  assert.deepEqual(coloursAt(run, "lineage", 3), ["#1f77b4", "#ff7f0e", "#b9bec7"]);
  // Frame 0: the roots, which belong to no branch.
  assert.deepEqual(coloursAt(run, "lineage", 0), Array(3).fill("#b9bec7"));
});

test("state, sigma and energy colourings follow the data", () => {
  const run = { ...smallRun(), robots: 3, frames: 5 };
  assert.deepEqual(coloursAt(run, "state", 3), ["#2e9e4f", "#2e9e4f", "#e0a526"]);
  // Sigma of rows 0, 1, 2 (0.1, 0.2, 0.3) quantised to the ramp's levels.
  const level = (s) => Math.round(sigmaFraction(s, 0.01, 0.5) * (RAMP_LEVELS - 1)) / (RAMP_LEVELS - 1);
  assert.deepEqual(coloursAt(run, "sigma", 0),
                   [0.1, 0.2, 0.3].map((s) => rampColour(PALETTE.ramp, level(Math.fround(s)))));
  // Energy codes at frame 0: 255, 0, 128.
  assert.deepEqual(coloursAt(run, "energy", 0),
                   ["#fde725", "#440154", rampColour(PALETTE.ramp, 24 / 47)]);
  // Without energy data, the energy mode falls back to states.
  assert.deepEqual(coloursAt({ ...run, energy: null }, "energy", 3), coloursAt(run, "state", 3));
});

test("legends name the states and the branches with their top genomes", () => {
  const run = smallRun();
  assert.deepEqual(legendOf("state", run).map((e) => e.label),
                   ["active", "listening", "deaf", "exhausted"]);
  assert.deepEqual(legendOf("lineage", run).map((e) => [e.label, e.colour]),
                   [["branch 0 (genome 10)", "#1f77b4"], ["branch 1 (genome 11)", "#ff7f0e"],
                    ["no branch / no genome", "#b9bec7"]]);
  // 23 branches over 10 colours: a swatch per colour, naming the branches that share it.
  const many = { ...run, meta: { ...run.meta, genealogy: { branches: Array.from({ length: 23 }, (_, b) => b % 9) } } };
  const labels = legendOf("lineage", many).map((e) => e.label);
  assert.equal(labels.length, 11);
  assert.equal(labels[0], "branches 0, 10, 20");
  assert.equal(labels[3], "branches 3, 13");
});

test("the region colouring: toward, between or away from the sun of the frame", () => {
  const run = { ...smallRun(), robots: 3, frames: 5 };
  const [none, toward, between, away] = [PALETTE.no_branch, rampColour(PALETTE.ramp, 1),
                                         rampColour(PALETTE.ramp, 0.5), rampColour(PALETTE.ramp, 0)];
  // Frame 0, the east sun at (90, 25), reach 93.4: robots at x = 10, 30, 50 are 80, 60 and 40
  // from it: away, between, between.
  assert.deepEqual(coloursAt(run, "region", 0), [away, between, between]);
  // Frame 3, the west sun at (10, 25): robot 0 is 4 from it, robot 1 24 (just past 0.25 x 93.4),
  // robot 2 is listening.
  assert.deepEqual(coloursAt(run, "region", 3), [toward, between, none]);
  assert.equal(regionOf(50, 25, NaN, NaN, 100, 50), 0);  // no sun
  assert.deepEqual(legendOf("region", run).map((e) => e.colour), [toward, between, away, none]);
});

// Clusters as `medea view` ships them (generation-major: g x robots + r), for the small run's
// 3 generations: generation 0 clusters rows 0 and 2 (row 4 is not what robot 1 carries then),
// generation 1 rows 3, 4 and 5, generation 2 nothing (fewer than 2 genomes, say).
function withClusters(run) {
  const clusters = {
    generations: 3, sizes: [[1, 1], [1, 2], []],
    cluster: Uint8Array.from([1, 1, 2, /**/ 1, 2, 2, /**/ 0, 0, 0]),
    genome: Int32Array.from([0, 4, 2, /**/ 3, 4, 5, /**/ -1, -1, -1]),
  };
  return { ...run, robots: 3, frames: 5, clusters,
           meta: { ...run.meta, clusters: { generations: 3, sizes: clusters.sizes } } };
}

test("the cluster colouring looks up each robot's genome cluster of the frame's generation", () => {
  const run = withClusters(smallRun());
  const [none, first, second] = [PALETTE.no_branch, PALETTE.branches[0], PALETTE.branches[1]];
  // Frame 0 (generation 0): robot 1 carries row 1, not the row 4 clustered: not clustered.
  assert.deepEqual(coloursAt(run, "cluster", 0), [first, none, second]);
  assert.deepEqual([0, 1, 2].map((r) => clusterOf(run, 0, r)), [1, 0, 2]);
  // Frames 2 and 3 (generation 1); at frame 3 robot 2 has no genome.
  assert.deepEqual(coloursAt(run, "cluster", 2), [first, second, second]);
  assert.deepEqual(coloursAt(run, "cluster", 3), [first, second, none]);
  assert.equal(clusterGeneration(run, 3), 1);
  // Frame 4 (generation 2): nothing clustered.
  assert.deepEqual(coloursAt(run, "cluster", 4), [none, none, none]);
  // Without clusters in the data, the mode falls back to states.
  assert.deepEqual(coloursAt(smallRun(), "cluster", 3), coloursAt(smallRun(), "state", 3));
});

test("the cluster legend names the frame's generation's clusters with their sizes", () => {
  const run = withClusters(smallRun());
  assert.deepEqual(legendOf("cluster", run, 2).map((e) => [e.label, e.colour]),
                   [["generation 1: cluster 1 (1 genome)", PALETTE.branches[0]],
                    ["cluster 2 (2 genomes)", PALETTE.branches[1]],
                    ["not clustered / no genome", PALETTE.no_branch]]);
  assert.equal(legendOf("cluster", run, 0)[0].label, "generation 0: cluster 1 (1 genome)");
  const colouring = makeColouring("cluster", run);
  assert.deepEqual([0, 1, 2, 3, 4].map(colouring.legendKey), [0, 0, 1, 1, 2]);
});
