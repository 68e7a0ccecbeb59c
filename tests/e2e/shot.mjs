// Screenshots for looking at the page by eye (not a test):
//   node shot.mjs WIDTH [QUERY] [light|dark] [OUT] [ID=TEXT]
// writes OUT (default /tmp/shot-WIDTH.png); ID=TEXT types TEXT into the
// number box #in-ID first (a bad value, say). Serve and browser as in the
// end-to-end tests.
import { startServer, launchBrowser, openPage } from "./harness.mjs";
const [width, query = "", scheme = "light", out, typed] = process.argv.slice(2);
const w = Number(width ?? 1200);
const srv = await startServer();
const b = await launchBrowser();
const { page } = await openPage(b, srv.url + query, { viewport: { width: w, height: 900 }, deviceScaleFactor: 1, colorScheme: scheme });
if (typed) {
  const [id, text] = typed.split("=");
  await page.fill(`#in-${id}`, text);
  await page.locator(`#in-${id}`).dispatchEvent("input");
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}
await page.screenshot({ path: out ?? `/tmp/shot-${w}.png`, fullPage: true });
await b.close();
await srv.close();
