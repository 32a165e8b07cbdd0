// The live view in a real Foxglove-protocol app: Lichtblick's web build, served from this machine, in a headless
// Chromium driven by puppeteer-core, connected to a running `vafts-sim log.live=true`, with docs/foxglove-layout.json
// imported through the app's own "Import layout from file" menu; a screenshot, and a check that each panel shows
// data (docs/master.md, "Live view"). Not part of CI: it needs a Lichtblick web build, Chromium and puppeteer-core.
//
// Usage (from the repository; the Lichtblick build is the `.webpack` folder of its `yarn web:build:prod`):
//   npm install --prefix /tmp/driver puppeteer-core
//   NODE_PATH=/tmp/driver/node_modules node benchmarks/tools/live_view_screenshot.mjs \
//     --app /path/to/lichtblick/web/.webpack [--chromium /usr/bin/chromium] [--out docs/live-view.png] \
//     [--seconds 8] -- scenario=collision outer_loop=vac sim.duration=30
// The app must offer the `foxglove.sdk.v1` subprotocol (Lichtblick >= 1.20.0; docs/live-view.png was taken with
// Lichtblick 1.19.12 patched with its commit f798c47 and @foxglove/ws-protocol 0.8.0, see docs/master.md).
// The arguments after `--` go to `vafts-sim` (started here, as `.venv/bin/vafts-sim` or $VAFTS_SIM, with
// log.live=true log.live_port=0 log.live_wait=120: the run waits for the app to subscribe).
// Exit 0 when every panel shows data; 1, naming the panels that do not, otherwise.

import { spawn } from "node:child_process";
import { existsSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { createRequire } from "node:module";
import path from "node:path";

const require = createRequire(import.meta.url);
const puppeteer = require("puppeteer-core");

// pixels of its data a panel must show (a plot line across a panel is thousands; a legend's swatch about 100)
const MIN_PIXELS = 500;
const ROOT = path.resolve(path.dirname(new URL(import.meta.url).pathname), "..", "..");
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".json": "application/json",
  ".wasm": "application/wasm", ".svg": "image/svg+xml", ".png": "image/png", ".woff2": "font/woff2" };

function options(argv) {
  const cut = argv.indexOf("--");
  const own = cut < 0 ? argv : argv.slice(0, cut);
  const opts = { chromium: "/usr/bin/chromium", out: path.join(ROOT, "docs", "live-view.png"), seconds: 8,
    layout: path.join(ROOT, "docs", "foxglove-layout.json"), sim: cut < 0 ? [] : argv.slice(cut + 1) };
  for (let i = 0; i < own.length; i += 2) {
    const key = own[i].replace(/^--/, "");
    if (!(key in opts) && key !== "app") throw new Error(`unknown option ${own[i]}`);
    opts[key] = key === "seconds" ? Number(own[i + 1]) : own[i + 1];
  }
  if (!opts.app || !existsSync(path.join(opts.app, "index.html"))) {
    throw new Error(`--app must name a Lichtblick web build (a folder with index.html), got ${opts.app}`);
  }
  return opts;
}

/** The app's files on 127.0.0.1 (a free port); resolves to the server. */
function serve(dir) {
  const server = createServer((req, res) => {
    const name = decodeURIComponent(new URL(req.url, "http://x").pathname);
    let file = path.join(dir, name);
    if (!file.startsWith(dir) || !existsSync(file) || statSync(file).isDirectory()) file = path.join(dir, "index.html");
    res.writeHead(200, { "Content-Type": TYPES[path.extname(file)] ?? "application/octet-stream" });
    res.end(readFileSync(file));
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve(server)));
}

/** vafts-sim with the live view, waiting for a client; resolves to [process, announced ws:// URL]. */
function startRun(args) {
  const exe = process.env.VAFTS_SIM ?? path.join(ROOT, ".venv", "bin", "vafts-sim");
  const run = spawn(exe, ["log.live=true", "log.live_port=0", "log.live_wait=120", ...args],
    { env: { ...process.env, PYTHONUNBUFFERED: "1" }, stdio: ["ignore", "pipe", "inherit"] });
  return new Promise((resolve, reject) => {
    let seen = "";
    run.stdout.on("data", (chunk) => {
      seen += chunk;
      const m = /live view on (ws:\/\/\S+)/.exec(seen);
      if (m) resolve([run, m[1]]);
    });
    run.on("exit", (code) => reject(new Error(`vafts-sim ended (exit ${code}) before announcing its live view`)));
  });
}

