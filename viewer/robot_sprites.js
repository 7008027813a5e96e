// Robots as pixels: each (colour, heading) pair is a small pre-drawn sprite (an antialiased disc
// of the colour, a 1 canvas-pixel darker outline and a heading tick, drawn once by the canvas
// API), and a frame's robots are copied into one ImageData by a tight loop, then put on the
// canvas at once. With a CPU canvas (headless Chromium without a GPU) thousands of path arcs
// and strokes cost far more than copying their pixels.

import { darker } from "./colours.js";

export const HEADING_SPRITES = 32;

export class SpriteAtlas {
  // colours: one per bucket; radiusPx: the disc's radius in canvas pixels.
  constructor(colours, radiusPx) {
    this.radiusPx = radiusPx;
    this.size = Math.ceil(2 * radiusPx + 3);
    this.count = colours.length * HEADING_SPRITES;
    const size = this.size;
    const canvas = document.createElement("canvas");
    canvas.width = size * HEADING_SPRITES;
    canvas.height = size * colours.length;
    const ctx = canvas.getContext("2d");
    ctx.lineWidth = 1;
    colours.forEach((colour, b) => {
      const outline = darker(colour);
      for (let d = 0; d < HEADING_SPRITES; d++) {
        const cx = d * size + size / 2, cy = b * size + size / 2;
        const h = (d / HEADING_SPRITES) * 2 * Math.PI;
        ctx.beginPath();
        ctx.arc(cx, cy, radiusPx, 0, 2 * Math.PI);
        ctx.fillStyle = colour;
        ctx.fill();
        ctx.moveTo(cx, cy);
        ctx.lineTo(cx + radiusPx * Math.cos(h), cy + radiusPx * Math.sin(h));
        ctx.strokeStyle = outline;
        ctx.stroke();
      }
    });
    this.pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    this.stride = canvas.width;
    this.compile();
  }

  // Per sprite, its covered pixels as (offset in sprite, r, g, b, alpha) runs, so blitting
  // skips the transparent corners.
  compile() {
    const { size, stride, pixels } = this;
    const starts = new Int32Array(this.count + 1);
    const cells = [];
    for (let s = 0; s < this.count; s++) {
      const ox = (s % HEADING_SPRITES) * size, oy = Math.floor(s / HEADING_SPRITES) * size;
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

  static spriteOf(bucket, heading) {
    let d = Math.round((heading / (2 * Math.PI)) * HEADING_SPRITES) % HEADING_SPRITES;
    if (d < 0) d += HEADING_SPRITES;
    return bucket * HEADING_SPRITES + d;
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
