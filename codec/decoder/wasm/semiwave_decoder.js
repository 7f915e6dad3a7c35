// SemiwaveDecoder: the native decoder (codec/decoder, C API semiwave_decoder.h) compiled to
// wasm32-wasi, wrapped for JavaScript. Works in browsers and in Node 20. Each decoder owns
// its own module instance, so a trap in one (a bug, or memory exhausted) cannot leave another
// in a broken state.
import { wasiImports } from './wasi_shim.js';

const STATUS_NAMES = [
  'ok', 'not a stream', 'unsupported version', 'unsupported feature', 'checksum',
  'malformed', 'truncated', 'trailing data', 'limit exceeded', 'base mesh', 'coefficients',
  'invalid argument', 'buffer too small', 'level not ready', 'out of memory', 'internal',
];
const SWV_ERROR_INTERNAL = 15;

/** An error from the decoder: `message` is the C library's message, `status` its code. */
export class SemiwaveError extends Error {
  constructor(message, status) {
    super(message);
    this.name = 'SemiwaveError';
    this.status = status;
    this.statusName = STATUS_NAMES[status] ?? 'unknown';
  }
}

const defaultWasmUrl = new URL('./semiwave_decoder.wasm', import.meta.url);
let defaultModule = null;

async function compileFrom(source) {
  if (source instanceof WebAssembly.Module) return source;
  if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
    return WebAssembly.compile(source);
  }
  const url = new URL(source ?? defaultWasmUrl, typeof location === 'undefined' ? undefined : location.href);
  if (url.protocol === 'file:') {
    const { readFile } = await import('node:fs/promises');
    return WebAssembly.compile(await readFile(url));
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`semiwave: cannot fetch ${url}: HTTP ${response.status}`);
  if (WebAssembly.compileStreaming && response.headers.get('Content-Type') === 'application/wasm') {
    return WebAssembly.compileStreaming(response);
  }
  return WebAssembly.compile(await response.arrayBuffer());
}

/**
 * Compiles the decoder's module once (from `source`: a URL, bytes or a compiled module;
 * default: semiwave_decoder.wasm beside this file). Later calls reuse it.
 */
export function initSemiwave(source) {
  if (source !== undefined) return compileFrom(source);
  defaultModule ??= compileFrom(undefined);
  return defaultModule;
}

export class SemiwaveDecoder {
  /** A new decoder. `options.wasm`: where the module comes from (see initSemiwave);
   *  `options.limits`: {maxStreamBytes, maxChunkBytes, maxVertices, maxFaces, maxLevels}. */
  static async create(options = {}) {
    const module = await initSemiwave(options.wasm);
    const memoryRef = { memory: null };
    const instance = await WebAssembly.instantiate(module, wasiImports(memoryRef));
    memoryRef.memory = instance.exports.memory;
    instance.exports._initialize();
    return new SemiwaveDecoder(instance, options.limits);
  }

  constructor(instance, limits) {
    this._x = instance.exports;
    this._broken = null;
    this._scratch = 0;
    this._scratchSize = 0;
    this._bytesFed = 0;
    let limitsPtr = 0;
    if (limits) {
      limitsPtr = this._x.malloc(24);
      this._x.swv_limits_default(limitsPtr);
      const v = new DataView(this._x.memory.buffer);
      if (limits.maxStreamBytes) v.setBigUint64(limitsPtr, BigInt(limits.maxStreamBytes), true);
      if (limits.maxChunkBytes) v.setUint32(limitsPtr + 8, limits.maxChunkBytes, true);
      if (limits.maxVertices) v.setUint32(limitsPtr + 12, limits.maxVertices, true);
      if (limits.maxFaces) v.setUint32(limitsPtr + 16, limits.maxFaces, true);
      if (limits.maxLevels) v.setUint32(limitsPtr + 20, limits.maxLevels, true);
    }
    this._d = this._x.swv_decoder_create(limitsPtr);
    if (limitsPtr) this._x.free(limitsPtr);
    if (!this._d) throw new SemiwaveError('out of memory', 14);
  }

