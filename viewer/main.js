// The page: decodes the run embedded in it, then wires the arena, the time line, the panels and
// the keys together. Everything that is drawn follows one time cursor (the playback clock's
// frame); render(frame) is the only place that draws it.
//
// A large page loads in two stages: poses and states first (the first frame), then genomes,
// energy and the births table (colour by lineage, sigma or energy, the selected robot's
// lineage, the tree); a small one decodes it all first. For automated browser tests it sets
// document.body.dataset.ready = "1" once the first frame is on the screen, and
// dataset.loaded = "1" once everything is decoded; it exposes window.medeaView (see hooks()). Query parameters: ?scale=N draws
// the arena at N canvas pixels per arena pixel (default: fit the window); ?colour=MODE picks
// the colouring; ?frame=I starts at frame I.

import { ArenaView, linkStride } from "./arena.js";
import { DENSITY_PLOT, DensityChart, makeIndicatorCharts } from "./charts.js";
import { COLOUR_MODES, legendOf, makeColouring } from "./colours.js";
import { attachGenealogy, decodeGenealogyBlobs, decodePoses, genealogyBytes, pageData } from "./decode.js";
import { distanceDensity, timeBinOfFrame } from "./density.js";
import { FoodTimeline } from "./food.js";
import { LinkFinder } from "./links.js";
import { castRays } from "./rays.js";
import { RobotPanel } from "./robot_panel.js";
import { sunTrack } from "./sun.js";
import { frameOfGeneration, generationOfTime, generationTime, Playback, SPEEDS, stepOfFrame } from "./timeline.js";
import { TreeView } from "./tree_view.js";

const byId = (id) => document.getElementById(id);
const SIDE_PANEL_WIDTH = 360;
const DOM_INTERVAL_MS = 100;
// A genealogy that inflates to at most this is decoded before the first frame (it costs little,
// and then ready also means loaded); a larger one after it.
const ONE_STAGE_BYTES = 4 << 20;

class Viewer {
  constructor(run, options) {
    this.run = run;
    this.meta = run.meta;
    this.playback = new Playback(run.times, this.meta.time.units_per_step);
    this.arena = new ArenaView(byId("arena"), run, options.scale);
    this.buckets = new Uint8Array(run.robots);
    this.active = new Uint8Array(run.robots);
    this.selected = -1;
    this.showLinks = false;
    this.linkFinder = new LinkFinder(this.meta.arena.width, this.meta.arena.height,
                                     this.meta.robots.radio_radius);
    this.sun = sunTrack(this.meta, run.times);
    this.food = run.food ? new FoodTimeline(this.meta, run.food) : null;
    this.panel = new RobotPanel({ info: byId("robot-info"), lineage: byId("lineage"),
                                  weights: byId("weights") }, run);
    this.frameListeners = [];
    this.animationPending = false;
    this.shownClock = "";
    this.domUpdatedAt = -Infinity;
    this.wantedColour = COLOUR_MODES.includes(options.colour) ? options.colour : "state";
    this.setColouring(this.wantedColour);  // state until the genealogy is in, if it is not yet
  }

  get loaded() { return this.run.genome !== null; }

  // The second stage of loading is in: genomes, energy, births.
  onGenealogy() {
    this.setColouring(this.wantedColour);
    byId("colour-mode").value = this.colouring.mode;
    this.panel.refresh();
    this.tree = new TreeView(byId("tree"), this.run, SIDE_PANEL_WIDTH, 220);
    this.render(this.playback.frame);
  }

  // --- drawing ---------------------------------------------------------------------------

  render(frame) {
    const { run, arena } = this;
    this.frame = frame;
    this.colouring.assign(frame, this.buckets);
    const legendKey = this.colouring.legendKey ? this.colouring.legendKey(frame) : null;
    if (legendKey !== this.legendKey) this.renderLegend(this.colouring.mode, frame);
    arena.gather(frame);
    const sunX = this.sun.x[frame];
    const scene = {
      frame, colouring: this.colouring, buckets: this.buckets,
      sun: Number.isNaN(sunX) ? null : [sunX, this.sun.y[frame]],
      food: this.food ? this.food.at(run.times[frame]) : null,
      links: this.showLinks ? this.linksAt(frame) : null,
      selected: this.selected,
      rays: this.selected >= 0 ? this.raysOf(this.selected, frame) : null,
    };
    arena.draw(scene);
    this.linkCount = scene.links ? scene.links.count : -1;
    this.followCursor(frame);
  }

  linksAt(frame) {
    const { state, robots, frames } = this.run;
    for (let r = 0; r < robots; r++) this.active[r] = state[r * frames + frame] === 0 ? 1 : 0;
    return this.linkFinder.find(this.arena.px, this.arena.py, this.active, robots);
  }

