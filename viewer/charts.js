// Panels that follow the time cursor: the indicators over generations (indicators.csv, one row
// per generation) and the density map of distances to the sun. Each chart's body is drawn once
// into an offscreen canvas; moving the cursor only copies it back and draws one line.

import { rampColour } from "./colours.js";

const CHART_PAD = { left: 52, right: 8, top: 16, bottom: 18 };

// The charts to show: title and the columns drawn (a band between the first two of `band`).
export function chartSpecs(indicators, meta) {
  const has = (name) => indicators.columns.includes(name);
  const column = (name) => indicators.rows.map((row) => row[indicators.columns.indexOf(name)]);
  const present = (name) => has(name) && column(name).some((v) => v !== null && v !== 0);
  const specs = [];
  if (has("active_robots")) {
    specs.push({ title: "active robots", lines: ["active_robots"], min: 0, max: meta.robots.count });
  }
  if (has("mean_list_size")) specs.push({ title: "mean list size", lines: ["mean_list_size"], min: 0 });
  if (has("sigma_median")) {
    specs.push({ title: "σ of births: quartiles", band: ["sigma_q1", "sigma_q3"],
                 lines: ["sigma_median"], min: 0 });
  }
  if (meta.energy && has("energy_balance")) {
    specs.push({ title: "energy balance", lines: ["energy_balance"], zero: true });
  }
  if (present("altruism_cost_mean") || present("altruism_cost_median")) {
    specs.push({ title: "cost of altruism (mean, median)",
                 lines: ["altruism_cost_mean", "altruism_cost_median"], min: 0 });
  }
  return specs;
}

// The [min, max] of a chart's values, with its fixed bounds.
function chartRange(spec, values) {
  let lo = Infinity, hi = -Infinity;
  for (const series of values) for (const v of series) {
    if (v === null || !Number.isFinite(v)) continue;
    lo = Math.min(lo, v); hi = Math.max(hi, v);
  }
  if (spec.min !== undefined) lo = Math.min(spec.min, lo);
  if (spec.max !== undefined) hi = Math.max(spec.max, hi);
  if (spec.zero) { lo = Math.min(lo, 0); hi = Math.max(hi, 0); }
  if (!(lo < hi)) { lo = Number.isFinite(lo) ? lo - 1 : 0; hi = lo + 2; }
  return [lo, hi];
}

function formatTick(v) {
  const a = Math.abs(v);
  if (a >= 10000) return v.toExponential(1);
  if (a >= 100 || v === 0) return v.toFixed(0);
  if (a >= 1) return v.toFixed(1);
  return v.toPrecision(2);
}

// Sizes `canvas` to cssWidth x cssHeight CSS pixels at the screen's pixel ratio, which it returns.
export function sizeCanvas(canvas, cssWidth, cssHeight) {
  const ratio = globalThis.devicePixelRatio || 1;
  canvas.width = Math.round(cssWidth * ratio);
  canvas.height = Math.round(cssHeight * ratio);
  canvas.style.width = `${cssWidth}px`;
  canvas.style.height = `${cssHeight}px`;
  return ratio;
}

// An off-screen canvas the size of chart.canvas, white, scaled to CSS pixels: where a chart draws
// the parts that do not move with the cursor.
function blankLayer(chart) {
  const layer = document.createElement("canvas");
  layer.width = chart.canvas.width;
  layer.height = chart.canvas.height;
  const ctx = layer.getContext("2d");
  ctx.scale(chart.ratio, chart.ratio);
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, chart.w, chart.h);
  return { layer, ctx };
}

// Puts a chart's still parts (chart.body) back on its canvas and returns the context, scaled to
// CSS pixels, for the cursor to be drawn on top.
function redrawBody(chart) {
  const ctx = chart.canvas.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(chart.body, 0, 0);
  ctx.scale(chart.ratio, chart.ratio);
  return ctx;
}

