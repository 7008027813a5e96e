// Radio links of the moment: pairs of active robots whose centres are within the radio radius.
//
// A uniform grid of cells at least one radius wide, so every partner of a robot lies in its
// cell or the 8 around it; each pair is tested once by looking only at the cell itself (later
// robots in it) and 4 of its neighbours (right-up, right, right-down, down). Buffers are kept
// between calls: finding the links of a frame allocates nothing once they are big enough.

const MAX_GRID_CELLS = 1 << 20;

export class LinkFinder {
  constructor(width, height, radius) {
    this.radius = radius;
    let cell = Math.max(radius, 1e-9);
    while (Math.ceil(width / cell) * Math.ceil(height / cell) > MAX_GRID_CELLS) cell *= 2;
    this.cell = cell;
    this.columns = Math.max(1, Math.ceil(width / cell));
    this.rows = Math.max(1, Math.ceil(height / cell));
    this.cellStart = new Int32Array(this.columns * this.rows + 1);
    this.cellOf = new Int32Array(0);
    this.members = new Int32Array(0);
    this.pairs = new Int32Array(1024);
  }

  cellIndex(px, py) {
    const cx = Math.min(this.columns - 1, Math.max(0, Math.floor(px / this.cell)));
    const cy = Math.min(this.rows - 1, Math.max(0, Math.floor(py / this.cell)));
    return cy * this.columns + cx;
  }

  // Robots r with active[r] != 0 at (px[r], py[r]); returns {pairs, count}: pairs[2k], pairs[2k+1]
  // are the k-th link's robots.
  find(px, py, active, n) {
    if (this.cellOf.length < n) {
      this.cellOf = new Int32Array(n);
      this.members = new Int32Array(n);
    }
    const { cellStart, cellOf, members, columns, rows } = this;
    cellStart.fill(0);
    for (let r = 0; r < n; r++) {
      const c = active[r] ? this.cellIndex(px[r], py[r]) : -1;
      cellOf[r] = c;
      if (c >= 0) cellStart[c + 1]++;
    }
    for (let c = 0; c < columns * rows; c++) cellStart[c + 1] += cellStart[c];
    const fill = cellStart.slice(0, columns * rows);
    for (let r = 0; r < n; r++) if (cellOf[r] >= 0) members[fill[cellOf[r]]++] = r;

    const r2 = this.radius * this.radius;
    let count = 0;
    const link = (a, b) => {
      if (2 * count + 2 > this.pairs.length) {
        const grown = new Int32Array(this.pairs.length * 2);
        grown.set(this.pairs);
        this.pairs = grown;
      }
      this.pairs[2 * count] = a;
      this.pairs[2 * count + 1] = b;
      count++;
    };
    const neighbours = [[1, -1], [1, 0], [1, 1], [0, 1]];
    for (let cy = 0; cy < rows; cy++) {
      for (let cx = 0; cx < columns; cx++) {
        const c = cy * columns + cx;
        const start = cellStart[c], end = cellStart[c + 1];
        for (let a = start; a < end; a++) {
          const i = members[a], xi = px[i], yi = py[i];
          for (let b = a + 1; b < end; b++) {
            const j = members[b], dx = px[j] - xi, dy = py[j] - yi;
            if (dx * dx + dy * dy <= r2) link(i, j);
          }
          for (const [ox, oy] of neighbours) {
            const nx = cx + ox, ny = cy + oy;
            if (nx >= columns || ny < 0 || ny >= rows) continue;
            const d = ny * columns + nx;
            for (let b = cellStart[d], e = cellStart[d + 1]; b < e; b++) {
              const j = members[b], dx = px[j] - xi, dy = py[j] - yi;
              if (dx * dx + dy * dy <= r2) link(i, j);
            }
          }
        }
      }
    }
    return { pairs: this.pairs, count };
  }
}
