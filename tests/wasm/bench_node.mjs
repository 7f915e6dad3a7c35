// Decode timings in Node for tools/bench_wasm.sh: the wasm Semiwave decoder on a stream
// (feed everything, copy every level out as float32, as native_decode --bench does) and
// draco3d's decoder (npm, also wasm) on a Draco file (decode, copy positions and indices out,
// as three's DRACOLoader does). Best of RUNS after one warm-up; prints
//   bench node-wasm MS TRIANGLES    and    bench draco3d MS TRIANGLES
// Usage: node bench_node.mjs PACKAGE_DIR STREAM.swv MESH.drc RUNS
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const [packageDir, streamFile, dracoFile, runsArg] = process.argv.slice(2);
const runs = Number(runsArg ?? 10);
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const { SemiwaveDecoder, initSemiwave } =
  await import(pathToFileURL(path.join(packageDir, 'semiwave_decoder.js')).href);
const require = createRequire(path.join(root, 'tools/viewer/package.json'));
const draco3d = require('draco3d');

function best(fn) {
  fn();
  let ms = Infinity;
  let result;
  for (let r = 0; r < runs; ++r) {
    const t0 = performance.now();
    result = fn();
    ms = Math.min(ms, performance.now() - t0);
  }
  return { ms, result };
}

await initSemiwave();
const stream = new Uint8Array(readFileSync(streamFile));
// Instantiation is async, so each run's decoder is made beforehand; creating one is ~1 ms.
const decoders = [];
for (let r = 0; r <= runs; ++r) decoders.push(await SemiwaveDecoder.create());
const semiwave = best(() => {
  const d = decoders.pop();
  d.feed(stream);
  let triangles = 0;
  for (let k = 0; k < d.levelsReady; ++k) triangles += d.mesh(k).triangleCount;
  d.dispose();
  return triangles;
});
console.log(`bench node-wasm ${semiwave.ms.toFixed(3)} ${semiwave.result}`);

const m = await draco3d.createDecoderModule({});
const drc = new Uint8Array(readFileSync(dracoFile));
const draco = best(() => {
  const decoder = new m.Decoder();
  const mesh = new m.Mesh();
  const status = decoder.DecodeArrayToMesh(drc, drc.length, mesh);
  if (!status.ok()) throw new Error(`draco3d: ${status.error_msg()}`);
  const faces = mesh.num_faces();
  const points = mesh.num_points();
  const indexPtr = m._malloc(faces * 12);
  decoder.GetTrianglesUInt32Array(mesh, faces * 12, indexPtr);
  const indices = new Uint32Array(m.HEAPU32.buffer, indexPtr, faces * 3).slice();
  const attribute = decoder.GetAttribute(mesh, decoder.GetAttributeId(mesh, m.POSITION));
  const positionPtr = m._malloc(points * 12);
  decoder.GetAttributeDataArrayForAllPoints(mesh, attribute, m.DT_FLOAT32, points * 12, positionPtr);
  const positions = new Float32Array(m.HEAPF32.buffer, positionPtr, points * 3).slice();
  m._free(indexPtr);
  m._free(positionPtr);
  m.destroy(mesh);
  m.destroy(decoder);
  return indices.length / 3 + positions.length * 0;
});
console.log(`bench draco3d ${draco.ms.toFixed(3)} ${draco.result}`);