  raysOf(robot, frame) {
    const { meta, run } = this;
    const world = { width: meta.arena.width, height: meta.arena.height, radius: meta.robots.radius,
                    range: meta.robots.sensor_range, obstacles: meta.arena.obstacles };
    const robots = { x: this.arena.px, y: this.arena.py, n: run.robots };
    return castRays(world, robots, robot, run.heading[robot * run.frames + frame]);
  }

  // The time line, the panels' cursors and the selected robot's panel. While playing, the
  // page's text and controls follow at most every DOM_INTERVAL_MS (text changing at 60 Hz is
  // unreadable, and each change lays out and repaints the page); paused, at once.
  followCursor(frame) {
    const now = performance.now();
    if (this.playback.playing && now - this.domUpdatedAt < DOM_INTERVAL_MS) return;
    this.domUpdatedAt = now;
    const { meta, run } = this;
    const t = run.times[frame];
    byId("scrub").value = String(frame);
    const step = stepOfFrame(meta, run.times, frame);
    const clock = `step ${step} of ${meta.time.end_time / meta.time.units_per_step}` +
                  ` · generation ${generationOfTime(meta, t)} of ${meta.time.generations}` +
                  (meta.time.seconds_per_step ? ` · ${(step * meta.time.seconds_per_step).toFixed(1)} s` : "") +
                  ` · frame ${frame}`;
    if (clock !== this.shownClock) {
      byId("clock").textContent = clock;
      this.shownClock = clock;
    }
    const stride = linkStride(this.linkCount);
    byId("links-info").textContent = this.linkCount < 0 ? ""
      : `${this.linkCount.toLocaleString("en")} links${stride > 1 ? ` (1 in ${stride} drawn)` : ""}`;
    if (this.charts) this.charts.setCursor(Math.min(t / generationTime(meta), meta.time.generations));
    if (this.density) {
      this.density.setCursor(timeBinOfFrame(this.density.density, frame, run.frames) / this.density.density.timeBins);
    }
    this.panel.show(this.selected, frame);
    if (this.tree) this.tree.highlight(this.panel.lineageIds());
  }

  // Draws at the next animation frame; keeps going while playing or measuring.
  requestDraw() {
    if (this.animationPending) return;
    this.animationPending = true;
    requestAnimationFrame((now) => this.onAnimationFrame(now));
  }

  onAnimationFrame(now) {
    this.animationPending = false;
    this.render(this.playback.tick(now));
    for (const listener of this.frameListeners.slice()) listener(now);
    this.updatePlayButton();
    if (this.playback.playing || this.frameListeners.length) this.requestDraw();
  }

  // --- state changes ---------------------------------------------------------------------

  setColouring(mode) {
    this.colouring = makeColouring(this.loaded ? mode : "state", this.run);
    this.renderLegend(mode, this.frame || 0);
  }

  select(robot) {
    this.selected = robot >= 0 && robot < this.run.robots ? robot : -1;
    this.domUpdatedAt = -Infinity;
    this.render(this.playback.frame);
  }

  seek(frame) {
    this.playback.seek(frame);
    this.domUpdatedAt = -Infinity;
    this.render(this.playback.frame);
    this.updatePlayButton();
  }

  togglePlay() {
    this.playback.toggle(performance.now());
    this.updatePlayButton();
    if (this.playback.playing) this.requestDraw(); else this.followCursor(this.playback.frame);
  }

  updatePlayButton() {
    const label = this.playback.playing ? "❚❚ pause" : "▶ play";
    const button = byId("play");
    if (button.textContent !== label) button.textContent = label;
    byId("speed").value = String(this.playback.speed);
  }

  // --- building the page -----------------------------------------------------------------

  renderLegend(mode, frame) {
    const legend = byId("legend");
    legend.replaceChildren();
    this.legendKey = this.colouring.legendKey ? this.colouring.legendKey(frame) : null;
    for (const entry of legendOf(mode, this.run, frame)) {
      const item = document.createElement("span");
      item.className = "legend-item";
      const swatch = document.createElement("span");
      if (entry.ramp) {
        swatch.className = "legend-ramp";
        swatch.style.background = `linear-gradient(to right, ${entry.ramp.join(", ")})`;
        item.append(entry.low, swatch, entry.high + (entry.log ? " (log)" : ""));
      } else {
        swatch.className = "legend-swatch";
        swatch.style.background = entry.colour;
        item.append(swatch, entry.label);
      }
      legend.append(item);
    }
  }

