// The replay page in a real browser (headless Chromium driven by playwright-core): pages made
// by `medea view` from golden logs must load without console errors, draw what the log says,
// show the lineages `medea genealogy` computes and the genome clusters `medea frame` colours.
// MEDEA_SCREENSHOT_DIR=DIR also saves a screenshot of the cluster colouring there.
//   node tests/viewer/browser_test.mjs build/cli/medea
// Prints one line per check and "N passed, M failed"; exits 1 if any check failed.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { launchChromium } from "./chromium.mjs";
import { blobs, colourMatcher, decodePng } from "./png.mjs";

const medea = resolve(process.argv[2] || "build/cli/medea");
const root = resolve(new URL("../..", import.meta.url).pathname);
const work = mkdtempSync(join(tmpdir(), "medea-view-test-"));
const SCALE = 3;  // canvas pixels per arena pixel: a robot of radius 2.5 is a 15 px disc
let passed = 0, failed = 0;

function check(name, ok, detail = "") {
  if (ok) passed++; else failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? `: ${detail}` : ""}`);
}

function run(args) {
  return execFileSync(medea, args, { encoding: "utf8", maxBuffer: 1 << 28 });
}

// The events of a log as dump lines split into {t, kind, field: value} objects.
function dumpEvents(log, kinds) {
  return run(["dump", log, "--kinds", kinds]).trim().split("\n").filter(Boolean).map((line) => {
    const [t, kind, ...fields] = line.split(" ");
    const event = { t: Number(t.slice(2)), kind };
    for (const f of fields) {
      const eq = f.indexOf("=");
      event[f.slice(0, eq)] = f.slice(eq + 1);
    }
    return event;
  });
}

async function openPage(browser, page_path, query = `?scale=${SCALE}`) {
  const page = await browser.newPage({ viewport: { width: 1800, height: 1300 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(pathToFileURL(page_path).href + query);
  await page.waitForSelector("body[data-ready='1']", { timeout: 30000 });
  return { page, errors };
}

async function arenaShot(page, frame) {
  await page.evaluate((f) => window.medeaView.seek(f), frame);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return decodePng(await page.locator("#arena").screenshot());
}

function metaOf(page_path) {
  const html = readFileSync(page_path, "utf8");
  const start = html.indexOf('<script id="medea-meta" type="application/json">');
  const body = html.slice(html.indexOf(">", start) + 1, html.indexOf("</script>", start));
  return JSON.parse(body);
}

async function twoSunsChecks(browser) {
  // Asynchronous clocks, restarts, and a sun that moves at steps 1600 and 3200.
  const log = join(root, "golden/two_suns_async_20x10.mlog");
  const page_path = join(work, "two_suns.html");
  run(["view", log, "--out", page_path]);
  const meta = metaOf(page_path);
  const { page, errors } = await openPage(browser, page_path);
  const robots = meta.robots.count;
  const sunChanges = dumpEvents(log, "environment");
  const stateColours = meta.palette.state.map((c) => colourMatcher(c, 2));
  const isRobot = (r, g, b) => stateColours.some((m) => m(r, g, b));
  for (const step of [0, 1700, 4000]) {  // sun 0, sun 1, sun 0
    const frame = step / meta.frames.every;
    const image = await arenaShot(page, frame);
    const robotBlobs = blobs(image, isRobot, 12);
    check(`two_suns step ${step}: one robot-coloured blob per robot`, robotBlobs.length === robots,
          `${robotBlobs.length} blobs, ${robots} robots`);
    // Where the log puts the sun: the last sun move at or before this step.
    let index = 0;
    for (const e of sunChanges) if (e.t <= step * 1000) index = Math.round(Number(e.value));
    const [sx, sy] = meta.sun.positions[index];
    const sun = blobs(image, colourMatcher(meta.palette.sun, 2), 20)
      .sort((a, b) => b.pixels - a.pixels)[0];
    const dx = sun ? sun.x / SCALE - sx : Infinity, dy = sun ? sun.y / SCALE - sy : Infinity;
    check(`two_suns step ${step}: the sun is drawn at sun ${index} (${sx}, ${sy})`,
          Math.hypot(dx, dy) < 3, sun ? `drawn at (${(sun.x / SCALE).toFixed(1)}, ${(sun.y / SCALE).toFixed(1)})` : "no sun");
  }

  // Click a robot where `medea frame` puts it, and compare its lineage with medea genealogy.
  const step = 2600;
  const svg = join(work, "frame.svg");
  run(["frame", log, "--at", String(step), "--out", svg]);
  // The first robot the still shows as active (it carries a genome).
  const match = readFileSync(svg, "utf8").match(new RegExp(
    `data-robot="([0-9]+)"><circle cx="([0-9.]+)" cy="([0-9.]+)" r="[0-9.]+" fill="${meta.palette.state[0]}"`));
  const robot = Number(match[1]);
  match.shift();
  await page.evaluate((f) => window.medeaView.seek(f), step / meta.frames.every);
  const at = await page.evaluate(([x, y]) => window.medeaView.arenaToClient(x, y),
                                 [Number(match[1]), Number(match[2])]);
  await page.mouse.click(at.x, at.y);
  const shown = await page.locator(".lineage-id").allTextContents();
  const births = dumpEvents(log, "birth").filter((b) => b.t <= step * 1000 && Number(b.robot) === robot);
  const genome = births[births.length - 1].genome;
  const expected = run(["genealogy", log, "--lineage", genome]).split("\n")
    .filter((l) => /^\d/.test(l)).map((l) => l.split(",")[0]);
  check(`clicking robot ${robot} at step ${step} selects genome ${genome}`, shown[0] === genome,
        `shown ${shown[0]}`);
  check("its lineage equals medea genealogy --lineage", shown.join(" ") === expected.join(" "),
        `page [${shown.join(" ")}], genealogy [${expected.join(" ")}]`);
  check("two_suns page: no console errors", errors.length === 0, errors.join(" | "));
  await page.close();
}

// Colour by genome cluster: each robot's colour on the page is the one `medea frame --colour
// cluster` gives it, and the legend names the generation's clusters with their sizes.
async function clusterChecks(browser) {
  const log = join(root, "golden/two_suns_20x10.mlog");
  const page_path = join(work, "clusters.html");
  run(["view", log, "--out", page_path]);
  const meta = metaOf(page_path);
  check("the page ships every generation's genome clusters",
        meta.clusters && meta.clusters.generations === meta.time.generations,
        JSON.stringify(meta.clusters && meta.clusters.sizes));
  const { page, errors } = await openPage(browser, page_path);
  await page.waitForSelector("body[data-loaded='1']", { timeout: 30000 });
  await page.selectOption("#colour-mode", "cluster");
  const step = 2200;  // inside generation 5
  const generation = Math.floor(step / meta.time.lifetime_steps);
  const image = await arenaShot(page, step / meta.frames.every);
  const svg = join(work, "clusters.svg");
  run(["frame", log, "--at", String(step), "--colour", "cluster", "--out", svg]);
  const robots = [...readFileSync(svg, "utf8").matchAll(
    /data-robot="([0-9]+)"><circle cx="([0-9.]+)" cy="([0-9.]+)" r="[0-9.]+" fill="(#[0-9a-f]{6})".*?x2="([0-9.]+)" y2="([0-9.]+)"/g)];
  const box = await page.locator("#arena").boundingBox();
  let same = 0, coloured = 0;
  for (const [, , cx, cy, fill, hx, hy] of robots) {
    // Halfway from the centre away from the heading tick: the disc's fill.
    const [x, y] = [1.5 * Number(cx) - 0.5 * Number(hx), 1.5 * Number(cy) - 0.5 * Number(hy)];
    const at = await page.evaluate(([ax, ay]) => window.medeaView.arenaToClient(ax, ay), [x, y]);
    const px = Math.round(at.x - box.x), py = Math.round(at.y - box.y);
    const i = (py * image.width + px) * 4;
    if (colourMatcher(fill, 3)(image.rgba[i], image.rgba[i + 1], image.rgba[i + 2])) same++;
    if (fill !== meta.palette.no_branch) coloured++;
  }
  // Robots may overlap: nearly all must show the still's colour.
  check(`cluster colours at step ${step} are medea frame --colour cluster's`,
        robots.length === meta.robots.count && same >= robots.length - 2,
        `${same} of ${robots.length} robots match`);
  check("cluster colouring colours the robots of its generation", coloured >= 2,
        `${coloured} robots in clusters`);
  const legend = await page.locator("#legend").textContent();
  const sizes = meta.clusters.sizes[generation];
  check(`the legend names generation ${generation}'s ${sizes.length} clusters with their sizes`,
        legend.includes(`generation ${generation}: cluster 1 (${sizes[0]} genome`) &&
        sizes.every((n, c) => legend.includes(`cluster ${c + 1} (${n} genome`)), legend);
  if (process.env.MEDEA_SCREENSHOT_DIR) {
    const path = join(process.env.MEDEA_SCREENSHOT_DIR, "view_clusters.png");
    await page.locator("#arena").screenshot({ path });
  }
  check("cluster page: no console errors", errors.length === 0, errors.join(" | "));
  await page.close();
}

