// Genealogy: a genome's lineage from the births table, the Newick text of the final
// population's tree (as `medea genealogy --newick` writes it), and that tree's layout.

// Birth rows from `row` back to its root: [row, parent, ..., root]. A parent index of -1 (a
// root, or a parent outside the table) ends the walk; so does a cycle (a corrupt table).
export function lineageRows(parent, row) {
  const rows = [];
  for (let r = row; r >= 0 && rows.length <= parent.length; r = parent[r]) rows.push(r);
  return rows;
}

// One Newick tree or a forest (trees each ended by ';'). Nodes are {label, length, children}:
// label a string ("" when absent), length a number or null. Returns the list of roots.
export function parseNewick(text) {
  const roots = [];
  let i = 0;
  const fail = (what) => { throw new Error(`newick: ${what} at offset ${i}`); };
  const skipSpace = () => { while (i < text.length && /\s/.test(text[i])) i++; };
  const readToken = () => {
    const start = i;
    while (i < text.length && !"(),:;".includes(text[i]) && !/\s/.test(text[i])) i++;
    return text.slice(start, i);
  };
  // The label and branch length after a node's children (or of a leaf).
  const readTail = (node) => {
    skipSpace();
    node.label = readToken();
    skipSpace();
    if (text[i] === ":") {
      i++;
      skipSpace();
      const token = readToken();
      const length = Number(token);
      if (token === "" || !Number.isFinite(length)) fail(`bad branch length "${token}"`);
      node.length = length;
      skipSpace();
    }
  };
  skipSpace();
  while (i < text.length) {
    const stack = [];
    let node = null;
    for (;;) {
      skipSpace();
      if (text[i] === "(") {
        i++;
        const opened = { label: "", length: null, children: [] };
        if (stack.length) stack[stack.length - 1].children.push(opened);
        stack.push(opened);
        continue;
      }
      // A leaf, or the tail of the node whose ')' comes next.
      if (text[i] === ")") {
        if (!stack.length) fail("unbalanced ')'");
        i++;
        node = stack.pop();
        readTail(node);
      } else {
        node = { label: "", length: null, children: [] };
        readTail(node);
        if (stack.length) stack[stack.length - 1].children.push(node);
      }
      if (!stack.length) break;
      if (text[i] === ",") { i++; continue; }
      if (text[i] !== ")") fail(`expected ',' or ')' but found ${JSON.stringify(text[i] ?? "end")}`);
    }
    if (text[i] !== ";") fail("expected ';'");
    i++;
    roots.push(node);
    skipSpace();
  }
  return roots;
}

// A rectangular layout: x is depthOf(label) when it knows the node (the births table's
// generation depth, which lines the trees of a forest up by generation), else the distance from
// the tree's root along branch lengths (a missing length counts 1 below a root); y is the leaf
// order, an inner node halfway between its first and last child. Trees of a forest sit one
// below the other. Returns flat arrays over nodes in depth-first order: label, x, y, parent (-1
// for a root), and the extents.
export function layoutTree(roots, depthOf = () => undefined) {
  const label = [], x = [], y = [], parent = [];
  let leaves = 0, maxX = 0, minX = Infinity;
  const place = (node, up, lengthX) => {
    const known = depthOf(node.label);
    const atX = known === undefined ? lengthX : known;
    const id = label.length;
    label.push(node.label); x.push(atX); y.push(0); parent.push(up);
    maxX = Math.max(maxX, atX);
    minX = Math.min(minX, atX);
    if (!node.children.length) {
      y[id] = leaves++;
    } else {
      const kids = node.children.map((child) => place(child, id, atX + (child.length ?? 1)));
      y[id] = (y[kids[0]] + y[kids[kids.length - 1]]) / 2;
    }
    return id;
  };
  // Iterative depth would be safer for very deep trees, but elided unary ancestors keep the
  // tree's depth at most the number of branchings, well within the call stack.
  for (const root of roots) place(root, -1, 0);
  return { label, x, y, parent, leaves, minX: label.length ? minX : 0, maxX, count: label.length };
}

// The node to highlight for a lineage (genome ids, the genome first): the first id of the
// lineage that is a node of the tree, or -1.
export function treeNodeOfLineage(layout, lineageIds) {
  if (!layout.index) layout.index = new Map(layout.label.map((l, k) => [l, k]));
  const index = layout.index;
  for (const id of lineageIds) {
    const k = index.get(String(id));
    if (k !== undefined) return k;
  }
  return -1;
}

// Marks of the highlighted branch: the node, its path up to the root and its whole subtree.
export function branchMarks(layout, node) {
  const marks = new Uint8Array(layout.count);
  if (node < 0) return marks;
  for (let k = node; k >= 0; k = layout.parent[k]) marks[k] = 1;
  // Nodes are in depth-first order, so the subtree is the run after `node` whose parents are
  // already marked.
  for (let k = node + 1; k < layout.count && marks[layout.parent[k]] && layout.parent[k] >= node; k++) {
    marks[k] = 1;
  }
  return marks;
}