  buildPanels() {
    const { run, meta } = this;
    this.charts = makeIndicatorCharts(byId("charts"), meta, SIDE_PANEL_WIDTH);
    const sunless = Number.isNaN(this.sun.x[0]) && this.sun.x.every(Number.isNaN);
    if (sunless) {
      byId("density-panel").hidden = true;
    } else {
      const density = distanceDensity({
        x: run.x, y: run.y, robots: run.robots, frames: run.frames, sunX: this.sun.x, sunY: this.sun.y,
        timeBins: DENSITY_PLOT.width, distanceBins: DENSITY_PLOT.height,
        maxDistance: Math.hypot(meta.arena.width, meta.arena.height),
      });
      const span = [stepOfFrame(meta, run.times, 0), stepOfFrame(meta, run.times, run.frames - 1)];
      this.density = new DensityChart(byId("density"), density, meta, span);
    }
  }

  hooks() {
    return {
      frameCount: this.run.frames,
      seek: (frame) => this.seek(frame),
      frameIndex: () => this.playback.frame,
      selectRobot: (robot) => { this.select(robot); return this.panel.lineageIds(); },
      selectedLineage: () => this.panel.lineageIds(),
      isLoaded: () => this.loaded,
      arenaToClient: (x, y) => this.arena.arenaToClient(x, y),
      // Not in the test contract: where robot r is at the cursor, in arena coordinates.
      robotPosition: (r) => ({ x: this.run.x[r * this.run.frames + this.playback.frame],
                               y: this.run.y[r * this.run.frames + this.playback.frame] }),
      measureFps: (ms) => this.measureFps(ms),
    };
  }

  // Plays for `ms` milliseconds and resolves to {fps, frames, worstMs} from the
  // requestAnimationFrame stamps (worstMs: the longest interval between two of them).
  measureFps(ms) {
    return new Promise((resolve) => {
      const stamps = [];
      if (!this.playback.playing) this.togglePlay();
      const listener = (now) => {
        stamps.push(now);
        if (now - stamps[0] < ms) return;
        this.frameListeners.splice(this.frameListeners.indexOf(listener), 1);
        this.playback.pause();
        this.updatePlayButton();
        this.followCursor(this.playback.frame);
        const frames = stamps.length - 1;
        let worstMs = 0;
        for (let k = 1; k < stamps.length; k++) worstMs = Math.max(worstMs, stamps[k] - stamps[k - 1]);
        resolve({ fps: frames > 0 ? (frames * 1000) / (now - stamps[0]) : 0, frames, worstMs });
      };
      this.frameListeners.push(listener);
      this.requestDraw();
    });
  }
}

// --- controls --------------------------------------------------------------------------------

function wireTimeline(viewer) {
  const { run, meta, playback } = viewer;
  const scrub = byId("scrub");
  scrub.max = String(run.frames - 1);
  scrub.addEventListener("input", () => viewer.seek(Number(scrub.value)));
  byId("play").addEventListener("click", () => viewer.togglePlay());
  byId("step-back").addEventListener("click", () => viewer.seek(playback.stepBy(-1)));
  byId("step-forward").addEventListener("click", () => viewer.seek(playback.stepBy(1)));
  const speed = byId("speed");
  for (const s of SPEEDS) speed.append(new Option(`${s}x`, String(s)));
  speed.addEventListener("change", () => playback.setSpeed(Number(speed.value)));
  const jump = byId("jump-generation");
  jump.max = String(meta.time.generations - 1);
  const go = () => {
    const g = Math.round(Number(jump.value));
    if (Number.isFinite(g)) viewer.seek(frameOfGeneration(meta, run.times, g));
  };
  jump.addEventListener("change", go);
  jump.addEventListener("keydown", (event) => { if (event.key === "Enter") go(); });
}

function wireKeys(viewer) {
  const { playback } = viewer;
  document.addEventListener("keydown", (event) => {
    const target = event.target;
    if (target instanceof HTMLInputElement && target.type !== "range" && target.type !== "checkbox") return;
    if (target instanceof HTMLSelectElement || event.ctrlKey || event.metaKey || event.altKey) return;
    const big = event.shiftKey ? 10 : 1;
    const actions = {
      " ": () => viewer.togglePlay(),
      ArrowLeft: () => viewer.seek(playback.stepBy(-big)),
      ArrowRight: () => viewer.seek(playback.stepBy(big)),
      "+": () => playback.faster(), "=": () => playback.faster(),
      "-": () => playback.slower(), _: () => playback.slower(),
      Home: () => viewer.seek(0),
      End: () => viewer.seek(viewer.run.frames - 1),
    };
    const action = actions[event.key];
    if (!action) return;
    event.preventDefault();
    action();
    viewer.updatePlayButton();
  });
}

