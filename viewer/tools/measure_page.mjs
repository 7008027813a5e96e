#!/usr/bin/env node
// Opens a replay page in headless Chromium and reports what the targets ask: the time
// to the first frame (and to everything decoded), frames per second while playing with robot 0
// selected (from requestAnimationFrame stamps; after a first second of playing, reported as
// warmUpFps), and console errors; it clicks robot 0 as a person would and counts the lineage
// entries the page shows.
//
//   node viewer/tools/measure_page.mjs PAGE.html --playwright DIR [--ms 3000] [--scale N]
//        [--screenshot FILE.png] [--chromium /usr/bin/chromium]
//
// playwright-core is not a dependency of the repository: DIR is where it is installed (for
// example `npm install playwright-core` in a scratch folder, then DIR = that/node_modules/playwright-core).

import { createRequire } from "node:module";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";

function parseArgs(argv) {
  const o = { page: null, playwright: null, ms: 3000, scale: null, screenshot: null,
              chromium: "/usr/bin/chromium", width: 1400, height: 900 };
  for (let k = 0; k < argv.length; k++) {
    if (!argv[k].startsWith("--")) { o.page = argv[k]; continue; }
    const name = argv[k].slice(2);
    if (!(name in o) || argv[k + 1] === undefined) throw new Error(`bad option ${argv[k]}`);
    o[name] = typeof o[name] === "number" ? Number(argv[++k]) : argv[++k];
  }
  if (!o.page || !o.playwright) throw new Error("usage: measure_page.mjs PAGE.html --playwright DIR");
  return o;
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const { chromium } = createRequire(import.meta.url)(resolve(o.playwright));
  const browser = await chromium.launch({
    executablePath: o.chromium,
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
  const page = await browser.newPage({ viewport: { width: o.width, height: o.height } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  const url = pathToFileURL(resolve(o.page)).href + (o.scale ? `?scale=${o.scale}` : "");
  await page.goto(url);
  await page.waitForSelector("body[data-ready='1']", { timeout: 120000 });
  const firstFrameMs = await page.evaluate(() => window.medeaView.firstFrameMs);
  await page.waitForSelector("body[data-loaded='1']", { timeout: 120000 });
  const loadedMs = await page.evaluate(() => window.medeaView.timings.loaded);
  const frameCount = await page.evaluate(() => window.medeaView.frameCount);

  // Click robot 0 at frame 0 the way a person would: at its disc's centre on the screen.
  const at = await page.evaluate(() => {
    const view = window.medeaView;
    view.seek(0);
    const p = view.robotPosition(0);
    return view.arenaToClient(p.x, p.y);
  });
  await page.mouse.click(at.x, at.y);
  const lineage = await page.evaluate(() => window.medeaView.selectedLineage());
  const shown = await page.$$eval(".lineage-id", (nodes) => nodes.map((n) => n.textContent));
  // The first second of playing after load holds a one-off garbage collection of the decoding's
  // buffers (0.4-0.9 s on a loaded 2-core machine): measured and reported apart.
  const warmUp = await page.evaluate(() => window.medeaView.measureFps(1000));
  const fps = await page.evaluate((ms) => window.medeaView.measureFps(ms), o.ms);
  if (o.screenshot) await page.screenshot({ path: o.screenshot });
  await browser.close();
  console.log(JSON.stringify({ page: o.page, frameCount, firstFrameMs: Math.round(firstFrameMs),
                               loadedMs: Math.round(loadedMs),
                               fps: Number(fps.fps.toFixed(1)), frames: fps.frames,
                               worstFrameMs: Math.round(fps.worstMs),
                               warmUpFps: Number(warmUp.fps.toFixed(1)), warmUpWorstFrameMs: Math.round(warmUp.worstMs),
                               lineageLength: lineage.length, lineageShown: shown.length,
                               consoleErrors: errors }));
  if (errors.length) process.exitCode = 1;
}

main().catch((e) => { console.error(`measure_page: ${e.message}`); process.exit(2); });
