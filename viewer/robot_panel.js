// The selected robot's panel: what it is doing at the cursor, the lineage of the genome it
// carries back to its root (genome id, generation depth, birth step, sigma of each ancestor),
// and that genome's weights by name.

import { weightsOfBirth } from "./decode.js";
import { lineageRows } from "./genealogy.js";

const BIRTH_CAUSES = ["initial", "selection", "restart", "injected"];

function element(tag, className, text) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

export class RobotPanel {
  constructor(nodes, run) {
    this.nodes = nodes;   // {info, lineage, weights}
    this.run = run;
    this.robot = -1;
    this.row = -2;        // birth row shown (-1: no genome)
    this.ids = [];
  }

  // The lineage shown, as genome ids: the robot's genome first, its root last.
  lineageIds() { return this.ids.slice(); }

  // Shows the lineage again (the genealogy has just been decoded).
  refresh() { this.row = -2; this.robot = -1; }

  show(robot, frame) {
    const { run } = this;
    if (robot < 0) {
      if (this.robot !== -1) this.clear();
      return;
    }
    const k = robot * run.frames + frame;
    const row = run.genome ? run.genome[k] : -3;
    const palette = run.meta.palette;
    let info = `robot ${robot} · ${palette.state_names[run.state[k]]}`;
    if (run.energy) info += ` · energy ${Math.round((run.energy[k] / 255) * run.meta.energy.max)}`;
    info += ` · at (${run.x[k].toFixed(0)}, ${run.y[k].toFixed(0)})`;
    if (this.nodes.info.textContent !== info) this.nodes.info.textContent = info;
    if (robot === this.robot && row === this.row) return;
    this.robot = robot;
    this.row = row;
    if (row === -3) {
      this.ids = [];
      this.nodes.lineage.replaceChildren(element("li", "lineage-none", "decoding the genealogy…"));
      return;
    }
    this.showLineage(row);
    this.showWeights(row);
  }

  clear() {
    this.robot = -1;
    this.row = -2;
    this.ids = [];
    this.nodes.info.textContent = "Click a robot in the arena to follow it.";
    this.nodes.lineage.replaceChildren();
    this.nodes.weights.replaceChildren();
  }

  showLineage(row) {
    const { births, meta } = this.run;
    const list = this.nodes.lineage;
    list.replaceChildren();
    if (row < 0) {
      this.ids = [];
      list.append(element("li", "lineage-none", "no genome: listening or deaf"));
      return;
    }
    const rows = lineageRows(births.parent, row);
    this.ids = rows.map((r) => births.id[r]);
    const unitsPerStep = meta.time.units_per_step;
    for (const r of rows) {
      const item = element("li", "lineage-row");
      item.append(element("span", "lineage-id", String(births.id[r])));
      const step = births.time[r] / unitsPerStep;
      item.append(element("span", "lineage-details",
                          `gen ${births.depth[r]} · step ${step} · σ ${births.sigma[r].toPrecision(3)}`));
      item.title = `born on robot ${births.robot[r]} by ${BIRTH_CAUSES[births.cause[r]] ?? "?"}`;
      list.append(item);
    }
    const root = rows[rows.length - 1];
    if (births.parent[root] < 0 && births.depth[root] > 0) {
      list.append(element("li", "lineage-none", "(its parent is not in this page's table)"));
    }
  }

  showWeights(row) {
    const box = this.nodes.weights;
    box.replaceChildren();
    if (row < 0) return;
    const weights = weightsOfBirth(this.run, row);
    const names = (this.run.meta.weights && this.run.meta.weights.names) || [];
    let maxAbs = 0;
    for (const w of weights) maxAbs = Math.max(maxAbs, Math.abs(w));
    const table = element("table", "weights-table");
    weights.forEach((w, k) => {
      const tr = element("tr");
      tr.append(element("td", "weight-name", names[k] ?? `w${k}`));
      tr.append(element("td", "weight-value", w.toFixed(3)));
      const barCell = element("td", "weight-bar-cell");
      const bar = element("span", w < 0 ? "weight-bar negative" : "weight-bar");
      bar.style.width = `${maxAbs > 0 ? (50 * Math.abs(w)) / maxAbs : 0}%`;
      barCell.append(bar);
      tr.append(barCell);
      table.append(tr);
    });
    box.append(element("h3", null, `weights of genome ${this.run.births.id[row]}`), table);
  }
}