// One chart over generations: line(s) and an optional band, drawn into `canvas`.
class GenerationChart {
  constructor(canvas, spec, indicators, palette, cssWidth, cssHeight) {
    this.canvas = canvas;
    this.spec = spec;
    this.ratio = sizeCanvas(canvas, cssWidth, cssHeight);
    this.w = cssWidth;
    this.h = cssHeight;
    const index = (name) => indicators.columns.indexOf(name);
    const g = index("generation");
    this.generations = indicators.rows.map((row) => row[g]);
    this.series = (spec.lines || []).map((name) => indicators.rows.map((row) => row[index(name)]));
    this.band = spec.band ? spec.band.map((name) => indicators.rows.map((row) => row[index(name)])) : null;
    [this.lo, this.hi] = chartRange(spec, [...this.series, ...(this.band || [])]);
    this.gMax = Math.max(1, this.generations.length ? this.generations[this.generations.length - 1] + 1 : 1);
    this.body = this.drawBody(palette);
    this.cursorAt = null;
  }

  xOf(generation) {
    return CHART_PAD.left + (generation / this.gMax) * (this.w - CHART_PAD.left - CHART_PAD.right);
  }

  yOf(v) {
    return CHART_PAD.top + (1 - (v - this.lo) / (this.hi - this.lo)) * (this.h - CHART_PAD.top - CHART_PAD.bottom);
  }

  drawBody(palette) {
    const { layer, ctx } = blankLayer(this);
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = "#333";
    ctx.fillText(this.spec.title, CHART_PAD.left, 11);
    // Axes and ticks: min, max (and 0 when it lies between).
    ctx.strokeStyle = "#ccc";
    ctx.lineWidth = 1;
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    const ticks = [this.lo, this.hi];
    if (this.lo < 0 && this.hi > 0) ticks.push(0);
    for (const v of ticks) {
      const y = Math.round(this.yOf(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(CHART_PAD.left, y);
      ctx.lineTo(this.w - CHART_PAD.right, y);
      ctx.stroke();
      ctx.fillStyle = "#666";
      ctx.fillText(formatTick(v), CHART_PAD.left - 4, y);
    }
    ctx.textAlign = "left";
    ctx.textBaseline = "alphabetic";
    ctx.fillText("0", CHART_PAD.left, this.h - 4);
    ctx.textAlign = "right";
    ctx.fillText(`generation ${this.gMax}`, this.w - CHART_PAD.right, this.h - 4);
    // Each row is a generation: its value spans [g, g + 1), drawn at g + 1/2.
    const mid = (k) => this.xOf(this.generations[k] + 0.5);
    if (this.band) {
      ctx.beginPath();
      const [low, high] = this.band;
      let open = false;
      const back = [];
      for (let k = 0; k < low.length; k++) {
        if (low[k] === null || high[k] === null) continue;
        if (!open) { ctx.moveTo(mid(k), this.yOf(high[k])); open = true; } else ctx.lineTo(mid(k), this.yOf(high[k]));
        back.push(k);
      }
      for (let k = back.length - 1; k >= 0; k--) ctx.lineTo(mid(back[k]), this.yOf(low[back[k]]));
      ctx.fillStyle = "rgba(33, 145, 140, 0.25)";
      ctx.fill();
    }
    const colours = [palette.ramp[1], palette.ramp[3]];
    this.series.forEach((series, s) => {
      ctx.beginPath();
      let pen = false;
      for (let k = 0; k < series.length; k++) {
        if (series[k] === null) { pen = false; continue; }
        if (pen) ctx.lineTo(mid(k), this.yOf(series[k])); else ctx.moveTo(mid(k), this.yOf(series[k]));
        pen = true;
      }
      ctx.strokeStyle = colours[s % colours.length];
      ctx.lineWidth = 1.5;
      ctx.stroke();
    });
    return layer;
  }

  // The cursor at a (fractional) generation, with the value of that generation's row.
  setCursor(generation) {
    // Redrawn only when the cursor moves by a device pixel or enters another generation.
    const key = `${Math.round(this.xOf(generation) * this.ratio)} ${Math.floor(generation)}`;
    if (this.cursorAt === key) return;
    this.cursorAt = key;
    const ctx = redrawBody(this);
    const x = this.xOf(generation);
    ctx.strokeStyle = "#d6336c";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x, CHART_PAD.top);
    ctx.lineTo(x, this.h - CHART_PAD.bottom);
    ctx.stroke();
    const row = this.generations.indexOf(Math.floor(generation));
    if (row >= 0 && this.series.length) {
      const v = this.series[0][row];
      ctx.fillStyle = "#333";
      ctx.font = "11px system-ui, sans-serif";
      ctx.textAlign = "right";
      ctx.fillText(v === null ? "—" : formatTick(v), this.w - CHART_PAD.right, 11);
    }
  }
}

// The indicator charts in `container`, one canvas each; returns an object with setCursor(g).
export function makeIndicatorCharts(container, meta, cssWidth) {
  const indicators = meta.indicators;
  container.replaceChildren();
  if (!indicators || !indicators.rows.length) {
    container.textContent = "No indicator rows in this run.";
    return { setCursor() {} };
  }
  const charts = chartSpecs(indicators, meta).map((spec) => {
    const canvas = document.createElement("canvas");
    canvas.className = "chart";
    container.append(canvas);
    return new GenerationChart(canvas, spec, indicators, meta.palette, cssWidth, 92);
  });
  return { charts, setCursor(g) { for (const c of charts) c.setCursor(g); } };
}

// The density map: time left to right, distance to the sun bottom (0) to top, counts on the
// ramp on a log scale over white. Its plot is DENSITY_PLOT CSS pixels: binning the map to that
// many cells draws one cell per pixel (no resampling stripes).
const DENSITY_PAD = { left: 52, right: 8, top: 6, bottom: 18 };
export const DENSITY_PLOT = { width: 300, height: 126 };

export class DensityChart {
  // span: [first, last] step of the frames, for the time axis.
  constructor(canvas, density, meta, span) {
    const cssWidth = DENSITY_PLOT.width + DENSITY_PAD.left + DENSITY_PAD.right;
    const cssHeight = DENSITY_PLOT.height + DENSITY_PAD.top + DENSITY_PAD.bottom;
    this.span = span;
    this.canvas = canvas;
    this.density = density;
    this.ratio = sizeCanvas(canvas, cssWidth, cssHeight);
    this.w = cssWidth;
    this.h = cssHeight;
    this.pad = DENSITY_PAD;
    this.body = this.drawBody(meta);
    this.cursorAt = null;
  }

