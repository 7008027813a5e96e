// The arena on a canvas: walls, obstacles, food, the sun of the moment, radio links, robots as
// oriented discs, and the selected robot's rays.
//
// Robots are drawn in one batch per frame, never a DOM node or a path per robot: walls and
// obstacles are drawn with the canvas API once per size and kept as pixels; each frame copies
// them, writes the food, the sun and every robot into the copy as sprites (robot_sprites.js)
// and puts it on the canvas; radio links, rays and the selection go on top, by the canvas API.

import { FOOD_AWAY, FOOD_PRESENT } from "./food.js";
import { SpriteAtlas } from "./robot_sprites.js";

// Canvas pixels around the arena, where the border walls are drawn.
const ARENA_MARGIN = 6;

export const MAX_LINKS_DRAWN = 20000;

// Of `count` links, every linkStride(count)-th is drawn.
export function linkStride(count) {
  return Math.max(1, Math.ceil(count / MAX_LINKS_DRAWN));
}

// The robot nearest (px, py) at `frame` among those within `reach` of it (arena units), or -1.
export function nearestRobot(run, frame, px, py, reach) {
  const { x, y, robots, frames } = run;
  let best = -1, bestD2 = reach * reach;
  for (let r = 0; r < robots; r++) {
    const dx = x[r * frames + frame] - px, dy = y[r * frames + frame] - py;
    const d2 = dx * dx + dy * dy;
    if (d2 <= bestD2) { best = r; bestD2 = d2; }
  }
  return best;
}

export class ArenaView {
  // fixedScale: canvas pixels per arena pixel, or null to fit the canvas's box.
  constructor(canvas, run, fixedScale) {
    this.canvas = canvas;
    // Written as pixels every frame: a CPU canvas suits that.
    this.ctx = canvas.getContext("2d", { alpha: false, willReadFrequently: true });
    this.run = run;
    this.meta = run.meta;
    this.fixedScale = fixedScale;
    this.scale = 1;          // canvas pixels per arena pixel
    this.pixelRatio = 1;     // canvas pixels per CSS pixel
    const n = run.robots;
    this.px = new Float32Array(n);
    this.py = new Float32Array(n);
    this.staticImage = null;    // walls and obstacles, as pixels
    this.frameImage = null;
    this.atlas = null;          // robot sprites of the colouring in use
    this.foodAtlas = null;
    this.sunAtlas = null;
  }

  // Sizes the canvas to fit a box of cssWidth x cssHeight (or to the fixed scale).
  layout(cssWidth, cssHeight) {
    const { width, height } = this.meta.arena;
    if (this.fixedScale) {
      this.pixelRatio = 1;
      this.scale = this.fixedScale;
    } else {
      this.pixelRatio = globalThis.devicePixelRatio || 1;
      const fit = Math.min((cssWidth * this.pixelRatio - 2 * ARENA_MARGIN) / width,
                           (cssHeight * this.pixelRatio - 2 * ARENA_MARGIN) / height);
      this.scale = Math.max(fit, 0.05);
    }
    const w = Math.round(width * this.scale + 2 * ARENA_MARGIN);
    const h = Math.round(height * this.scale + 2 * ARENA_MARGIN);
    this.canvas.width = w;
    this.canvas.height = h;
    this.canvas.style.width = `${w / this.pixelRatio}px`;
    this.canvas.style.height = `${h / this.pixelRatio}px`;
    this.staticImage = this.drawStatic(w, h);
    this.frameImage = new ImageData(w, h);
    this.atlas = null;
    const { palette, food, arena } = this.meta;
    if (food) this.foodAtlas = SpriteAtlas.discs([palette.food, palette.food_away], food.radius * this.scale);
    const sunRadius = Math.max(6, 0.012 * Math.hypot(arena.width, arena.height));
    this.sunAtlas = SpriteAtlas.sun(palette.sun, sunRadius * this.scale);
  }

  // Arena coordinates -> canvas pixels (the drawing transform).
  setArenaTransform() {
    this.ctx.setTransform(this.scale, 0, 0, this.scale, ARENA_MARGIN, ARENA_MARGIN);
  }

  arenaToClient(x, y) {
    const box = this.canvas.getBoundingClientRect();
    const cssPerCanvas = box.width / this.canvas.width;
    return { x: box.left + (ARENA_MARGIN + x * this.scale) * cssPerCanvas,
             y: box.top + (ARENA_MARGIN + y * this.scale) * cssPerCanvas };
  }

  clientToArena(clientX, clientY) {
    const box = this.canvas.getBoundingClientRect();
    const canvasPerCss = this.canvas.width / box.width;
    return { x: ((clientX - box.left) * canvasPerCss - ARENA_MARGIN) / this.scale,
             y: ((clientY - box.top) * canvasPerCss - ARENA_MARGIN) / this.scale };
  }

  // The nearest robot to a client point within its radius plus 3 CSS pixels, or -1.
  robotAt(clientX, clientY, frame) {
    const p = this.clientToArena(clientX, clientY);
    const reach = this.meta.robots.radius + (3 * this.pixelRatio) / this.scale;
    return nearestRobot(this.run, frame, p.x, p.y, reach);
  }

  drawStatic(w, h) {
    const layer = document.createElement("canvas");
    layer.width = w;
    layer.height = h;
    const ctx = layer.getContext("2d", { alpha: false, willReadFrequently: true });
    const { palette, arena } = this.meta;
    ctx.fillStyle = palette.wall;
    ctx.fillRect(0, 0, w, h);
    ctx.setTransform(this.scale, 0, 0, this.scale, ARENA_MARGIN, ARENA_MARGIN);
    ctx.fillStyle = palette.background;
    ctx.fillRect(0, 0, arena.width, arena.height);
    ctx.strokeStyle = palette.obstacle;
    ctx.lineCap = "round";
    for (const o of arena.obstacles) {
      ctx.lineWidth = o.thickness;
      ctx.beginPath();
      ctx.moveTo(o.ax, o.ay);
      ctx.lineTo(o.bx, o.by);
      ctx.stroke();
    }
    return ctx.getImageData(0, 0, w, h);
  }

