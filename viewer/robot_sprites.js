// Things drawn every frame as pixels: each robot (colour, heading) pair, food item state and the
// sun is a small sprite drawn once by the canvas API (antialiased), and a frame copies them into
// one ImageData with a tight loop, then puts it on the canvas at once. With a CPU canvas
// (headless Chromium without a GPU) thousands of path arcs and strokes, or reading the canvas
// back, cost far more than copying their pixels.

import { darker } from "./colours.js";

export const HEADING_SPRITES = 32;

export class SpriteAtlas {
  // kinds x directions sprites, each a square of side ceil(2 * reachPx + 3) canvas pixels,
  // painted by paint(ctx, cx, cy, kind, angle) around its centre.
  constructor(kinds, directions, reachPx, paint) {
    this.directions = directions;
    this.size = Math.ceil(2 * reachPx + 3);
    this.count = kinds * directions;
    const size = this.size;
    const canvas = document.createElement("canvas");
    canvas.width = size * directions;
    canvas.height = size * kinds;
    const ctx = canvas.getContext("2d", { willReadFrequently: true });
    for (let kind = 0; kind < kinds; kind++) {
      for (let d = 0; d < directions; d++) {
        paint(ctx, d * size + size / 2, kind * size + size / 2, kind, (d / directions) * 2 * Math.PI);
      }
    }
    this.pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    this.stride = canvas.width;
    this.compile();
  }

  // Robots: a disc of each colour, its outline 1 canvas pixel wide in a darker shade, and a
  // heading tick, for HEADING_SPRITES headings.
  static robots(colours, radiusPx) {
    const outlines = colours.map((c) => darker(c));
    return new SpriteAtlas(colours.length, HEADING_SPRITES, radiusPx, (ctx, cx, cy, kind, h) => {
      ctx.beginPath();
      ctx.arc(cx, cy, radiusPx, 0, 2 * Math.PI);
      ctx.fillStyle = colours[kind];
      ctx.fill();
      ctx.moveTo(cx, cy);
      ctx.lineTo(cx + radiusPx * Math.cos(h), cy + radiusPx * Math.sin(h));
      ctx.lineWidth = 1;
      ctx.strokeStyle = outlines[kind];
      ctx.stroke();
    });
  }

  // Plain discs, one per colour (food present or regrowing).
  static discs(colours, radiusPx) {
    return new SpriteAtlas(colours.length, 1, radiusPx, (ctx, cx, cy, kind) => {
      ctx.beginPath();
      ctx.arc(cx, cy, radiusPx, 0, 2 * Math.PI);
      ctx.fillStyle = colours[kind];
      ctx.fill();
    });
  }

  // The sun: a solid disc of its colour (what a screenshot test looks for) in a faint halo.
  static sun(colour, radiusPx) {
    const halo = 2.2 * radiusPx;
    return new SpriteAtlas(1, 1, halo, (ctx, cx, cy) => {
      ctx.fillStyle = colour;
      ctx.globalAlpha = 0.18;
      ctx.beginPath();
      ctx.arc(cx, cy, halo, 0, 2 * Math.PI);
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.beginPath();
      ctx.arc(cx, cy, radiusPx, 0, 2 * Math.PI);
      ctx.fill();
    });
  }

  // Per sprite, its covered pixels as (offset in sprite, r, g, b, alpha) runs, so blitting
  // skips the transparent corners.
  compile() {
    const { size, stride, pixels } = this;
    const starts = new Int32Array(this.count + 1);
    const cells = [];
    for (let s = 0; s < this.count; s++) {
      const ox = (s % this.directions) * size, oy = Math.floor(s / this.directions) * size;
      starts[s] = cells.length / 5;
      for (let y = 0; y < size; y++) {
        for (let x = 0; x < size; x++) {
          const p = 4 * ((oy + y) * stride + ox + x);
          if (pixels[p + 3] === 0) continue;
          cells.push(y * 65536 + x, pixels[p], pixels[p + 1], pixels[p + 2], pixels[p + 3]);
        }
      }
    }
    starts[this.count] = cells.length / 5;
    this.starts = starts;
    this.cells = Int32Array.from(cells);
  }

  // The sprite of a kind at a heading (the nearest of the atlas's directions).
  spriteOf(kind, heading) {
    const n = this.directions;
    let d = Math.round((heading / (2 * Math.PI)) * n) % n;
    if (d < 0) d += n;
    return kind * n + d;
  }

  // Copies sprite s centred at canvas pixel (cx, cy) into image (RGBA bytes, width x height),
  // blending by the sprite's alpha over the opaque background.
  blit(data, width, height, s, cx, cy) {
    const half = this.size / 2;
    const left = Math.round(cx - half), top = Math.round(cy - half);
    const cells = this.cells;
    for (let k = this.starts[s], end = this.starts[s + 1]; k < end; k++) {
      const at = cells[5 * k];
      const x = left + (at & 0xffff), y = top + (at >> 16);
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      const p = 4 * (y * width + x);
      const a = cells[5 * k + 4];
      if (a === 255) {
        data[p] = cells[5 * k + 1]; data[p + 1] = cells[5 * k + 2]; data[p + 2] = cells[5 * k + 3];
      } else {
        const b = 255 - a;
        data[p] = (cells[5 * k + 1] * a + data[p] * b) / 255;
        data[p + 1] = (cells[5 * k + 2] * a + data[p + 1] * b) / 255;
        data[p + 2] = (cells[5 * k + 3] * a + data[p + 2] * b) / 255;
      }
    }
  }
}
