// The WebAssembly decoder against the native one, in Node (node --test).
//   SEMIWAVE_WASM_PACKAGE  the built npm package (tools/build_wasm.sh; default build-wasm/...)
//   SEMIWAVE_NATIVE_DECODE native_decode (tools/examples/native_decode.c): when set, every
//                          golden stream, its corruptions and SEMIWAVE_EXTRA_STREAMS are
//                          compared with the native decoder's hashes and messages.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const packageDir = process.env.SEMIWAVE_WASM_PACKAGE ?? path.join(root, 'build-wasm/npm/semiwave-decoder');
const { SemiwaveDecoder, SemiwaveError } =
  await import(pathToFileURL(path.join(packageDir, 'semiwave_decoder.js')).href);
const nativeDecode = process.env.SEMIWAVE_NATIVE_DECODE;
const goldenDir = path.join(root, 'tests/codec/decoder/golden');
const extraStreams = (process.env.SEMIWAVE_EXTRA_STREAMS ?? '').split(':').filter(Boolean);

// The golden manifest: name -> [{level, vertices, triangles, hash}].
const manifest = new Map();
for (const line of readFileSync(path.join(goldenDir, 'manifest.txt'), 'utf8').split('\n')) {
  if (!line.trim() || line.startsWith('#')) continue;
  const [name, level, vertices, triangles, hash] = line.trim().split(/\s+/);
  if (!manifest.has(name)) manifest.set(name, []);
  manifest.get(name).push({ level: +level, vertices: +vertices, triangles: +triangles, hash });
}
const golden = (name) => new Uint8Array(readFileSync(path.join(goldenDir, `${name}.swv`)));

function fnv1a(bytes, h = 0xcbf29ce484222325n) {
  let lo = Number(h & 0xffffffffn);
  let hi = Number(h >> 32n);
  for (let i = 0; i < bytes.length; ++i) {
    lo = (lo ^ bytes[i]) >>> 0;
    // (hi:lo) * 0x100000001b3 mod 2^64, in 32-bit halves.
    const loMul = lo * 0x1b3;
    const carry = Math.floor(loMul / 0x100000000);
    const newLo = loMul >>> 0;
    hi = (Math.imul(hi, 0x1b3) + Math.imul(lo, 0x100) + carry) >>> 0;
    lo = newLo;
  }
  return (BigInt(hi) << 32n) | BigInt(lo);
}
const bytesOf = (a) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
export function meshHash(mesh) {
  return fnv1a(bytesOf(mesh.indices), fnv1a(bytesOf(mesh.positions))).toString(16).padStart(16, '0');
}

// What the wasm decoder says about a stream, in native_decode's format.
async function wasmReport(bytes, pieceBytes = bytes.length) {
  const d = await SemiwaveDecoder.create();
  const lines = [];
  let status = 0;
  let message = '';
  try {
    for (let i = 0; i < bytes.length; i += pieceBytes) d.feed(bytes.subarray(i, i + pieceBytes));
    d.finish();
  } catch (e) {
    if (!(e instanceof SemiwaveError)) throw e;
    status = e.status;
    message = e.message;
  }
  for (let k = 0; k < d.levelsReady; ++k) {
    const m32 = d.mesh(k);
    const m64 = d.mesh(k, { double: true });
    lines.push(`level ${k} ${m32.vertexCount} ${m32.triangleCount} ${meshHash(m32)} ${meshHash(m64)}`);
  }
  lines.push(`status ${status} ${message}`);
  d.dispose();
  return lines;
}

function nativeReports(files) {
  const out = execFileSync(nativeDecode, files, { encoding: 'utf8', maxBuffer: 1 << 26 });
  const reports = [];
  for (const line of out.split('\n')) {
    if (line.startsWith('file ')) reports.push([]);
    else if (line) reports[reports.length - 1].push(line);
  }
  return reports;
}

test('every golden stream decodes bit-identically to the manifest (float64 hashes)', async () => {
  for (const [name, levels] of manifest) {
    const d = await SemiwaveDecoder.create();
    assert.equal(d.feed(golden(name)), levels.length, name);
    d.finish();
    assert.ok(d.complete);
    for (const l of levels) {
      const m = d.mesh(l.level, { double: true });
      assert.equal(m.vertexCount, l.vertices, `${name} level ${l.level}`);
      assert.equal(m.triangleCount, l.triangles, `${name} level ${l.level}`);
      assert.equal(meshHash(m), l.hash, `${name} level ${l.level}`);
    }
    d.dispose();
  }
});