  // Positions of every robot at `frame` into this.px / this.py (robot-major source).
  gather(frame) {
    const { x, y, robots, frames } = this.run;
    for (let r = 0; r < robots; r++) {
      this.px[r] = x[r * frames + frame];
      this.py[r] = y[r * frames + frame];
    }
  }

  // scene: {frame, colouring, buckets (Uint8Array per robot), sun: [x, y] or null,
  // food: status per item or null, links: {pairs, count} or null, rays, selected}.
  draw(scene) {
    const ctx = this.ctx;
    this.drawBackground(scene.sun, scene.food);
    this.drawRobots(scene.frame, scene.colouring, scene.buckets);
    ctx.putImageData(this.frameImage, 0, 0);
    this.setArenaTransform();
    if (scene.links) this.drawLinks(scene.links);
    if (scene.selected >= 0) this.drawSelection(scene.frame, scene.selected, scene.rays);
  }

  // The frame's pixels before the robots: walls and obstacles, food, the sun.
  drawBackground(sun, food) {
    const image = this.frameImage, data = image.data;
    data.set(this.staticImage.data);
    const toX = (x) => ARENA_MARGIN + x * this.scale, toY = (y) => ARENA_MARGIN + y * this.scale;
    if (food) {
      const items = this.meta.food.items;
      for (let k = 0; k < food.length; k++) {
        if (food[k] !== FOOD_PRESENT && food[k] !== FOOD_AWAY) continue;
        const sprite = food[k] === FOOD_PRESENT ? 0 : 1;
        this.foodAtlas.blit(data, image.width, image.height, sprite, toX(items[k][0]), toY(items[k][1]));
      }
    }
    if (sun) this.sunAtlas.blit(data, image.width, image.height, 0, toX(sun[0]), toY(sun[1]));
  }

  // At most MAX_LINKS_DRAWN segments: beyond, every stride-th link (a dense swarm of thousands
  // of robots has millions of links, which no canvas strokes at frame rate and no eye reads).
  drawLinks({ pairs, count }) {
    const ctx = this.ctx, px = this.px, py = this.py;
    const stride = linkStride(count);
    ctx.beginPath();
    for (let k = 0; k < count; k += stride) {
      const a = pairs[2 * k], b = pairs[2 * k + 1];
      ctx.moveTo(px[a], py[a]);
      ctx.lineTo(px[b], py[b]);
    }
    ctx.globalAlpha = 0.6;
    ctx.strokeStyle = this.meta.palette.radio;
    ctx.lineWidth = 1 / this.scale;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  // Every robot's sprite (its colour bucket, its heading) into the frame's pixels.
  drawRobots(frame, colouring, buckets) {
    const { heading, robots, frames } = this.run;
    const radiusPx = this.meta.robots.radius * this.scale;
    if (!this.atlas || this.atlas.colours !== colouring.colours || this.atlas.radiusPx !== radiusPx) {
      this.atlas = SpriteAtlas.robots(colouring.colours, radiusPx);
      this.atlas.colours = colouring.colours;
      this.atlas.radiusPx = radiusPx;
    }
    const atlas = this.atlas, image = this.frameImage, data = image.data;
    const px = this.px, py = this.py, scale = this.scale;
    for (let r = 0; r < robots; r++) {
      const sprite = atlas.spriteOf(buckets[r], heading[r * frames + frame]);
      atlas.blit(data, image.width, image.height, sprite,
                 ARENA_MARGIN + px[r] * scale, ARENA_MARGIN + py[r] * scale);
    }
  }

  drawSelection(frame, r, rays) {
    const ctx = this.ctx, palette = this.meta.palette;
    const radius = this.meta.robots.radius;
    if (rays) {
      ctx.beginPath();
      const hitsEnds = [];
      for (let k = 0; k < rays.hits.length; k++) {
        const ox = rays.origins[2 * k], oy = rays.origins[2 * k + 1];
        const ex = ox + rays.hits[k] * rays.directions[2 * k];
        const ey = oy + rays.hits[k] * rays.directions[2 * k + 1];
        ctx.moveTo(ox, oy);
        ctx.lineTo(ex, ey);
        if (rays.hits[k] < this.meta.robots.sensor_range) hitsEnds.push(ex, ey);
      }
      ctx.strokeStyle = palette.ray;
      ctx.lineWidth = 1.5 / this.scale;
      ctx.stroke();
      ctx.beginPath();
      const dot = 2.5 / this.scale;
      for (let k = 0; k < hitsEnds.length; k += 2) {
        ctx.moveTo(hitsEnds[k] + dot, hitsEnds[k + 1]);
        ctx.arc(hitsEnds[k], hitsEnds[k + 1], dot, 0, 2 * Math.PI);
      }
      ctx.fillStyle = palette.ray;
      ctx.fill();
    }
    ctx.beginPath();
    ctx.arc(this.px[r], this.py[r], radius + 3 / this.scale, 0, 2 * Math.PI);
    ctx.strokeStyle = "#111";
    ctx.lineWidth = 1.5 / this.scale;
    ctx.stroke();
  }

  // The canvas as a PNG Blob (for "Save image").
  toPngBlob() {
    return new Promise((resolve) => this.canvas.toBlob(resolve, "image/png"));
  }
}