function wireArena(viewer) {
  const canvas = byId("arena");
  canvas.addEventListener("click", (event) => {
    viewer.select(viewer.arena.robotAt(event.clientX, event.clientY, viewer.playback.frame));
  });
  canvas.addEventListener("mousemove", (event) => {
    const r = viewer.arena.robotAt(event.clientX, event.clientY, viewer.playback.frame);
    canvas.style.cursor = r >= 0 ? "pointer" : "default";
    byId("hover").textContent = r >= 0 ? `robot ${r}` : "";
  });
  const mode = byId("colour-mode");
  mode.value = viewer.colouring.mode;
  mode.addEventListener("change", () => {
    viewer.wantedColour = mode.value;
    viewer.setColouring(mode.value);
    mode.value = viewer.colouring.mode;
    viewer.render(viewer.playback.frame);
  });
  const links = byId("links");
  links.addEventListener("change", () => { viewer.showLinks = links.checked; viewer.render(viewer.playback.frame); });
  byId("save-image").addEventListener("click", () => saveImage(viewer));
}

async function saveImage(viewer) {
  const blob = await viewer.arena.toPngBlob();
  const { meta, run } = viewer;
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = `${meta.scenario}_seed${meta.seed}_step${stepOfFrame(meta, run.times, viewer.playback.frame)}.png`;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

// Fits the arena into the space its box is given (unless ?scale= fixes its size): the box
// stretches to measure that space, then shrinks to the canvas so that the time line sits right
// under it. Again whenever the window changes size.
function wireLayout(viewer, fixedScale) {
  const box = byId("arena-box");
  if (fixedScale) {
    document.body.classList.add("fixed-scale");
    viewer.arena.layout(0, 0);
    return;
  }
  const fit = () => {
    box.classList.remove("fitted");
    viewer.arena.canvas.hidden = true;
    const width = box.clientWidth, height = box.clientHeight;
    viewer.arena.canvas.hidden = false;
    viewer.arena.layout(width, height);
    box.classList.add("fitted");
  };
  fit();
  window.addEventListener("resize", () => { fit(); viewer.render(viewer.playback.frame); });
}

function showHeader(meta) {
  document.title = `${meta.title} — medea replay`;
  byId("title").textContent = meta.title;
  byId("subtitle").textContent = `${meta.scenario} · seed ${meta.seed} · ${meta.robots.count} robots · ` +
    `${meta.time.generations} generations of ${meta.time.lifetime_steps} steps` +
    `${meta.time.asynchronous ? " (asynchronous)" : ""} · a frame every ${meta.frames.every} step(s) · ` +
    `log ${meta.log} · medea ${meta.engine_version}`;
  if (meta.truncated !== null && meta.truncated !== undefined) {
    const banner = byId("banner");
    banner.hidden = false;
    banner.textContent = `Truncated log: this page shows the run up to its last complete record. ${meta.truncated}`;
  }
}

function readOptions() {
  const params = new URLSearchParams(location.search);
  const scale = params.has("scale") ? Number(params.get("scale")) : null;
  if (scale !== null && !(scale > 0)) throw new Error(`?scale= must be a positive number, not ${params.get("scale")}`);
  return { scale, colour: params.get("colour"), frame: Number(params.get("frame") || 0) };
}

// Marks the page ready once its first frame is on the screen: at the animation frame after
// the first draw. timings: milliseconds since navigation start at each stage of loading.
async function start() {
  const timings = { scriptStart: performance.now() };
  const options = readOptions();
  const { meta, blobText } = pageData(document);
  // (Decoding in Web Workers was tried: on this 2-core machine it was no faster than here.)
  const run = await decodePoses(meta, blobText);
  timings.posesDecoded = performance.now();
  const oneStage = genealogyBytes(meta) <= ONE_STAGE_BYTES;
  if (oneStage) attachGenealogy(run, await decodeGenealogyBlobs(meta, blobText));
  showHeader(run.meta);
  const viewer = new Viewer(run, options);
  wireLayout(viewer, options.scale);
  wireTimeline(viewer);
  wireKeys(viewer);
  wireArena(viewer);
  viewer.seek(options.frame);
  timings.drawn = performance.now();
  await new Promise((resolve) => requestAnimationFrame(resolve));
  timings.firstFrame = performance.now();
  window.medeaView = { ...viewer.hooks(), firstFrameMs: timings.firstFrame, timings };
  document.body.dataset.ready = "1";

  viewer.buildPanels();
  if (!oneStage) attachGenealogy(run, await decodeGenealogyBlobs(meta, blobText));
  viewer.onGenealogy();
  timings.loaded = performance.now();
  document.body.dataset.loaded = "1";
}

start().catch((error) => {
  const box = byId("error");
  box.hidden = false;
  box.textContent = `The page could not show this run: ${error.message}`;
  console.error(error);
});
