// The genealogy fields of the page format computed from a births table, as
// docs/viewer_format.md defines them: branches of the final population's tree and its Newick
// text (the form `medea genealogy --newick` writes). For the synthetic fixture (node only).

// parent: parent row per row (-1 root), rows in birth order (parents first); extant: rows.
export function childLists(parent) {
  const children = parent.map(() => []);
  parent.forEach((p, r) => { if (p >= 0) children[p].push(r); });
  return children;
}

// Rows with an extant descendant (or extant themselves).
export function extantMask(parent, extant) {
  const mask = new Uint8Array(parent.length);
  for (const row of extant) {
    for (let r = row; r >= 0 && !mask[r]; r = parent[r]) mask[r] = 1;
  }
  return mask;
}

// Branch per row and the branches' top rows (in birth-row order).
export function branchesOf(parent, extant) {
  const mask = extantMask(parent, extant);
  const children = childLists(parent);
  const tops = [];
  parent.forEach((p, root) => {
    if (p >= 0 || !mask[root]) return;
    // Down from the root while only one child subtree holds extant genomes.
    let mrca = root;
    for (;;) {
      const kept = children[mrca].filter((c) => mask[c]);
      if (kept.length !== 1) break;
      mrca = kept[0];
    }
    for (const c of children[mrca]) if (mask[c]) tops.push(c);
  });
  tops.sort((a, b) => a - b);
  const branch = new Int32Array(parent.length).fill(-1);
  tops.forEach((top, b) => { branch[top] = b; });
  for (let r = 0; r < parent.length; r++) {  // parents come before children
    if (branch[r] < 0 && parent[r] >= 0 && branch[parent[r]] >= 0) branch[r] = branch[parent[r]];
  }
  return { branch, tops };
}

// Newick of the extant tree: nodes are extant genomes and ancestors where lineages split, every
// node labelled with its genome id, branch lengths in generations (depth differences).
export function extantNewick(parent, ids, depth, extant) {
  const mask = extantMask(parent, extant);
  const alive = new Set(extant);
  const keptChildren = new Int32Array(parent.length);
  parent.forEach((p, r) => { if (mask[r] && p >= 0) keptChildren[p]++; });
  const isNode = (r) => alive.has(r) || keptChildren[r] >= 2;
  const nodeAbove = new Int32Array(parent.length).fill(-1);
  const children = parent.map(() => []);
  const roots = [];
  for (let r = 0; r < parent.length; r++) {
    if (!mask[r]) continue;
    const attach = parent[r] >= 0 ? nodeAbove[parent[r]] : -1;
    if (isNode(r)) {
      nodeAbove[r] = r;
      if (attach >= 0) children[attach].push(r); else roots.push(r);
    } else {
      nodeAbove[r] = attach;
    }
  }
  const write = (r, above) => {
    const kids = children[r].map((c) => write(c, r));
    const inner = kids.length ? `(${kids.join(",")})` : "";
    return `${inner}${ids[r]}${above >= 0 ? `:${depth[r] - depth[above]}` : ""}`;
  };
  return roots.map((r) => `${write(r, -1)};\n`).join("");
}
