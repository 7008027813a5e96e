// Debian's Chromium, headless, through playwright-core (installed into viewer/node_modules by
// tools/install_deps.sh from viewer/package-lock.json). The flags keep it from reaching for the
// network, which this machine and CI do not have.
import { createRequire } from "node:module";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const require = createRequire(new URL("../../viewer/package.json", import.meta.url));
const { chromium } = require("playwright-core");

export const CHROMIUM_FLAGS = [
  "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
  "--disable-sync", "--no-first-run", "--disable-quic",
];

export async function launchChromium() {
  const profile = mkdtempSync(join(tmpdir(), "medea-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.MEDEA_CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: CHROMIUM_FLAGS,
  });
  // A persistent context stands in for a browser: newPage and close are what the tests use.
  return {
    newPage: async (options) => {
      const page = await context.newPage();
      if (options?.viewport) await page.setViewportSize(options.viewport);
      return page;
    },
    close: () => context.close(),
  };
}