  image(meta) {
    const { counts, timeBins, distanceBins, max } = this.density;
    const image = new ImageData(timeBins, distanceBins);
    const levels = 64;
    const ramp = Array.from({ length: levels }, (_, k) => {
      const v = parseInt(rampColour(meta.palette.ramp, k / (levels - 1)).slice(1), 16);
      return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
    });
    const scale = Math.log1p(max);
    for (let t = 0; t < timeBins; t++) {
      for (let d = 0; d < distanceBins; d++) {
        const c = counts[t * distanceBins + d];
        const p = 4 * ((distanceBins - 1 - d) * timeBins + t);
        if (c === 0) {
          image.data[p] = 255; image.data[p + 1] = 255; image.data[p + 2] = 255;
        } else {
          const rgb = ramp[Math.round((Math.log1p(c) / scale) * (levels - 1))];
          image.data[p] = rgb[0]; image.data[p + 1] = rgb[1]; image.data[p + 2] = rgb[2];
        }
        image.data[p + 3] = 255;
      }
    }
    return image;
  }

  drawBody(meta) {
    const { layer, ctx } = blankLayer(this);
    const pixels = document.createElement("canvas");
    pixels.width = this.density.timeBins;
    pixels.height = this.density.distanceBins;
    pixels.getContext("2d").putImageData(this.image(meta), 0, 0);
    ctx.imageSmoothingEnabled = false;
    const { left, right, top, bottom } = this.pad;
    ctx.drawImage(pixels, left, top, this.w - left - right, this.h - top - bottom);
    ctx.font = "11px system-ui, sans-serif";
    ctx.fillStyle = "#666";
    ctx.textAlign = "right";
    ctx.fillText(`${Math.round(this.density.maxDistance)} px`, left - 4, top + 9);
    ctx.fillText("0", left - 4, this.h - bottom);
    ctx.textAlign = "left";
    ctx.fillText(`step ${this.span[0]}`, left, this.h - 4);
    ctx.textAlign = "right";
    ctx.fillText(`step ${this.span[1]}`, this.w - right, this.h - 4);
    return layer;
  }

  // fraction: the cursor's position in the frames, 0 to 1.
  setCursor(fraction) {
    const { left, right, top, bottom } = this.pad;
    const x = left + fraction * (this.w - left - right);
    const key = Math.round(x * this.ratio);
    if (this.cursorAt === key) return;
    this.cursorAt = key;
    const ctx = redrawBody(this);
    ctx.strokeStyle = "#d6336c";
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, this.h - bottom);
    ctx.stroke();
  }
}
