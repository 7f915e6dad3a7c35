// Decode timing in Chromium for tools/bench_wasm.sh: the viewer site's wasm decoder on a
// stream, as bench_node.mjs does in Node (feed everything, copy every level out as float32),
// best of RUNS after one warm-up. Prints "bench chromium MS TRIANGLES".
// Usage: node bench_browser.mjs BASE_URL STREAM RUNS
import { launchChromium } from './chromium.mjs';

const [base, stream, runs] = process.argv.slice(2);
const browser = await launchChromium();
try {
  const page = await browser.newPage();
  await page.goto(new URL('index.html', base).href, { waitUntil: 'load' });
  const result = await page.evaluate(async (name, n) => {
    const url = new URL('semiwave-decoder/semiwave_decoder.js', location.href).href;
    const { SemiwaveDecoder, initSemiwave } = await import(url);
    await initSemiwave();
    const bytes = new Uint8Array(await (await fetch(name)).arrayBuffer());
    const decoders = [];
    for (let r = 0; r <= n; ++r) decoders.push(await SemiwaveDecoder.create());
    let ms = Infinity;
    let triangles = 0;
    for (let r = 0; r <= n; ++r) {
      const t0 = performance.now();
      const d = decoders.pop();
      d.feed(bytes);
      triangles = 0;
      for (let k = 0; k < d.levelsReady; ++k) triangles += d.mesh(k).triangleCount;
      d.dispose();
      if (r > 0) ms = Math.min(ms, performance.now() - t0);
    }
    return { ms, triangles };
  }, stream, Number(runs));
  console.log(`bench chromium ${result.ms.toFixed(3)} ${result.triangles}`);
} finally {
  await browser.close();
}
