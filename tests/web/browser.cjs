// What the page tests share: Debian's chromium through playwright-core
// (TSWEB_NODE_MODULES; TSWEB_CHROMIUM another binary), a page of the lab
// whose console errors are collected, and the test's way to fail.
"use strict";
const { chromium } = require(process.env.TSWEB_NODE_MODULES + "/playwright-core");

const fail = (why) => { console.error("FAIL: " + why); process.exit(1); };

// Runs body(page, errors) on url in a fresh browser, closed after.
async function withPage(url, body) {
  const browser = await chromium.launch({ executablePath: process.env.TSWEB_CHROMIUM || "/usr/bin/chromium",
                                          args: ["--no-sandbox"] });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
    const errors = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url, { waitUntil: "load", timeout: 15000 });
    await body(page, errors);
  } finally {
    await browser.close();
  }
}

module.exports = { fail, withPage };
