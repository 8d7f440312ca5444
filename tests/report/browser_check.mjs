// Loads a `tarsus report` folder in headless Chromium (Debian's `chromium`, driven by
// playwright-core from web/node_modules; no browser download) from file:// and checks it
// renders: no console errors, page errors or failed loads; one uPlot canvas per fitness
// plot with ink on it; the WebGL leg viewer draws lit, non-blank pixels (gl.readPixels
// right after a render); every local link (figures/*.svg, runs/*.html, legs/*.stl,
// assets/*) exists; every SVG figure parses in the browser; every run page loads cleanly
// with its own plot and viewer.
//
//   node tests/report/browser_check.mjs REPORT_DIR [--screenshot FILE.png] [--web WEB_DIR]
//
// Prints one JSON object (what was measured) and exits 0 when every check passes, 1
// otherwise (the failed checks are listed under "failures"). CHROMIUM overrides the
// browser (default /usr/bin/chromium).
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args.splice(i, 2)[1] : undefined; };
const screenshot = opt('--screenshot');
const webDir = path.resolve(opt('--web') || path.join(here, '..', '..', 'web'));
const reportDir = args[0] && path.resolve(args[0]);
if (!reportDir || !fs.existsSync(path.join(reportDir, 'index.html'))) {
  console.error('usage: browser_check.mjs REPORT_DIR [--screenshot FILE.png] (REPORT_DIR/index.html missing)');
  process.exit(2);
}
let chromium;
try {
  chromium = createRequire(path.join(webDir, 'package.json'))('playwright-core').chromium;
} catch (e) {
  console.error('playwright-core missing in ' + webDir + '/node_modules: run `npm ci --prefix web` (' + e.message + ')');
  process.exit(2);
}

const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); return ok; };
const result = { report: reportDir, pages: [] };

