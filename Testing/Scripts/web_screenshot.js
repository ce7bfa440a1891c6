// Drives the morph viewer (Apps/web) in Debian's headless Chromium through puppeteer-core (which
// downloads no browser): loads URL (the viewer served by Apps/web/serve.py) at WIDTHxHEIGHT,
// sets the weights, restores the first view (framed on the blend, as `mimesh render` frames
// each picture), writes a screenshot of the page (bare: no panel) and prints a JSON line:
// faces, names, weights, the median frame time of ROUNDS weight changes (ms, each rendered and
// read back), and the WebGL renderer string. Exit status 1 on any failure.
//
//   NODE_PATH=build/tools/node_modules node Testing/Scripts/web_screenshot.js URL W1,W2,W3 \
//     400x300 OUT.png [ROUNDS] [/usr/bin/chromium]
"use strict";
const puppeteer = require("puppeteer-core");

(async () => {
  const [url, weights, size, out, rounds = "20", browserPath = "/usr/bin/chromium"] = process.argv.slice(2);
  if (!out) {
    console.error("usage: web_screenshot.js URL W1,W2,... WIDTHxHEIGHT OUT.png [ROUNDS] [CHROMIUM]");
    process.exit(2);
  }
  const [width, height] = size.split("x").map(Number);
  const browser = await puppeteer.launch({
    executablePath: browserPath,
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
      "--ignore-gpu-blocklist", `--window-size=${width},${height}`],
  });
  let status = 0;
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on("pageerror", (e) => problems.push(String(e)));
    page.on("console", (m) => (m.type() === "error" ? problems.push(m.text()) : null));
    await page.setViewport({ width, height });
    await page.goto(url + (url.includes("?") ? "&" : "?") + "bare", { waitUntil: "load" });
    await page.waitForFunction("window.mimesh !== undefined");
    await page.evaluate(() => window.mimesh.ready);
    const frameMs = await page.evaluate((n) => window.mimesh.timeWeightChanges(n), Number(rounds));
    const report = await page.evaluate((w) => {
      window.mimesh.setWeights(w);
      window.mimesh.vtkView();
      const gl = document.getElementById("view").getContext("webgl2");
      const info = gl && gl.getExtension("WEBGL_debug_renderer_info");
      return {
        faces: window.mimesh.faces,
        names: window.mimesh.names,
        weights: window.mimesh.weights,
        renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : "",
      };
    }, weights.split(",").map(Number));
    await page.screenshot({ path: out });
    report.frame_ms = frameMs;
    report.problems = problems;
    console.log(JSON.stringify(report));
    status = problems.length ? 1 : 0;
  } catch (e) {
    console.error("web_screenshot: " + (e.stack || e));
    status = 1;
  }
  await browser.close();
  process.exit(status);
})();