test('byte-by-byte feeding gives the same levels, each as soon as it is complete', async () => {
  for (const name of manifest.keys()) {
    const bytes = golden(name);
    const whole = await wasmReport(bytes);
    assert.deepEqual(await wasmReport(bytes, 1), whole, name);
    assert.deepEqual(await wasmReport(bytes, 7), whole, name);
  }
});

test('every prefix: levels never go back, finish() throws "truncated", ready levels exact', async () => {
  const name = 'ico_loop_j3';
  const bytes = golden(name);
  const expected = manifest.get(name);
  const d = await SemiwaveDecoder.create();
  let ready = 0;
  const readyAt = [];
  for (let n = 0; n < bytes.length; ++n) {
    const now = d.feed(bytes.subarray(n, n + 1));
    assert.ok(now >= ready);
    if (now > ready) readyAt.push(n + 1);
    ready = now;
  }
  assert.equal(readyAt.length, expected.length);
  for (const cut of [0, 5, readyAt[0] - 1, readyAt[0], readyAt[1] + 3, bytes.length - 1]) {
    const p = await SemiwaveDecoder.create();
    p.feed(bytes.subarray(0, cut));
    const levels = p.levelsReady;
    assert.throws(() => p.finish(), (e) => e instanceof SemiwaveError && e.statusName === 'truncated'
      && /truncated|end chunk/i.test(e.message), `cut ${cut}`);
    for (let k = 0; k < levels; ++k) assert.equal(meshHash(p.mesh(k, { double: true })), expected[k].hash);
    assert.throws(() => p.mesh(levels, {}), (e) => e.statusName === 'level not ready' || e.statusName === 'truncated');
    p.dispose();
  }
});

test('predicted meshes: ready levels exact, finest level has the finest counts', async () => {
  const name = 'ico_loop_j3';
  const expected = manifest.get(name);
  const bytes = golden(name);
  const d = await SemiwaveDecoder.create();
  assert.throws(() => d.predictedMesh(3), (e) => e instanceof SemiwaveError && e.statusName === 'level not ready');
  let n = 0;
  while (d.levelsReady === 0) d.feed(bytes.subarray(n, ++n));
  const finest = expected[expected.length - 1];
  const p = d.predictedMesh(3, { double: true });
  assert.equal(p.vertexCount, finest.vertices);
  assert.equal(p.triangleCount, finest.triangles);
  assert.ok(p.positions.every(Number.isFinite));
  assert.equal(meshHash(d.predictedMesh(0, { double: true })), expected[0].hash);
  assert.throws(() => d.predictedMesh(4), (e) => e.statusName === 'level not ready');
  d.dispose();
});

test('region stream: the index, regions fed in any order, the adaptive mesh (ico_regions_j3)', async () => {
  const bytes = golden('ico_regions_j3');
  const whole = await SemiwaveDecoder.create();
  whole.feed(bytes);
  whole.finish();
  const d = await SemiwaveDecoder.create();
  assert.equal(d.regionIndex, null);
  // Up to the index, a chunk at a time by its framing (type u32, length u32, payload, CRC).
  let pos = 8;
  d.feed(bytes.subarray(0, pos));
  while (d.regionIndex === null) {
    const length = new DataView(bytes.buffer, bytes.byteOffset + pos + 4, 4).getUint32(0, true);
    d.feed(bytes.subarray(pos, pos + 12 + length));
    pos += 12 + length;
  }
  const index = d.regionIndex;
  assert.equal(index.regions.length, 4);
  assert.equal(index.layersOffset, pos);
  assert.equal(index.regions.reduce((n, r) => n + r.faceCount, 0), 80);
  assert.equal(index.chunks.reduce((n, c) => n + c.size, pos), index.endOffset);
  for (const c of index.chunks) assert.ok(c.levels > 0 && c.levels < 16 && (c.levels & 1) === 0);
  const feedRegion = (r) => {
    for (const c of index.chunks.filter((c) => c.region === r)) {
      d.skipTo(c.offset);
      d.feed(bytes.subarray(c.offset, c.offset + c.size));
    }
  };
  const base = d.adaptiveMesh();
  assert.equal(base.triangleCount, 80);
  feedRegion(2);  // the region on screen first
  const first = d.adaptiveMesh();
  assert.ok(first.triangleCount > 20 * 64 && first.triangleCount < 2 * 20 * 64);
  // A chunk fed already: 'invalid argument', not sticky.
  const fed = index.chunks.find((c) => c.region === 2);
  assert.throws(() => d.skipTo(fed.offset), (e) => e.statusName === 'invalid argument');
  for (const r of [3, 0, 1]) feedRegion(r);  // the others, skipping back
  d.skipTo(index.endOffset);
  d.feed(bytes.subarray(index.endOffset));
  d.finish();
  assert.ok(d.complete);
  assert.equal(meshHash(d.mesh(3, { double: true })), meshHash(whole.mesh(3, { double: true })));
  assert.equal(d.adaptiveMesh().triangleCount, 80 * 64);
  d.dispose();
  whole.dispose();
});

