// The browser test's driver (issue 19): serves web/dist/ from node itself,
// opens it in Debian's headless chromium through puppeteer-core (no browser
// download), and records what the page did. The Rust test
// crates/cena/tests/browser.rs runs it and compares the screenshots with
// `cena render` through cena-compare; it can also be run by hand:
//
//   node web/tests/browser.mjs --out DIR [--backend webgl2|webgpu|auto]
//        [--folder COURSE_TEST_FOLDER] [--pick SCENE.xml] [--broken BROKEN_FOLDER]
//        [--frames N] [--hosted URL]
//
// Steps: 1. the demo at ?time=30&paused; 2. its first frame, screenshot
// DIR/web-demo-BACKEND.png; 3. (in Rust) compared with cena render;
// 4. --folder uploaded through the page's own folder input, --pick chosen in
// its scene list, screenshot DIR/web-course-BACKEND.png; 5. --broken
// uploaded the same way, the text of #messages recorded. Everything the
// page said goes to DIR/web-BACKEND.json. With --frames N the demo must
// draw N frames without an error before the screenshot (a fault that shows
// only after the first frames). With --hosted URL (a page served by
// `cena web SCENE`, whose query is ?scene=/scene/…) that page is opened
// last, and screenshot DIR/web-hosted-BACKEND.png. Exits 1 when a step
// fails.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(process.env.CENA_WEB_DIST || path.join(here, '..', 'dist'));
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const timeoutMs = 90000;

function args() {
  const out = { backend: 'webgl2' };
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!['out', 'backend', 'folder', 'pick', 'broken', 'frames', 'hosted'].includes(key) || argv[i + 1] === undefined) {
      console.error(`unknown or incomplete argument ${argv[i]}`);
      process.exit(2);
    }
    out[key] = argv[i + 1];
  }
  if (!out.out) {
    console.error('--out DIR is required');
    process.exit(2);
  }
  return out;
}

// Flags measured in docs/design/web-plan.md §6: WebGL2 on ANGLE/SwiftShader;
// WebGPU needs --enable-unsafe-webgpu (it runs on SwiftShader here too).
const flags = {
  webgl2: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  webgpu: ['--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader'],
  auto: [],
};

const types = {
  '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
  '.xml': 'application/xml', '.jpg': 'image/jpeg', '.png': 'image/png',
};

function serve() {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    const rel = decodeURIComponent(url.pathname).replace(/^\/+/, '') || 'index.html';
    const file = path.resolve(dist, rel);
    if (!file.startsWith(dist + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'Content-Type': types[path.extname(file)] || 'application/octet-stream',
      'Cache-Control': 'no-store',
    });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok(server)));
}

const data = (page) => page.evaluate(() => ({ ...document.body.dataset }));
const messages = (page) => page.$eval('#messages', (e) => e.textContent);

// Waits until the page has drawn a frame of a scene loaded after `loads`
// earlier loads (or reports an error), and returns its dataset.
async function waitForScene(page, loads, timeout = timeoutMs) {
  await page.waitForFunction(
    (n) => (Number(document.body.dataset.loads) > n && Number(document.body.dataset.sceneFrames) >= 1)
      || document.body.dataset.error,
    { timeout, polling: 50 },
    loads,
  );
  // One more animation frame, so the canvas holds a presented frame.
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return data(page);
}

async function upload(page, folder) {
  const before = Number((await data(page)).loads || 0);
  const input = await page.$('#pick-folder');
  await input.uploadFile(path.resolve(folder));
  return before;
}

