import { test } from "node:test";
import assert from "node:assert/strict";
import { branchesOf, extantNewick } from "../tools/fixture_genealogy.mjs";
import { smallRun } from "./small_run.js";

// The fixture's genealogy follows docs/viewer_format.md: checked on the hand-worked small run.
test("the fixture computes the format's branches and newick", () => {
  const { births, meta } = smallRun();
  const { branch, tops } = branchesOf(births.parent, meta.genealogy.extant);
  assert.deepEqual(Array.from(branch), births.branch);
  assert.deepEqual(tops, meta.genealogy.branches);
  assert.equal(extantNewick(births.parent, births.id, births.depth, meta.genealogy.extant),
               meta.genealogy.newick);
});

test("a root whose single lineage goes down to a split is branched at the split", () => {
  // 0 -> 1 -> {2, 3}; 2 -> 4; extant: 3, 4. The MRCA is 1; branches: 2 (with 4) and 3.
  const parent = [-1, 0, 1, 1, 2];
  const { branch, tops } = branchesOf(parent, [3, 4]);
  assert.deepEqual(tops, [2, 3]);
  assert.deepEqual(Array.from(branch), [-1, -1, 0, 1, 0]);
  assert.equal(extantNewick(parent, [0, 1, 2, 3, 4], [0, 1, 2, 2, 3], [3, 4]), "(3:1,4:2)1;\n");
});