async function truncatedCheck(browser) {
  const whole = readFileSync(join(root, "golden/two_suns_20x10.mlog"));
  const cut = join(work, "cut.mlog");
  writeFileSync(cut, whole.subarray(0, Math.floor(whole.length * 0.6)));
  const page_path = join(work, "cut.html");
  run(["view", cut, "--out", page_path]);
  const { page, errors } = await openPage(browser, page_path);
  const banner = page.locator("#banner");
  const text = (await banner.isVisible()) ? await banner.textContent() : "";
  check("a truncated log's page shows its banner", /truncated/i.test(text), text.slice(0, 80));
  check("truncated page: no console errors", errors.length === 0, errors.join(" | "));
  await page.close();
}

async function commonsCheck(browser) {
  const log = join(root, "golden/commons_30x8.mlog");
  const page_path = join(work, "commons.html");
  run(["view", log, "--out", page_path]);
  const meta = metaOf(page_path);
  const { page, errors } = await openPage(browser, page_path);
  const image = await arenaShot(page, Math.floor(meta.frames.count / 2));
  const food = colourMatcher(meta.palette.food, 2), away = colourMatcher(meta.palette.food_away, 2);
  const items = blobs(image, (r, g, b) => food(r, g, b) || away(r, g, b), 20).length;
  const total = meta.food.items.length;
  // Items may overlap each other or sit under a robot: most must show as blobs of their own.
  check("a commons page shows its food", items >= 0.7 * total && items <= total,
        `${items} food blobs for ${total} items`);
  check("commons page: no console errors", errors.length === 0, errors.join(" | "));
  await page.close();
}

const browser = await launchChromium();
try {
  await twoSunsChecks(browser);
  await clusterChecks(browser);
  await truncatedCheck(browser);
  await commonsCheck(browser);
} catch (e) {
  check("browser test ran to the end", false, e.stack || String(e));
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
