// The viewer page in headless Chromium (WebGL 2 through SwiftShader), driven by
// puppeteer-core: streams a .swv through the throttle and checks what the page shows against
// the native decoder. Run by tools/viewer_test.sh, which builds and serves everything.
//   node tests/viewer/browser_test.mjs --base URL --stream NAME --native FILE --out DIR
//        [--bad NAME=NATIVE_REPORT,...]
// --native: native_decode's report of the stream (level counts and hashes).
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { launchChromium } from './chromium.mjs';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].slice(2)] = process.argv[i + 1];
const outDir = path.resolve(args.out);
mkdirSync(outDir, { recursive: true });

// native_decode's report: levels [{vertices, triangles, hash32, hash64}] and the status line.
function nativeReport(file) {
  const levels = [];
  let status = null;
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    const f = line.split(' ');
    if (f[0] === 'level') levels.push({ vertices: +f[2], triangles: +f[3], hash32: f[4], hash64: f[5] });
    if (f[0] === 'status') status = { code: +f[1], message: f.slice(2).join(' ') };
  }
  return { levels, status };
}
const native = nativeReport(args.native);
const finest = native.levels.length - 1;

let passed = 0;
let failed = 0;
function check(ok, what, detail = '') {
  if (ok) ++passed;
  else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ` (${detail})` : ''}`);
}

const browser = await launchChromium();

async function openPage(query, consoleErrors) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1024, height: 768 });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  await page.goto(new URL(`index.html${query}`, args.base).href, { waitUntil: 'load' });
  return page;
}

const viewer = (page) => page.evaluate(() => window.semiwaveViewer);
async function waitFor(page, predicate, arg, timeout = 60000) {
  await page.waitForFunction(predicate, { timeout, polling: 20 }, arg);
}
// Two animation frames: the swapped-in geometry has been rendered.
const rendered = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
async function screenshot(page, name) {
  await rendered(page);
  const file = path.join(outDir, name);
  await page.screenshot({ path: file });
  return readFileSync(file);
}

function checkLevels(levels, label) {
  const decoded = levels.filter((l) => !l.predicted);
  check(decoded.length === native.levels.length, `${label}: every level shown`,
    `${decoded.length} of ${native.levels.length}`);
  for (const l of decoded) {
    const want = native.levels[l.level];
    check(want && l.triangleCount === want.triangles && l.vertexCount === want.vertices,
      `${label}: level ${l.level} has ${l.triangleCount} triangles`, `native ${want?.triangles}`);
  }
}

try {
  // 1. Step through the levels at 256 kbit/s, with screenshots: empty, base, mid, end.
  {
    const errors = [];
    const page = await openPage('', errors);
    const empty = await screenshot(page, 'viewer_empty.png');
    await page.goto(new URL(`index.html?url=${args.stream}&throttle=256&step=1`, args.base).href);
    const shots = {};
    const mid = Math.ceil(finest / 2);
    for (let k = 0; k <= finest; ++k) {
      await waitFor(page, (n) => window.semiwaveViewer.levels.length > n || window.semiwaveViewer.error, k);
      const v = await viewer(page);
      if (v.error) break;
      if (k === 0) {
        const share = v.levels[0].bytesReceived / v.levels[0].bytesTotal;
        check(share <= 0.02, 'base mesh drawn after at most 2 % of the bytes',
          `${v.levels[0].bytesReceived} of ${v.levels[0].bytesTotal} bytes, ${(100 * share).toFixed(2)} %`);
        shots.base = await screenshot(page, 'viewer_1_base.png');
      }
      if (k === mid) shots.mid = await screenshot(page, `viewer_2_level${mid}.png`);
      await page.evaluate(() => window.semiwaveViewer.resume());
    }
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    shots.end = await screenshot(page, `viewer_3_level${finest}.png`);
    check(!v.error, 'stepped stream: no error', v.error ?? '');
    checkLevels(v.levels, 'stepped');
    check(v.finalHash === native.levels[finest].hash32, 'final vertex positions hash equal to the native decoder\'s',
      `${v.finalHash} vs ${native.levels[finest].hash32}`);
    check(!shots.base.equals(empty), 'base-mesh screenshot differs from the empty page');
    check(!shots.base.equals(shots.mid), 'base and mid-stream screenshots differ');
    check(!shots.mid.equals(shots.end), 'mid-stream and final screenshots differ');
    check(errors.length === 0, 'stepped stream: no console errors', errors.join(' | '));
    await page.close();
  }

  // 2. Free-running at 256 kbit/s: the throttle holds, levels arrive in order.
  {
    const errors = [];
    const page = await openPage(`?url=${args.stream}&throttle=256`, errors);
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    check(!v.error, 'throttled stream: no error', v.error ?? '');
    checkLevels(v.levels, 'throttled');
    const last = v.levels[v.levels.length - 1];
    const linkMs = (last.bytesTotal * 8) / 256;
    check(last.elapsedMs >= 0.9 * linkMs, 'throttle: the stream took the link time',
      `${last.elapsedMs.toFixed(0)} ms for ${last.bytesTotal} bytes, link ${linkMs.toFixed(0)} ms`);
    check(v.finalHash === native.levels[finest].hash32, 'throttled: final hash equals native');
    check(errors.length === 0, 'throttled stream: no console errors', errors.join(' | '));
    writeFileSync(path.join(outDir, 'levels_256kbit.json'), JSON.stringify(v.levels, null, 1));
    console.log('levels at 256 kbit/s (level, triangles, bytes, ms):',
      v.levels.map((l) => `${l.level}:${l.triangleCount}:${l.bytesReceived}:${l.elapsedMs.toFixed(0)}`).join(' '));
    await page.close();
  }

  // 3. Prediction: after each level, the finest level predicted from it.
  {
    const errors = [];
    const page = await openPage(`?url=${args.stream}&throttle=0&predict=1`, errors);
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    const predicted = v.levels.filter((l) => l.predicted);
    check(!v.error && predicted.length === finest, 'predict: one finest-level prediction per level below J',
      `${predicted.length}`);
    check(predicted.every((l) => l.level === finest && l.triangleCount === native.levels[finest].triangles),
      'predict: predictions have the finest level\'s triangles');
    check(v.finalHash === native.levels[finest].hash32, 'predict: final hash equals native');
    check(errors.length === 0, 'predict: no console errors', errors.join(' | '));
    await page.close();
  }

  // 4. Drag and drop: the same stream as a dropped File (File.stream()).
  {
    const errors = [];
    const page = await openPage('?throttle=0', errors);
    await page.evaluate(async (name) => {
      const bytes = await (await fetch(name)).arrayBuffer();
      const data = new DataTransfer();
      data.items.add(new File([bytes], name));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, cancelable: true }));
    }, args.stream);
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    check(!v.error && v.finalHash === native.levels[finest].hash32, 'dropped file: decoded, final hash equals native');
    check(errors.length === 0, 'dropped file: no console errors', errors.join(' | '));
    await page.close();
  }

  // 5. Damaged streams (NAME=NATIVE_REPORT,...): the page keeps the levels before the damage
  //    and shows the C library's message, as the native decoder says.
  for (const item of (args.bad ?? '').split(',').filter(Boolean)) {
    const [name, report] = item.split('=');
    const errors = [];
    const want = nativeReport(report);
    const page = await openPage(`?url=${name}&throttle=0`, errors);
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    check(v.error === want.status.message, `${name}: the native decoder's message`,
      `"${v.error}" vs "${want.status.message}"`);
    check(v.levels.length === want.levels.length, `${name}: the levels before the damage are shown`,
      `${v.levels.length} of ${want.levels.length}`);
    await page.close();
  }

  // 6. A region stream (--regions NAME=NATIVE_REPORT) fetched by range, close up: the regions
  //    in view are refined first, from part of the bytes, then the rest, to the native
  //    decoder's finest level.
  if (args.regions) {
    const [name, report] = args.regions.split('=');
    const want = nativeReport(report);
    const errors = [];
    const page = await openPage(`?url=${name}&regions=1&zoom=3&focus=0.5,0.95,0.05&throttle=2048&step=1`, errors);
    const shots = {};
    const resume = () => page.evaluate(() => window.semiwaveViewer.resume());
    await waitFor(page, () => window.semiwaveViewer.phases.length >= 1);
    shots.base = await screenshot(page, 'viewer_regions_base.png');
    await resume();
    await waitFor(page, () => window.semiwaveViewer.phases.length >= 2 || window.semiwaveViewer.error);
    shots.visible = await screenshot(page, 'viewer_regions_visible.png');
    await resume();
    await waitFor(page, () => window.semiwaveViewer.phases.length >= 3 || window.semiwaveViewer.error);
    await resume();
    await waitFor(page, () => window.semiwaveViewer.done);
    const v = await viewer(page);
    check(!v.error, 'regions: no error', v.error ?? '');
    const phases = v.phases.map((p) => p.phase).join(',');
    check(phases === 'base,visible,all', 'regions: base, then the regions in view, then all', phases);
    const seen = [...v.visibleRegions].sort((a, b) => a - b);
    const all = v.phases.at(-1)?.regions ?? [];
    check(seen.length > 0 && seen.length < all.length, 'regions: the close-up sees some regions, not all',
      `${seen.length} of ${all.length}`);
    const visible = v.phases[1] ?? {};
    check(JSON.stringify(visible.regions) === JSON.stringify(seen), 'regions: the ones in view refined first',
      `${visible.regions} vs ${seen}`);
    check(visible.bytesReceived < 0.9 * visible.bytesTotal, 'regions: in view from part of the stream',
      `${visible.bytesReceived} of ${visible.bytesTotal} bytes, ${visible.requests} requests`);
    check(v.phases[0].triangleCount < visible.triangleCount && visible.triangleCount < v.phases[2].triangleCount,
      'regions: the adaptive mesh grows', v.phases.map((p) => p.triangleCount).join(' < '));
    check(v.phases[2].bytesReceived === v.phases[2].bytesTotal, 'regions: every byte fetched once in the end',
      `${v.phases[2].bytesReceived} of ${v.phases[2].bytesTotal}`);
    check(v.finalHash === want.levels.at(-1).hash32, 'regions: final hash equals native');
    check(!shots.base.equals(shots.visible), 'regions: base and in-view screenshots differ');
    check(errors.length === 0, 'regions: no console errors', errors.join(' | '));
    await page.close();
  }
} catch (e) {
  check(false, 'browser test ran to the end', String(e?.stack ?? e));
} finally {
  await browser.close();
}
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