  /** Appends the next bytes of the stream; decodes every chunk they complete. Returns
   *  levelsReady. Throws SemiwaveError (sticky) on a bad stream. */
  feed(bytes) {
    if (!(bytes instanceof Uint8Array)) throw new TypeError('feed() takes a Uint8Array');
    return this._call(() => {
      if (bytes.length > this._scratchSize) {
        if (this._scratch) this._x.free(this._scratch);
        this._scratchSize = Math.max(bytes.length, 65536);
        this._scratch = this._x.malloc(this._scratchSize);
        if (!this._scratch) throw new SemiwaveError('out of memory', 14);
      }
      new Uint8Array(this._x.memory.buffer, this._scratch, bytes.length).set(bytes);
      this._check(this._x.swv_decoder_feed(this._d, this._scratch, bytes.length));
      this._bytesFed += bytes.length;
      return this._x.swv_decoder_levels_ready(this._d);
    });
  }

  /** Declares the end of input; throws SemiwaveError ('truncated') before the end chunk. */
  finish() {
    this._call(() => this._check(this._x.swv_decoder_finish(this._d)));
  }

  /** Levels 0..levelsReady-1 can be read with mesh(). */
  get levelsReady() { return this._call(() => this._x.swv_decoder_levels_ready(this._d)); }
  /** J + 1 once the header is in, 0 before. */
  get levelCount() { return this._call(() => this._x.swv_decoder_level_count(this._d)); }
  /** True once the end chunk has been read. */
  get complete() { return this._call(() => this._x.swv_decoder_complete(this._d) === 1); }
  /** Bytes accepted by feed() so far. */
  get bytesFed() { return this._bytesFed; }

  /** The header's fields once it is in, else null. */
  get header() {
    return this._call(() => {
      const p = this._x.malloc(80);
      try {
        if (this._x.swv_decoder_header_info(this._d, p) !== 0) return null;
        const v = new DataView(this._x.memory.buffer, p, 80);
        const u = (i) => v.getUint32(4 * i, true);
        const d = (i) => v.getFloat64(32 + 8 * i, true);
        return {
          formatMajor: u(0), formatMinor: u(1), transform: u(2), update: u(3), levels: u(4),
          baseVertexCount: u(5), baseFaceCount: u(6),
          bboxMin: [d(0), d(1), d(2)], bboxMax: [d(3), d(4), d(5)],
        };
      } finally {
        this._x.free(p);
      }
    });
  }

  /** A ready level: {positions (x,y,z per vertex), indices (3 per triangle, CCW),
   *  vertexCount, triangleCount}. `options.double`: Float64Array positions (else Float32). */
  mesh(level, options = {}) {
    return this._copyMesh(level, options, false);
  }

  /** Any level 0..J from the levels ready now, missing coefficients taken as zero. */
  predictedMesh(level, options = {}) {
    return this._copyMesh(level, options, true);
  }

  /** A region stream's index once it is in (else null): {regions: [{firstFace, faceCount,
   *  bboxMin, bboxMax}], chunks: [{offset, size, region, levels}] in stream order,
   *  layersOffset, endOffset} (offsets as Numbers; spec/FORMAT-2.md 4.3). */
  get regionIndex() {
    return this._call(() => {
      const x = this._x;
      const p = x.malloc(32);
      try {
        if (x.swv_decoder_region_index(this._d, p) !== 0) return null;
        let v = new DataView(x.memory.buffer, p, 32);
        const regionCount = v.getUint32(0, true);
        const chunkCount = v.getUint32(4, true);
        const index = {
          layersOffset: Number(v.getBigUint64(8, true)),
          endOffset: Number(v.getBigUint64(16, true)),
          regions: [],
          chunks: [],
        };
        for (let r = 0; r < regionCount; ++r) {
          this._checkCall(x.swv_decoder_region(this._d, r, p));
          v = new DataView(x.memory.buffer, p, 32);
          const f = (i) => v.getFloat32(8 + 4 * i, true);
          index.regions.push({
            firstFace: v.getUint32(0, true), faceCount: v.getUint32(4, true),
            bboxMin: [f(0), f(1), f(2)], bboxMax: [f(3), f(4), f(5)],
          });
        }
        for (let c = 0; c < chunkCount; ++c) {
          this._checkCall(x.swv_decoder_indexed_chunk(this._d, c, p));
          v = new DataView(x.memory.buffer, p, 32);
          index.chunks.push({
            offset: Number(v.getBigUint64(0, true)), size: v.getUint32(8, true),
            region: v.getUint32(12, true), levels: v.getUint32(16, true),
          });
        }
        return index;
      } finally {
        x.free(p);
      }
    });
  }