/** Import the layout file through the app menu, the File System Access picker answered with the file. */
async function importLayout(page, layout) {
  await page.evaluate((text) => {
    window.showOpenFilePicker = async () => [
      { getFile: async () => new File([text], "foxglove-layout.json", { type: "application/json" }) },
    ];
  }, readFileSync(layout, "utf8"));
  await page.locator("[data-testid=AppMenuButton], button[aria-label='Menu'], #app-menu-button").click();
  await page.locator("::-p-text(View)").click();
  await page.locator("::-p-text(Import layout from file)").click();
}

/** Pixels of each panel of the layout that show its data, counted in the screenshot (decoded by the page): a Plot's
 * lines in the hues of the colours its paths give, the 3D panel's URDF forearm (orange). */
async function dataPixels(page, png, layout) {
  return page.evaluate(async (png, panels) => {
    const img = new Image();
    img.src = `data:image/png;base64,${png}`;
    await img.decode();
    const canvas = document.createElement("canvas");
    [canvas.width, canvas.height] = [img.width, img.height];
    const ctx = canvas.getContext("2d");
    ctx.drawImage(img, 0, 0);
    const scale = img.width / window.innerWidth;
    const hex = (c) => [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
    // hue [deg] of a saturated pixel (null for greys, the background, the grid's and axes' labels)
    const hue = (r, g, b) => {
      const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
      if (max < 40 || d < 0.35 * max) return null;
      const h = max === r ? (g - b) / d : max === g ? 2 + (b - r) / d : 4 + (r - g) / d;
      return (60 * h + 360) % 360;
    };
    const near = (h, target, width) => h !== null && Math.min(Math.abs(h - target), 360 - Math.abs(h - target)) <= width;
    const ORANGE = 23; // the URDF forearm's "0.8 0.4 0.2": not an axis (red 0, green 120, blue 240), not the grid
    const counts = {};
    for (const el of document.querySelectorAll("[data-testid^='panel-mouseenter-container']")) {
      const id = el.dataset.testid.split(" ")[1];
      const r = el.getBoundingClientRect();
      const data = ctx.getImageData(r.x * scale, r.y * scale, r.width * scale, r.height * scale).data;
      const hues = id.startsWith("3D") ? [ORANGE] : (panels[id]?.paths ?? []).map((p) => hue(...hex(p.color)));
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        const h = hue(data[i], data[i + 1], data[i + 2]);
        n += hues.some((t) => near(h, t, 10));
      }
      counts[id] = n;
    }
    return counts;
  }, png, layout.configById);
}

async function main() {
  const opts = options(process.argv.slice(2));
  const server = await serve(path.resolve(opts.app));
  const [run, url] = await startRun(opts.sim);
  const appBase = `http://127.0.0.1:${server.address().port}/`;
  const appUrl = `${appBase}?ds=foxglove-websocket&ds.url=${encodeURIComponent(url)}`;
  const browser = await puppeteer.launch({
    executablePath: opts.chromium, headless: true,
    args: ["--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
      "--window-size=1600,1000"],
    defaultViewport: { width: 1600, height: 1000 },
  });
  try {
    const page = await browser.newPage();
    page.on("console", (m) => m.type() === "error" && console.error(`app: ${m.text()}`));
    // the layout first (the app keeps it as its current one), then the connection: the run starts at t = 0 once
    // the layout's panels have subscribed
    await page.goto(appBase, { waitUntil: "networkidle2", timeout: 120000 });
    await page.keyboard.press("Escape"); // the "open a data source" dialog, if the app shows one
    await importLayout(page, opts.layout);
    await new Promise((r) => setTimeout(r, 2000)); // the layout is stored
    await page.goto(appUrl, { waitUntil: "load", timeout: 120000 });
    await new Promise((r) => setTimeout(r, opts.seconds * 1000));
    const png = await page.screenshot({ encoding: "base64" });
    writeFileSync(opts.out, Buffer.from(png, "base64"));
    const layout = JSON.parse(readFileSync(opts.layout, "utf8"));
    const counts = await dataPixels(page, png, layout);
    console.log(`screenshot: ${opts.out}`);
    const bad = Object.keys(layout.configById).filter((id) => !(counts[id] >= MIN_PIXELS));
    for (const id of Object.keys(layout.configById)) console.log(`${id}: ${counts[id] ?? "not shown"} pixels of its data`);
    if (bad.length) console.log(`no data shown in: ${bad.join(", ")}`);
    process.exitCode = bad.length ? 1 : 0;
  } finally {
    await browser.close();
    server.close();
    run.kill("SIGINT");
  }
}

main().catch((err) => {
  console.error(`live_view_screenshot: ${err.message}`);
  process.exit(1);
});
