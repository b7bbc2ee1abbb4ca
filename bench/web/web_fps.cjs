// bench-web's page figures: the lab page in headless chromium (Debian's,
// driven by playwright-core as tests/web/page.cjs does) while a run goes.
// Prints "ready" once the cards of bench-1 to bench-N are shown (bench-web
// then starts the run on bench-1), then over SECONDS:
//   page_fps      the page's plot redraws a second (window.trishake.frames)
//   raf_fps       the browser's animation frames a second (the ceiling)
//   page_points_per_s  points the rho plot received a second
//   page_benches  the cards on the page, and how many got states meanwhile
//   node web_fps.cjs URL SECONDS [N]   (env: TSWEB_NODE_MODULES; N default 1)
"use strict";
const { chromium } = require(process.env.TSWEB_NODE_MODULES + "/playwright-core");

const [url, secs, nBenches] = [process.argv[2], Number(process.argv[3]), Number(process.argv[4] || 1)];
const fail = (why) => { console.error("FAIL: " + why); process.exit(1); };
if (!url || !(secs > 0) || !(nBenches >= 1)) fail("usage: node web_fps.cjs URL SECONDS [N]");
const ids = Array.from({ length: nBenches }, (_, i) => `bench-${i + 1}`);

(async () => {
  const browser = await chromium.launch({ executablePath: process.env.TSWEB_CHROMIUM || "/usr/bin/chromium",
                                          args: ["--no-sandbox"] });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
    await page.goto(url.replace(/api\/stream$/, ""), { waitUntil: "load", timeout: 15000 });
    for (const id of ids)
      await page.locator(`section.card[data-bench="${id}"]`).waitFor({ timeout: 15000 })
        .catch(() => fail(`no ${id} card on the page`));
    await page.evaluate(() => {
      window.benchRaf = 0;
      const tick = () => { window.benchRaf++; requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
    });
    console.log("ready");
    const read = () => page.evaluate((ids) => ({ t: performance.now(), frames: window.trishake.frames(),
                                                 raf: window.benchRaf, points: window.trishake.points("bench-1"),
                                                 seqs: ids.map((id) => window.trishake.stateSeq(id)) }), ids);
    // The run's start (its ramp, the daemon's lead) is not counted.
    await page.waitForTimeout(1000);
    const a = await read();
    await page.waitForTimeout(Math.max(1, secs - 1) * 1000);
    const b = await read();
    const s = (b.t - a.t) / 1000;
    console.log(`page_fps: ${((b.frames - a.frames) / s).toFixed(1)} (plot redraws over ${s.toFixed(1)} s; the page draws at most 20 a second)`);
    console.log(`raf_fps: ${((b.raf - a.raf) / s).toFixed(1)} (baseline: the browser's animation frames)`);
    // The plot's window is rolling: points can leave as they come.
    console.log(`page_points_now: ${b.points} (rho plot, points held)`);
    const live = ids.filter((_, i) => b.seqs[i] > a.seqs[i]).length;
    console.log(`page_benches: ${ids.length} (${live} of them got states during the run)`);
  } finally {
    await browser.close();
  }
})().catch((e) => fail(String(e && e.stack || e)));
