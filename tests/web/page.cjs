// The lab page in a real browser (Debian's chromium, driven by
// playwright-core): it loads with no console error and shows bench-1 with
// its robot; a run submitted meanwhile advances its progress and the rho
// plot receives points; its final status and tracking summary reach the
// history; the daemon SIGKILLed, the card says its server is silent within
// 2 s. A screenshot is saved. Run by test_page.sh:
//   node page.cjs URL SCREENSHOT  (env: TSWEB_NODE_MODULES, TSWEB_SUBMIT, TSWEB_DAEMON_PID)
"use strict";
const { spawn } = require("child_process");
const { fail, withPage } = require("./browser.cjs");

const [url, shot] = process.argv.slice(2);

withPage(url, async (page, errors) => {
  const card = page.locator('section.card[data-bench="bench-1"]');
  await card.locator(".robot").filter({ hasText: "base 400.00 mm" }).waitFor({ timeout: 10000 })
    .catch(() => fail("no bench-1 card with its robot (base 400 mm)"));
  console.log("ok bench-1's card: " + (await card.locator(".robot").innerText()));

  // A run, submitted now: its progress advances, rho gets points.
  const sub = spawn("sh", ["-c", process.env.TSWEB_SUBMIT], { stdio: ["ignore", "inherit", "inherit"] });
  const submitted = new Promise((res) => sub.on("exit", (code) => res(code)));
  let seen = new Set(), points0 = await page.evaluate(() => window.trishake.points("bench-1"));
  for (let i = 0; i < 100; i++) {
    const p = await card.locator("progress").getAttribute("value");
    if (p && Number(p) > 0 && Number(p) < 1) seen.add(p);
    if (seen.size >= 3) break;
    await page.waitForTimeout(100);
  }
  if (seen.size < 3) fail(`progress did not advance during the run (values seen: ${[...seen]})`);
  const points = await page.evaluate(() => window.trishake.points("bench-1"));
  if (points <= points0) fail(`the rho plot got no points (${points0} -> ${points})`);
  console.log(`ok the run's progress advanced (${seen.size} values seen), rho plot ${points} points`);
  const rc = await submitted;
  if (rc !== 0) fail(`the run's submit exited ${rc}`);

  // Its final status and tracking in the history.
  const row = card.locator("table.history tr", { hasText: "web-run-1" });
  await row.locator("td.state-DONE").waitFor({ timeout: 5000 }).catch(() => fail("web-run-1 not DONE in the history"));
  const text = await row.innerText();
  // the fake table's errors: 1, 2 and 3 um on every sample
  if (!/rms 1\.0\/2\.0\/3\.0 µm/.test(text)) fail(`no tracking summary (rms 1.0/2.0/3.0 um) in: ${text}`);
  console.log("ok the history: " + text.replace(/\s+/g, " "));
  await page.screenshot({ path: shot, fullPage: true });

  // The daemon killed: the card says so within 2 s.
  const t0 = Date.now();
  process.kill(Number(process.env.TSWEB_DAEMON_PID), "SIGKILL");
  await card.locator(".silent:not([hidden])").waitFor({ timeout: 2000 })
    .catch(() => fail("the card did not show the server silent within 2 s of its SIGKILL"));
  console.log(`ok server silent shown ${Date.now() - t0} ms after the SIGKILL`);
  if (errors.length) fail("console errors: " + errors.join(" | "));
  console.log("ok no console error");
}).catch((e) => fail(String(e && e.stack || e)));
