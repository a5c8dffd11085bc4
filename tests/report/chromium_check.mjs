// Opens an hsri3d report in headless Chromium (driven by playwright-core from web/), records
// console errors, page errors and every network request, runs the page's self-check (charts and
// 3D view drawn: non-blank canvases) and saves a screenshot. Prints one JSON line.
//   node chromium_check.mjs SOURCE_DIR REPORT.html SCREENSHOT.png USER_DATA_DIR [COLUMN]
// A study's report (hsri3d study report): its self-check, and the run table sorted by COLUMN
// both ways and read back (ascending, descending).
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [sourceDir, report, screenshot, userData, column] = process.argv.slice(2);
const require = createRequire(path.join(sourceDir, 'web', 'package.json'));
const { chromium } = require('playwright-core');

const result = { consoleErrors: [], pageErrors: [], requests: [], check: null, error: null };
let context;
try {
  context = await chromium.launchPersistentContext(userData, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1100, height: 900 },
    args: [
      '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      // WebGL without a GPU: SwiftShader.
      '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
    ],
  });
  const page = context.pages()[0] || (await context.newPage());
  page.on('console', (m) => { if (m.type() === 'error') result.consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => result.pageErrors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:')) result.requests.push(r.url()); });
  await page.goto(pathToFileURL(report).href, { waitUntil: 'load' });
  await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
  if (await page.evaluate(() => window.hsri3dStudy !== undefined)) {
    result.check = await page.evaluate(() => window.hsri3dStudy.selfCheck());
    const sorted = (c) => { window.hsri3dStudy.sort(c); return window.hsri3dStudy.column(c); };
    result.ascending = await page.evaluate(sorted, Number(column || 0));
    result.descending = await page.evaluate(sorted, Number(column || 0));
    await page.evaluate(() => document.getElementById('scatter').scrollIntoView());
  } else {
    await page.evaluate(() => window.hsri3dReport.show(5));
    result.check = await page.evaluate(() => window.hsri3dReport.selfCheck());
    // The 3D view and the first charts.
    await page.evaluate(() => document.getElementById('motion').scrollIntoView());
  }
  await page.screenshot({ path: screenshot, fullPage: false });
} catch (e) {
  result.error = String(e && e.stack ? e.stack : e);
} finally {
  if (context) await context.close();
}
console.log(JSON.stringify(result));
