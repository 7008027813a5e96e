#!/usr/bin/env node
// A screenshot of a replay page as a person would see it, for the docs: at a frame, with a
// colouring, optionally a robot selected and the radio links shown.
//   node viewer/tools/screenshot.mjs PAGE.html OUT.png [--frame I] [--colour MODE]
//        [--select ROBOT] [--links] [--width W --height H]
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { launchChromium } from "../../tests/viewer/chromium.mjs";

const args = process.argv.slice(2);
const [pagePath, out] = args;
const option = (name, fallback) => {
  const k = args.indexOf(`--${name}`);
  return k < 0 ? fallback : args[k + 1];
};
const browser = await launchChromium();
const page = await browser.newPage({
  viewport: { width: Number(option("width", 1500)), height: Number(option("height", 950)) } });
const query = `?colour=${option("colour", "state")}&frame=${option("frame", 0)}`;
await page.goto(pathToFileURL(resolve(pagePath)).href + query);
await page.waitForSelector("body[data-ready='1']", { timeout: 60000 });
if (args.includes("--links")) await page.locator("#links").check();
const robot = option("select", null);
if (robot !== null) await page.evaluate((r) => window.medeaView.selectRobot(Number(r)), robot);
await page.waitForTimeout(1500);  // the genealogy panels fill in after the first frame
await page.screenshot({ path: out });
await browser.close();
