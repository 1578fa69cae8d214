// Bundles the viewer into the files clayd embeds (crates/clay-server/src/web/assets).
// Deterministic: the same sources and lockfile give the same bytes.
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";

const out = new URL("../crates/clay-server/src/web/assets/", import.meta.url);
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [new URL("src/main.ts", import.meta.url).pathname],
  bundle: true,
  format: "esm",
  target: "es2020",
  minify: true,
  legalComments: "none",
  charset: "utf8",
  outfile: new URL("app.js", out).pathname,
  logLevel: "warning",
});
for (const f of ["index.html", "app.css"]) copyFileSync(new URL(`src/${f}`, import.meta.url), new URL(f, out));
