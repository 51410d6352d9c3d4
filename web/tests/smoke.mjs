// Smoke test of the browser build (issue 19, work in progress; not in CI yet).
// Serves web/dist/ from node itself, opens it in Debian's headless chromium
// through puppeteer-core (no browser download), waits for the first frame,
// prints the backend and the time to first frame, and saves a screenshot of
// the canvas: web/dist/smoke.png (WebGL2) and web/dist/smoke-webgpu.png.
//
//   node web/tests/smoke.mjs [webgl2|webgpu|auto ...]   (default: webgl2 webgpu)
//
// Exits 1 when a run draws no frame or the page reports an error.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(here, '..', 'dist');
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const query = '?time=30&paused';
const timeoutMs = 60000;

// Flags measured in docs/design/web-plan.md §6: WebGL2 on ANGLE/SwiftShader;
// WebGPU needs --enable-unsafe-webgpu (it runs on SwiftShader here too).
const runs = {
  webgl2: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  webgpu: ['--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader'],
  auto: [],
};
const shots = { webgl2: 'smoke.png', webgpu: 'smoke-webgpu.png', auto: 'smoke-auto.png' };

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

async function smoke(base, name) {
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', ...runs[name]],
  });
  const log = [];
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
    page.on('console', (m) => log.push(`${m.type()}: ${m.text()}`));
    page.on('pageerror', (e) => log.push(`pageerror: ${e.message}`));
    const backendParam = name === 'auto' ? '' : `&backend=${name}`;
    const t0 = Date.now();
    await page.goto(`${base}/${query}${backendParam}`);
    await page.waitForFunction(
      () => Number(document.body.dataset.frames) >= 1 || document.body.dataset.error,
      { timeout: timeoutMs },
    );
    const wallMs = Date.now() - t0;
    const data = await page.evaluate(() => ({ ...document.body.dataset }));
    if (data.error) throw new Error(`the page reports: ${data.error}`);
    const out = path.join(dist, shots[name]);
    await (await page.$('#cena')).screenshot({ path: out });
    console.log(
      `${name}: backend ${data.backend} (${data.adapter}); first frame at ${data.firstFrameMs} ms ` +
        `after navigation start (${wallMs} ms from goto); screenshot ${path.relative(process.cwd(), out)}`,
    );
    return true;
  } catch (e) {
    console.log(`${name}: FAILED: ${e.message}`);
    for (const line of log.slice(-20)) console.log(`  ${line}`);
    return false;
  } finally {
    await browser.close();
  }
}

if (!fs.existsSync(path.join(dist, 'index.html'))) {
  console.error(`${dist}/index.html is missing: run scripts/build-web.sh first`);
  process.exit(2);
}
const names = process.argv.slice(2).length ? process.argv.slice(2) : ['webgl2', 'webgpu'];
for (const n of names) {
  if (!runs[n]) {
    console.error(`unknown run ${n}: expected webgl2, webgpu or auto`);
    process.exit(2);
  }
}
const server = await serve();
const base = `http://127.0.0.1:${server.address().port}`;
let ok = true;
for (const n of names) ok = (await smoke(base, n)) && ok;
server.close();
process.exit(ok ? 0 : 1);
