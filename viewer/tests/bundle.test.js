import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, readdirSync, writeFileSync, cpSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const VIEWER = join(dirname(fileURLToPath(import.meta.url)), "..");

function bundle(inDir) {
  const out = join(mkdtempSync(join(tmpdir(), "medea-bundle-")), "viewer_bundle.html");
  execFileSync("cmake", [`-DIN=${inDir}`, `-DOUT=${out}`, "-P", join(VIEWER, "bundle.cmake")],
               { stdio: ["ignore", "pipe", "pipe"] });
  return readFileSync(out, "utf8");
}

test("the bundle is one page: style and one module script inlined, the data marker kept", () => {
  const html = bundle(VIEWER);
  assert.equal(html.split("<!--MEDEA-DATA-->").length, 2);
  assert.ok(!html.includes("<!--MEDEA-SCRIPT-->") && !html.includes("<!--MEDEA-STYLE-->"));
  const scripts = [...html.matchAll(/<script type="module">([\s\S]*?)<\/script>/g)];
  assert.equal(scripts.length, 1);
  const code = scripts[0][1];
  assert.doesNotMatch(code, /^\s*(import|export)\b/m);
  // Every module is in it, and the result parses as one module (duplicate names would not).
  for (const file of readdirSync(VIEWER).filter((f) => f.endsWith(".js"))) {
    assert.ok(code.includes(`// ---- ${file} ----`), `${file} is bundled`);
  }
  const check = join(mkdtempSync(join(tmpdir(), "medea-bundle-")), "bundle.mjs");
  writeFileSync(check, code);
  execFileSync(process.execPath, ["--check", check]);
  assert.match(html, /<style>[\s\S]*#arena[\s\S]*<\/style>/);
  assert.doesNotMatch(html, /src=|href="http|fetch\(/);  // nothing loaded from elsewhere
});

test("the bundler refuses a module imported before it is bundled", () => {
  const dir = mkdtempSync(join(tmpdir(), "medea-bundle-src-"));
  cpSync(VIEWER, dir, { recursive: true, filter: (p) => !p.includes("node_modules") });
  const main = readFileSync(join(dir, "main.js"), "utf8");
  writeFileSync(join(dir, "colours.js"), `import { x } from "./main.js";\n${readFileSync(join(dir, "colours.js"), "utf8")}`);
  assert.ok(main.length > 0);
  assert.throws(() => bundle(dir), (e) => /colours\.js imports main\.js, which is not bundled before it/.test(String(e.stderr)));
});
