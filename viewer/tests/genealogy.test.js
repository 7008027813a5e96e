import { test } from "node:test";
import assert from "node:assert/strict";
import { branchMarks, layoutTree, lineageRows, parseNewick, treeNodeOfLineage } from "../genealogy.js";
import { smallRun } from "./small_run.js";

const { births, meta } = smallRun();

test("a lineage walks the births table back to its root", () => {
  assert.deepEqual(lineageRows(births.parent, 7), [7, 4, 0]);
  assert.deepEqual(lineageRows(births.parent, 5), [5, 1]);
  assert.deepEqual(lineageRows(births.parent, 2), [2]);
  // A corrupt table with a cycle still ends.
  assert.ok(lineageRows([1, 0], 0).length <= 3);
});

test("newick: labels, branch lengths and nesting", () => {
  const [root, ...rest] = parseNewick(meta.genealogy.newick);
  assert.equal(rest.length, 0);
  assert.equal(root.label, "0");
  assert.equal(root.length, null);
  assert.deepEqual(root.children.map((c) => [c.label, c.length]), [["11", 1], ["20", 2]]);
  assert.deepEqual(root.children[0].children.map((c) => [c.label, c.length, c.children.length]),
                   [["21", 1, 0], ["22", 1, 0]]);
});

test("newick: a forest, whitespace, and errors", () => {
  const roots = parseNewick(" ( 1:2 , 2:3.5 )3 ;\n4;\n");
  assert.deepEqual(roots.map((r) => r.label), ["3", "4"]);
  assert.deepEqual(roots[0].children.map((c) => c.length), [2, 3.5]);
  assert.deepEqual(parseNewick(""), []);
  assert.throws(() => parseNewick("(1,2"), /newick: expected ',' or '\)'/);
  assert.throws(() => parseNewick("(1,2)3"), /expected ';'/);
  assert.throws(() => parseNewick("(1:x)3;"), /bad branch length "x"/);
});

test("the tree layout puts leaves in order and depths by branch length", () => {
  const layout = layoutTree(parseNewick(meta.genealogy.newick));
  const at = (label) => {
    const k = layout.label.indexOf(label);
    return [layout.x[k], layout.y[k]];
  };
  assert.equal(layout.count, 5);
  assert.equal(layout.leaves, 3);
  assert.equal(layout.maxX, 2);
  assert.deepEqual(at("21"), [2, 0]);
  assert.deepEqual(at("22"), [2, 1]);
  assert.deepEqual(at("20"), [2, 2]);
  assert.deepEqual(at("11"), [1, 0.5]);
  assert.deepEqual(at("0"), [0, 1.25]);
  assert.equal(layout.parent[layout.label.indexOf("22")], layout.label.indexOf("11"));
});

test("the layout lines nodes up by generation depth when it knows them", () => {
  // Genome 11 elided nothing, but say the tree starts at depth 5 (its root's ancestors elided).
  const depth = new Map([["0", 5], ["11", 6], ["21", 7], ["22", 7], ["20", 7]]);
  const layout = layoutTree(parseNewick(meta.genealogy.newick), (label) => depth.get(label));
  assert.deepEqual(layout.x, [5, 6, 7, 7, 7]);
  assert.equal(layout.minX, 5);
  assert.equal(layout.maxX, 7);
});

test("a lineage highlights its branch: the path to the root and the subtree below", () => {
  const layout = layoutTree(parseNewick(meta.genealogy.newick));
  const marked = (ids) => {
    const marks = branchMarks(layout, treeNodeOfLineage(layout, ids));
    return layout.label.filter((_, k) => marks[k]).sort();
  };
  assert.deepEqual(marked([22, 11, 0]), ["0", "11", "22"]);
  assert.deepEqual(marked([11, 0]), ["0", "11", "21", "22"]);
  assert.deepEqual(marked([10, 0]), ["0", "11", "20", "21", "22"]);  // 10 was elided: its root
  assert.deepEqual(marked([12, 1]), []);                            // not in the tree
});
