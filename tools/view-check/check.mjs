// node check.mjs URL OUT_DIR [SECONDS]: opens natlm view's page in Debian's chromium (headless, a
// fresh profile under OUT_DIR, no background networking), waits until the page has drawn and has a
// heading from every robot it shows and every camera frame it shows has loaded (at most SECONDS,
// default 20), then checks every panel and
// saves OUT_DIR/view.png. Prints a JSON report; exit 0 if every shown canvas drew something, at least one
// robot panel shows a heading and the stats table has a row.
import { chromium } from "playwright-core";
import { mkdirSync, rmSync } from "node:fs";

const [url, out, seconds = "20"] = process.argv.slice(2);
if (!url || !out) {
  console.error("usage: node check.mjs URL OUT_DIR [SECONDS]");
  process.exit(2);
}
mkdirSync(out, { recursive: true });
const context = await chromium.launchPersistentContext(`${out}/chromium-profile`, {
  executablePath: process.env.NATLM_CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  viewport: { width: 1400, height: 1000 },
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"],
});
let report = {};
try {
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  // Drawn, with a heading in every robot panel and a stats message (they come once a second).
  await page.waitForFunction(
    () => Number(document.body.dataset.frames) >= 10 && document.querySelectorAll(".robot").length > 0 &&
      [...document.querySelectorAll(".robot")].every((r) => r.dataset.peak !== undefined) &&
      document.querySelectorAll("#stats tbody tr").length > 0 && document.body.dataset.rateHz !== undefined &&
      [...document.querySelectorAll(".robot .camera")].every((i) => i.hidden || (i.complete && i.naturalWidth > 0)),
    null, { timeout: Number(seconds) * 1000 });
  await page.waitForTimeout(1500); // a second stats period: a rate over more than one message
  report = await page.evaluate(() => {
    const drawn = (cv) => {
      const d = cv.getContext("2d").getImageData(0, 0, cv.width, cv.height).data;
      const first = [d[0], d[1], d[2], d[3]];
      let other = 0;
      for (let i = 0; i < d.length; i += 4)
        if (d[i] !== first[0] || d[i + 1] !== first[1] || d[i + 2] !== first[2] || d[i + 3] !== first[3]) other++;
      return other;
    };
    // Freeze what is shown: the robots' headings read together with the canvases.
    return {
      canvases: [...document.querySelectorAll("canvas")].filter((c) => c.offsetParent !== null).map((c) => ({ id: c.id || c.className, differing_pixels: drawn(c) })),
      robots: [...document.querySelectorAll(".robot")].map((r) => ({ key: r.dataset.key, stamp_us: Number(r.dataset.stamp), peak_deg: Number(r.dataset.peak), shown: r.querySelector(".peak").textContent })),
      cameras: [...document.querySelectorAll(".robot .camera")].filter((i) => !i.hidden && i.complete && i.naturalWidth > 0).map((i) => ({ key: i.closest(".robot").dataset.key, width: i.naturalWidth, height: i.naturalHeight, stamp_us: Number(i.closest(".robot").dataset.cameraStamp) })),
      stats_rows: document.querySelectorAll("#stats tbody tr").length,
      frames: Number(document.body.dataset.frames),
      messages: Number(document.body.dataset.messages),
      rate_hz: Number(document.body.dataset.rateHz),
      delay_ms: Number(document.body.dataset.delayMs),
      file_slider: !document.getElementById("file").hidden,
      field_hypotheses: Number(document.body.dataset.fieldHypotheses),
      field_teammates: Number(document.body.dataset.fieldTeammates),
    };
  });
  report.page_errors = errors;
  await page.screenshot({ path: `${out}/view.png`, fullPage: true });
  report.screenshot = `${out}/view.png`;
} catch (e) {
  report.error = String(e);
} finally {
  await context.close();
  rmSync(`${out}/chromium-profile`, { recursive: true, force: true });
}
console.log(JSON.stringify(report));
const ok = !report.error && report.page_errors.length === 0 && report.canvases.length > 0 &&
  report.canvases.every((c) => c.differing_pixels > 100) && report.robots.length > 0 && report.stats_rows > 0;
process.exit(ok ? 0 : 1);