async function run(opt) {
  fs.mkdirSync(opt.out, { recursive: true });
  const server = await serve();
  const base = `http://127.0.0.1:${server.address().port}`;
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', ...flags[opt.backend]],
  });
  const log = [];
  const report = { backend: opt.backend };
  let ok = true;
  let page;
  try {
    page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 900, deviceScaleFactor: 1 });
    page.on('console', (m) => log.push(`${m.type()}: ${m.text()}`));
    page.on('pageerror', (e) => log.push(`pageerror: ${e.message}`));
    page.on('requestfailed', (r) => log.push(`request failed: ${r.url()}: ${r.failure()?.errorText}`));
    page.on('response', (r) => { if (r.status() >= 400) log.push(`HTTP ${r.status()}: ${r.url()}`); });
    const param = opt.backend === 'auto' ? '' : `&backend=${opt.backend}`;
    // Steps 1 and 2: the demo, its first frame, a screenshot of the canvas.
    const t0 = Date.now();
    await page.goto(`${base}/?time=30&paused${param}`);
    let d = await waitForScene(page, 0);
    const wallMs = Date.now() - t0;
    if (opt.frames && !d.error) {
      await page.waitForFunction(
        (n) => Number(document.body.dataset.frames) >= n || document.body.dataset.error,
        { timeout: timeoutMs, polling: 50 },
        Number(opt.frames),
      );
      d = await data(page);
    }
    report.demo = { ...d, wallMs, messages: await messages(page) };
    if (d.error) throw new Error(`the demo failed: ${d.error}`);
    const shot = (name) => path.join(opt.out, `web-${name}-${opt.backend}.png`);
    await (await page.$('#cena')).screenshot({ path: shot('demo') });
    // The viewer's input, as in cena view: Tab opens the panel, F1 the
    // help, a left drag turns the orbit camera (each screenshot must
    // differ from the demo's; crates/cena/tests/browser.rs checks).
    await page.focus('#cena');
    const frameAfter = async () => {
      const n = Number((await data(page)).frames);
      await page.waitForFunction((k) => Number(document.body.dataset.frames) >= k + 3, { timeout: timeoutMs }, n);
    };
    await page.keyboard.press('F1');
    await frameAfter();
    await (await page.$('#cena')).screenshot({ path: shot('help') });
    await page.keyboard.press('F1');
    await page.keyboard.press('Tab');
    await frameAfter();
    await (await page.$('#cena')).screenshot({ path: shot('panel') });
    const box = await (await page.$('#cena')).boundingBox();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(cx + 20 * i, cy + 6 * i);
    await page.mouse.up();
    await frameAfter();
    await (await page.$('#cena')).screenshot({ path: shot('dragged') });
    // Tab again closes the panel (the course scene is compared without it).
    await page.keyboard.press('Tab');
    await frameAfter();
    // Step 4: a course folder through the page's own input.
    if (opt.folder) {
      const before = await upload(page, opt.folder);
      d = await waitForScene(page, before);
      if (opt.pick && !d.error && !d.scene.endsWith(opt.pick)) {
        const loads = Number(d.loads);
        await page.select('#scenes', opt.pick);
        d = await waitForScene(page, loads);
      }
      report.course = { ...d, messages: await messages(page) };
      if (d.error) throw new Error(`the course folder did not load: ${d.error}`);
      await (await page.$('#cena')).screenshot({ path: shot('course') });
    }
    // Step 5: a broken scene: its error must show in the page.
    if (opt.broken) {
      await upload(page, opt.broken);
      await page.waitForFunction(() => document.body.dataset.error, { timeout: timeoutMs });
      report.broken = { ...(await data(page)), messages: await messages(page) };
      // The last good scene is still drawn.
      const frames = Number(report.broken.frames);
      await page.waitForFunction((n) => Number(document.body.dataset.frames) > n, { timeout: timeoutMs }, frames);
      report.broken.framesAfter = Number((await data(page)).frames);
    }
    // The demo animates: the same page without ?paused, two screenshots
    // some frames apart (the Rust test requires them to differ).
    await page.goto(`${base}/?time=30${param}`);
    d = await waitForScene(page, 0);
    if (d.error) throw new Error(`the running demo failed: ${d.error}`);
    await (await page.$('#cena')).screenshot({ path: shot('running-a') });
    await page.waitForFunction((n) => Number(document.body.dataset.frames) >= n + 10, { timeout: timeoutMs }, Number(d.frames));
    await (await page.$('#cena')).screenshot({ path: shot('running-b') });
    // A hosted scene through ?scene=URL: its includes, models and
    // textures fetched relative to it.
    if (opt.hosted) {
      await page.goto(`${opt.hosted}&time=30&paused${param}`);
      report.hosted = { navigated: true };
      try {
        d = await waitForScene(page, 0, 45000);
      } catch (e) {
        // Seen twice in many runs on a loaded machine: the page loaded but
        // never drew, with no request failing. Said in the report, and
        // tried once more from a fresh load.
        report.hostedRetry = { ...(await data(page)), messages: await messages(page), why: e.message };
        await page.reload();
        d = await waitForScene(page, 0);
      }
      report.hosted = { ...d, messages: await messages(page) };
      if (d.error) throw new Error(`the hosted scene did not load: ${d.error}`);
      await (await page.$('#cena')).screenshot({ path: shot('hosted') });
    }
  } catch (e) {
    report.failure = e.message;
    try {
      report.lastPage = { url: page.url(), ...(await data(page)), messages: await messages(page) };
    } catch (_) { /* the page is gone */ }
    ok = false;
  } finally {
    report.log = log;
    await browser.close();
    server.close();
  }
  fs.writeFileSync(path.join(opt.out, `web-${opt.backend}.json`), JSON.stringify(report, null, 2));
  if (!ok) {
    console.log(`${opt.backend}: FAILED: ${report.failure}`);
    for (const line of log.slice(-20)) console.log(`  ${line}`);
  }
  return ok;
}

if (!fs.existsSync(path.join(dist, 'index.html'))) {
  console.error(`${dist}/index.html is missing: run scripts/build-web.sh first`);
  process.exit(2);
}
const opt = args();
if (!flags[opt.backend]) {
  console.error(`unknown backend ${opt.backend}: expected webgl2, webgpu or auto`);
  process.exit(2);
}
process.exit((await run(opt)) ? 0 : 1);