// Local href/src targets of an HTML file, relative to its folder (anchors and data: skipped).
function localLinks(file) {
  const html = fs.readFileSync(file, 'utf8');
  const out = [];
  for (const m of html.matchAll(/\s(?:href|src)="([^"#]+)(?:#[^"]*)?"/g)) {
    const u = m[1];
    if (/^[a-z]+:/i.test(u)) { out.push({ url: u, external: true }); continue; }
    out.push({ url: u, path: path.resolve(path.dirname(file), decodeURI(u)) });
  }
  return out;
}

// Runs inside the page: what the plots and the viewer drew.
function measurePage() {
  const inked = (c) => {
    const g = c.getContext('2d');
    if (!g || c.width === 0 || c.height === 0) return 0;
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ++n;
    return n / (c.width * c.height);
  };
  const plots = [...document.querySelectorAll('#plots .uplot canvas')].map(inked);
  const out = { plots, viewer: null };
  const v = window.tarsusViewer;
  if (v) {
    v.renderer.render(v.scene, v.camera);  // read back in the same task, before compositing
    const gl = v.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const bg = [250, 250, 250];
    let fg = 0, sum = 0, sum2 = 0;
    const colours = new Set();
    for (let i = 0; i < px.length; i += 4) {
      const lum = 0.299 * px[i] + 0.587 * px[i + 1] + 0.114 * px[i + 2];
      sum += lum; sum2 += lum * lum;
      if (Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]) > 12) {
        ++fg;
        colours.add((px[i] >> 3) << 10 | (px[i + 1] >> 3) << 5 | (px[i + 2] >> 3));
      }
    }
    const n = w * h, mean = sum / n;
    out.viewer = { width: w, height: h, foreground_fraction: fg / n, distinct_colours: colours.size,
                   luminance_sd: Math.sqrt(Math.max(0, sum2 / n - mean * mean)),
                   renderer: gl.getParameter(gl.VERSION), meshes: v.meshes };
  }
  out.webgl_message = !!document.querySelector('#viewer .msg');
  return out;
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // Root in a container: no sandbox. WebGL without a GPU: SwiftShader through ANGLE.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
         '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 1 });
  // Nothing may come from the network: the report is self-contained.
  await context.route(/^(https?|wss?):/, (route) => { failures.push('network request ' + route.request().url()); route.abort(); });

  async function visit(file, expectPlots, expectViewer) {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
    page.on('pageerror', (e) => errors.push('pageerror: ' + e.message));
    page.on('requestfailed', (r) => errors.push('requestfailed: ' + r.url() + ' ' + (r.failure() || {}).errorText));
    await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
    if (expectViewer)
      await page.waitForFunction(() => window.tarsusViewerReady === true || !!document.querySelector('#viewer .msg'),
                                 null, { timeout: 30000 }).catch(() => errors.push('viewer never became ready'));
    const m = await page.evaluate(measurePage);
    const rel = path.relative(reportDir, file);
    const rec = { page: rel, errors, plots: m.plots, viewer: m.viewer };
    result.pages.push(rec);
    check(errors.length === 0, rel + ': ' + errors.join('; '));
    check(m.plots.length === expectPlots, rel + `: ${m.plots.length} uPlot canvases, expected ${expectPlots}`);
    m.plots.forEach((f, i) => check(f > 0.002, rel + `: plot ${i} is blank (${f} of its pixels inked)`));
    if (expectViewer) {
      check(!m.webgl_message, rel + ': the page says WebGL is unavailable');
      if (check(m.viewer !== null, rel + ': no viewer (window.tarsusViewer)')) {
        const v = m.viewer;
        check(v.foreground_fraction > 0.002, rel + `: WebGL canvas blank (${v.foreground_fraction} foreground)`);
        check(v.distinct_colours >= 8, rel + `: WebGL canvas not shaded (${v.distinct_colours} colours)`);
      }
    }
    for (const l of localLinks(file)) {
      if (l.external) { check(false, rel + ': external link ' + l.url); continue; }
      check(fs.existsSync(l.path), rel + ': broken link ' + l.url);
    }
    return page;
  }

  const data = JSON.parse(fs.readFileSync(path.join(reportDir, 'index.html'), 'utf8')
    .match(/<script type="application\/json" id="tarsus-data">([\s\S]*?)<\/script>/)[1]);
  const index = await visit(path.join(reportDir, 'index.html'), data.fitness.length, true);
  if (screenshot) await index.screenshot({ path: screenshot, fullPage: true });
  await index.close();

  // Figures for papers: each must parse as SVG with something drawn.
  const figDir = path.join(reportDir, 'figures');
  const figures = fs.existsSync(figDir) ? fs.readdirSync(figDir).filter((f) => f.endsWith('.svg')).sort() : [];
  check(figures.length > 0, 'no figures/*.svg');
  result.figures = [];
  for (const f of figures) {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(pathToFileURL(path.join(figDir, f)).href);
    const info = await page.evaluate(() => {
      const svg = document.documentElement;
      const box = svg.getBBox ? svg.getBBox() : { width: 0, height: 0 };
      return { root: svg.nodeName, shapes: svg.querySelectorAll('path,polyline,polygon,rect,line,circle').length,
               width: box.width, height: box.height,
               parseError: !!document.querySelector('parsererror') };
    });
    result.figures.push({ file: f, ...info });
    check(info.root === 'svg' && !info.parseError, `figures/${f}: not a valid SVG document`);
    check(info.shapes > 3 && info.width > 50, `figures/${f}: nothing drawn`);
    check(errors.length === 0, `figures/${f}: ${errors.join('; ')}`);
    await page.close();
  }

  // One page per run, each with its own plot and viewer.
  const runDir = path.join(reportDir, 'runs');
  const runs = fs.existsSync(runDir) ? fs.readdirSync(runDir).filter((f) => f.endsWith('.html')).sort() : [];
  check(runs.length === data.legs.length, `${runs.length} run pages for ${data.legs.length} repeats`);
  for (const f of runs) await (await visit(path.join(runDir, f), 1, true)).close();
} finally {
  await browser.close();
}
result.failures = failures;
result.ok = failures.length === 0;
console.log(JSON.stringify(result, null, 1));
process.exit(result.ok ? 0 : 1);
