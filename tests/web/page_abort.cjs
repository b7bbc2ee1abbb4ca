// The abort button in a real browser (Debian's chromium, playwright-core).
// Run by test_page_abort.sh, once per gateway:
//   node page_abort.cjs URL readonly  a run under way shows no abort button
//   node page_abort.cjs URL abort     the confirmation dismissed: the run goes
//                                     on; accepted: the button is disabled, the
//                                     run ends ABORTED (history, the card's
//                                     outcome, its submit exits 6); then the
//                                     table SIGKILLed: "table silent" within
//                                     2 s, the server not silent
// env: TSWEB_NODE_MODULES, TSWEB_SUBMIT (the run, request id in TSWEB_REQUEST),
// TSWEB_TABLE_PID, TSWEB_SCREENSHOT (the card with its button, saved there).
"use strict";
const { spawn } = require("child_process");
const { fail, withPage } = require("./browser.cjs");

const [url, what] = process.argv.slice(2);
const rid = process.env.TSWEB_REQUEST;

withPage(url, async (page, errors) => {
  const card = page.locator('section.card[data-bench="bench-1"]');
  await card.locator(".robot").filter({ hasText: "base" }).waitFor({ timeout: 10000 })
    .catch(() => fail("no bench-1 card"));
  const sub = spawn("sh", ["-c", process.env.TSWEB_SUBMIT], { stdio: ["ignore", "inherit", "inherit"] });
  const submitted = new Promise((res) => sub.on("exit", (code) => res(code)));
  const row = card.locator(`table.history tr[data-request="${rid}"]`);
  await row.locator("td.state-RUNNING").waitFor({ timeout: 10000 }).catch(() => fail(`${rid} never RUNNING`));
  const button = card.locator(`.aborts button[data-request="${rid}"]`);

  if (what === "readonly") {
    await page.waitForTimeout(1000); // the bench events of the run have come
    const n = await card.locator(".aborts button").count();
    if (n !== 0) fail(`a read-only gateway's page shows ${n} abort button(s)`);
    console.log(`ok no abort button on a read-only gateway while ${rid} runs`);
    const rc = await submitted;
    if (rc !== 0) fail(`${rid}'s submit exited ${rc}, expected 0`);
    await row.locator("td.state-DONE").waitFor({ timeout: 5000 }).catch(() => fail(`${rid} not DONE`));
    console.log(`ok ${rid} DONE`);
  } else {
    await button.waitFor({ timeout: 5000 }).catch(() => fail(`no abort button for ${rid}`));
  if (process.env.TSWEB_SCREENSHOT) await card.screenshot({ path: process.env.TSWEB_SCREENSHOT });
    let asked = "";
    page.once("dialog", (d) => { asked = d.message(); d.dismiss(); });
    await button.click({ timeout: 5000 });
    await page.waitForTimeout(1500);
    if (!asked.includes(rid)) fail(`no confirmation naming ${rid} (asked: "${asked}")`);
    if ((await row.locator("td.state-RUNNING").count()) !== 1) fail(`${rid} stopped running after a dismissed confirmation`);
    if (await button.isDisabled()) fail("the button is disabled after a dismissed confirmation");
    console.log(`ok confirmation dismissed ("${asked}"): ${rid} still RUNNING`);
    page.once("dialog", (d) => d.accept());
    await button.click({ timeout: 5000 });
    const disabled = await button.isDisabled().catch(() => null);
    await card.locator(".abort-outcome").filter({ hasText: "abort sent" }).waitFor({ timeout: 10000 })
      .catch(async () => fail(`no "abort sent" on the card: ${await card.locator(".abort-outcome").innerText()}`));
    await row.locator("td.state-ABORTED").waitFor({ timeout: 5000 }).catch(() => fail(`${rid} not ABORTED in the history`));
    const rc = await submitted;
    if (rc !== 6) fail(`${rid}'s submit exited ${rc}, expected 6 (aborted)`);
    console.log(`ok confirmed: button disabled while aborting (${disabled}), ` +
                `"${await card.locator(".abort-outcome").innerText()}", history ABORTED, submit exit 6`);
    if (disabled !== true) fail("the button was not disabled while its abort was under way");

    const t0 = Date.now();
    process.kill(Number(process.env.TSWEB_TABLE_PID), "SIGKILL");
    await card.locator(".table-silent:not([hidden])").waitFor({ timeout: 2000 })
      .catch(async () => fail("the card did not show the table silent within 2 s of its SIGKILL; /api/benches: " +
                              JSON.stringify((await (await fetch(url + "api/benches")).json())
                                .map((b) => [b.bench, b.table_silent, b.server_silent]))));
    if (await card.locator(".silent").isVisible()) fail("the server is shown silent with its table");
    console.log(`ok table silent shown ${Date.now() - t0} ms after the table's SIGKILL; server not silent`);
  }
  if (errors.length) fail("console errors: " + errors.join(" | "));
  console.log("ok no console error");
}).catch((e) => fail(String(e && e.stack || e)));