test('corrupt bytes throw SemiwaveError with the message naming the chunk; errors are sticky', async () => {
  const bytes = golden('ico_loop_j3').slice();
  bytes[200] ^= 0x40;  // inside the BASE chunk
  const d = await SemiwaveDecoder.create();
  let error;
  try { d.feed(bytes); } catch (e) { error = e; }
  assert.ok(error instanceof SemiwaveError, String(error));
  assert.match(error.message, /chunk #\d+ '[A-Z]{4}'.* at byte \d+: /);
  assert.equal(error.statusName, 'checksum');
  assert.throws(() => d.feed(new Uint8Array(4)), (e) => e.message === error.message);
  assert.throws(() => d.feed('not bytes'), TypeError);
  d.dispose();
  const junk = await SemiwaveDecoder.create();
  assert.throws(() => junk.feed(new TextEncoder().encode('PLY? no, just text')),
    (e) => e instanceof SemiwaveError && e.statusName === 'not a stream');
});

test('random and mutated bytes never crash or hang: only SemiwaveError', async () => {
  let seed = 12345;
  const random = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32);
  const base = golden('ico_layouts_j3');
  for (let i = 0; i < 300; ++i) {
    const bytes = base.slice();
    const flips = 1 + Math.floor(random() * 4);
    for (let f = 0; f < flips; ++f) bytes[Math.floor(random() * bytes.length)] = Math.floor(random() * 256);
    const d = await SemiwaveDecoder.create({ limits: { maxVertices: 1 << 16, maxFaces: 1 << 17 } });
    try {
      d.feed(bytes);
      d.finish();
    } catch (e) {
      assert.ok(e instanceof SemiwaveError, String(e));
      assert.ok(e.message.length > 0);
    }
    d.dispose();
  }
});

test('the limits reach the C library: a stream over max_vertices is refused', async () => {
  const d = await SemiwaveDecoder.create({ limits: { maxVertices: 100 } });
  assert.throws(() => d.feed(golden('ico_loop_j3')), (e) => e.statusName === 'limit exceeded');
});

test('same hashes and messages as the native decoder (golden, corrupted, extra streams)',
  { skip: nativeDecode ? false : 'SEMIWAVE_NATIVE_DECODE not set' }, async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'semiwave-wasm-'));
    const files = [...manifest.keys()].map((n) => path.join(goldenDir, `${n}.swv`));
    const base = golden('ico_butterfly_normal_crease_j3');
    for (const offset of [3, 20, 170, 300, 600, base.length - 5]) {
      const bad = base.slice();
      bad[offset] ^= 0x11;
      const file = path.join(dir, `flip_${offset}.swv`);
      writeFileSync(file, bad);
      files.push(file);
    }
    for (const cut of [9, 400]) {
      const file = path.join(dir, `cut_${cut}.swv`);
      writeFileSync(file, base.subarray(0, cut));
      files.push(file);
    }
    files.push(...extraStreams);
    const native = nativeReports(files);
    for (let i = 0; i < files.length; ++i) {
      const bytes = new Uint8Array(readFileSync(files[i]));
      assert.deepEqual(await wasmReport(bytes, 4096), native[i], files[i]);
    }
  });
