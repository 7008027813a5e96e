// The final population's tree (meta.genealogy.newick) as a rectangular cladogram: the root at
// the left, depth in generations to the right, one row per leaf. Edges take the colour of their
// branch (the lineage colouring's); a selected lineage's branch is drawn bold, the rest faded.

import { sizeCanvas } from "./charts.js";
import { branchColour } from "./colours.js";
import { branchMarks, layoutTree, parseNewick, treeNodeOfLineage } from "./genealogy.js";

export class TreeView {
  constructor(canvas, run, cssWidth, cssHeight) {
    this.canvas = canvas;
    this.run = run;
    const text = run.meta.genealogy ? run.meta.genealogy.newick : "";
    const rowOfId = new Map();
    for (let row = 0; row < run.births.count; row++) rowOfId.set(String(run.births.id[row]), row);
    const depthOf = (label) => {
      const row = rowOfId.get(label);
      return row === undefined ? undefined : run.births.depth[row];
    };
    this.layout = layoutTree(parseNewick(text || ""), depthOf);
    // Each node's colour: the branch of its genome.
    this.colour = this.layout.label.map((label) => {
      const row = rowOfId.get(label);
      return branchColour(run.meta.palette, row === undefined ? -1 : run.births.branch[row]);
    });
    this.ratio = sizeCanvas(canvas, cssWidth, cssHeight);
    this.w = cssWidth;
    this.h = cssHeight;
    this.highlighted = null;
    this.draw(-1);
  }

  // Highlights the branch of a lineage (genome ids, the genome first); [] for none.
  highlight(lineageIds) {
    const node = treeNodeOfLineage(this.layout, lineageIds);
    if (node === this.highlighted) return node;
    this.highlighted = node;
    this.draw(node);
    return node;
  }

  draw(node) {
    const ctx = this.canvas.getContext("2d");
    const { label, x, y, parent, leaves, minX, maxX, count } = this.layout;
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, this.w, this.h);
    ctx.font = "11px system-ui, sans-serif";
    if (!count) {
      ctx.fillStyle = "#666";
      ctx.fillText("Nobody is alive at the end: no tree.", 8, 20);
      return;
    }
    const pad = 10, bottom = 16;
    const sx = (this.w - 2 * pad) / Math.max(maxX - minX, 1);
    const sy = (this.h - pad - bottom) / Math.max(leaves - 1, 1);
    const X = (k) => pad + (x[k] - minX) * sx, Y = (k) => pad + y[k] * sy;
    ctx.fillStyle = "#666";
    ctx.textAlign = "left";
    ctx.fillText(`generation depth ${minX}`, pad, this.h - 4);
    ctx.textAlign = "right";
    ctx.fillText(`${maxX}`, this.w - pad, this.h - 4);
    const marks = branchMarks(this.layout, node);
    const selected = node >= 0;
    // Edges: a vertical drop at the parent's depth, then across to the child.
    for (const pass of selected ? [0, 1] : [0]) {
      for (let k = 0; k < count; k++) {
        const p = parent[k];
        if (p < 0 || (pass === 1) !== Boolean(marks[k])) continue;
        ctx.beginPath();
        ctx.moveTo(X(p), Y(p));
        ctx.lineTo(X(p), Y(k));
        ctx.lineTo(X(k), Y(k));
        ctx.strokeStyle = pass === 1 ? "#111" : this.colour[k];
        ctx.globalAlpha = selected && pass === 0 ? 0.35 : 1;
        ctx.lineWidth = pass === 1 ? 2.5 : 1.2;
        ctx.stroke();
      }
    }
    ctx.globalAlpha = 1;
    if (selected) {
      ctx.fillStyle = "#d6336c";
      ctx.beginPath();
      ctx.arc(X(node), Y(node), 4, 0, 2 * Math.PI);
      ctx.fill();
      ctx.fillStyle = "#111";
      ctx.textAlign = X(node) > this.w / 2 ? "right" : "left";
      ctx.fillText(`genome ${label[node]}`, X(node) + (X(node) > this.w / 2 ? -7 : 7), Y(node) - 6);
    }
  }
}