  /** The next bytes fed are stream byte `offset`: an indexed chunk not yet fed (any order of
   *  regions) or the index's endOffset. Throws SemiwaveError ('invalid argument', not sticky)
   *  otherwise. */
  skipTo(offset) {
    if (!Number.isSafeInteger(offset) || offset < 0) throw new TypeError('offset must be an integer');
    this._call(() => this._checkCall(this._x.swv_decoder_skip_to(this._d, BigInt(offset))));
  }

  /** Every base face at the finest level it has coefficients of, crack-free (the C API's
   *  swv_decoder_adaptive_mesh): what a region client draws. Float32 positions. */
  adaptiveMesh() {
    return this._call(() => this._copyOut(
      (...buffers) => this._x.swv_decoder_adaptive_mesh(this._d, ...buffers), false));
  }

  /** Frees the decoder's memory; the object is unusable afterwards. */
  dispose() {
    if (this._d && !this._broken) {
      this._x.swv_decoder_destroy(this._d);
      if (this._scratch) this._x.free(this._scratch);
    }
    this._d = 0;
    this._broken ??= new SemiwaveError('decoder disposed', 11);
  }

  _copyMesh(level, options, predicted) {
    if (!Number.isInteger(level)) throw new TypeError('level must be an integer');
    return this._call(() => {
      const x = this._x;
      const double = options.double === true;
      const fn = predicted
        ? (double ? x.swv_decoder_predicted_mesh_double : x.swv_decoder_predicted_mesh)
        : (double ? x.swv_decoder_mesh_double : x.swv_decoder_mesh);
      return this._copyOut((...buffers) => fn(this._d, level, ...buffers), double);
    });
  }

  // A mesh out of a C call with swv_decoder_mesh's buffer contract, call(vertices,
  // vertexCapacity, indices, indexCapacity, vertexCountPtr, triangleCountPtr): sizes first.
  _copyOut(call, double) {
    const x = this._x;
    const counts = x.malloc(8);
    let vbuf = 0;
    let ibuf = 0;
    try {
      this._checkCall(call(0, 0, 0, 0, counts, counts + 4));
      const [vertexCount, triangleCount] = new Uint32Array(x.memory.buffer, counts, 2);
      const bytesPerCoordinate = double ? 8 : 4;
      vbuf = x.malloc(Math.max(1, 3 * vertexCount * bytesPerCoordinate));
      ibuf = x.malloc(Math.max(1, 12 * triangleCount));
      if (!vbuf || !ibuf) throw new SemiwaveError('out of memory', 14);
      this._checkCall(call(vbuf, vertexCount, ibuf, 3 * triangleCount, 0, 0));
      const Positions = double ? Float64Array : Float32Array;
      return {
        positions: new Positions(x.memory.buffer, vbuf, 3 * vertexCount).slice(),
        indices: new Uint32Array(x.memory.buffer, ibuf, 3 * triangleCount).slice(),
        vertexCount,
        triangleCount,
      };
    } finally {
      if (vbuf) x.free(vbuf);
      if (ibuf) x.free(ibuf);
      x.free(counts);
    }
  }

  // Runs fn against the instance; a trap marks the decoder broken for good.
  _call(fn) {
    if (this._broken) throw this._broken;
    try {
      return fn();
    } catch (e) {
      if (e instanceof WebAssembly.RuntimeError) {
        this._broken = new SemiwaveError(`internal error (the module trapped: ${e.message})`,
                                         SWV_ERROR_INTERNAL);
        throw this._broken;
      }
      throw e;
    }
  }

  // The stream's sticky error, with the C library's message naming the chunk.
  _check(status) {
    if (status === 0) return;
    throw new SemiwaveError(this._string(this._x.swv_decoder_error_message(this._d)), status);
  }

  // An error of one call (level not ready, ...) that leaves the stream's state alone.
  _checkCall(status) {
    if (status === 0) return;
    const sticky = this._x.swv_decoder_error(this._d);
    if (sticky === status) this._check(status);
    throw new SemiwaveError(this._string(this._x.swv_decoder_error_name(status)), status);
  }

  _string(ptr) {
    const bytes = new Uint8Array(this._x.memory.buffer, ptr);
    return new TextDecoder().decode(bytes.subarray(0, bytes.indexOf(0)));
  }
}
