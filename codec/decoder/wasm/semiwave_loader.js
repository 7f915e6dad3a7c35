// SemiwaveLoader: a three.js loader that streams a .swv (fetch + ReadableStream) and hands
// out a BufferGeometry (positions, indices, vertex normals) for every level as it completes,
// and optionally the finest level predicted from it, before the whole stream is in.
import { BufferAttribute, BufferGeometry, Loader } from 'three';
import { SemiwaveDecoder } from './semiwave_decoder.js';

// Bytes handed to the decoder at a time: levels are noticed within this many bytes.
const PIECE_BYTES = 64;
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// three.js loaders report a ProgressEvent; Node has none, so a look-alike there.
function progressEvent(loaded, total) {
  const init = { loaded, total, lengthComputable: total > 0 };
  return typeof ProgressEvent === 'function' ? new ProgressEvent('progress', init) : init;
}

/** A BufferGeometry from a decoded mesh ({positions, indices}). */
export function geometryFromMesh(mesh) {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
  geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  geometry.computeVertexNormals();
  geometry.computeBoundingSphere();
  return geometry;
}

export class SemiwaveLoader extends Loader {
  constructor(manager) {
    super(manager);
    this.predict = false;
    this.throttleBitsPerSecond = 0;
    this.wasm = undefined;
    this.onLevel = null;
  }

  /** When on, each decoded level below J is followed by level J predicted from it. */
  setPredict(predict) {
    this.predict = predict;
    return this;
  }

  /** Simulates a slow link: the body is fed no faster than this (0: as fast as it comes). */
  setThrottle(bitsPerSecond) {
    this.throttleBitsPerSecond = bitsPerSecond;
    return this;
  }

  /** Where the decoder's .wasm comes from (default: beside semiwave_decoder.js). */
  setWasm(source) {
    this.wasm = source;
    return this;
  }

  /**
   * three.js convention: onLoad(geometry of the last level), onProgress(ProgressEvent:
   * loaded, total, lengthComputable), onError(error). onLevel(event) (or this.onLevel) fires for every
   * new level: {level, predicted, geometry, vertexCount, triangleCount, bytesReceived,
   * bytesTotal, levelCount, decodeMs, elapsedMs, mesh}. If onLevel returns a promise, the
   * stream waits for it (a viewer's "pause at each level"); elapsedMs leaves the wait out.
   */
  load(url, onLoad, onProgress, onError, onLevel) {
    const fullUrl = this.manager.resolveURL(this.path + url);
    this.manager.itemStart(fullUrl);
    const headers = new Headers(this.requestHeader);
    fetch(fullUrl, { headers, credentials: this.withCredentials ? 'include' : 'same-origin' })
      .then((response) => {
        if (!response.ok || !response.body) {
          throw new Error(`SemiwaveLoader: ${fullUrl}: HTTP ${response.status} ${response.statusText}`);
        }
        const total = Number(response.headers.get('Content-Length')) || 0;
        return this.loadStream(response.body, { total, onProgress, onLevel });
      })
      .then((geometry) => {
        if (onLoad) onLoad(geometry);
        this.manager.itemEnd(fullUrl);
      })
      .catch((error) => {
        if (onError) onError(error);
        else console.error(error);
        this.manager.itemError(fullUrl);
        this.manager.itemEnd(fullUrl);
      });
  }

  /** Streams any ReadableStream of bytes (a fetch body, File.stream()); resolves to the
   *  finest level's geometry. Rejects with SemiwaveError on a bad or truncated stream. */
  async loadStream(stream, { total = 0, onProgress, onLevel } = {}) {
    onLevel ??= this.onLevel;
    const decoder = await SemiwaveDecoder.create({ wasm: this.wasm });
    const start = performance.now();
    const reader = stream.getReader();
    let shown = 0;
    let last = null;
    let received = 0;
    let predictedAfter = 0;  // the number of ready levels the last prediction came from
    let pausedMs = 0;  // time spent waiting for onLevel's promises: not link time
    const emit = async (level, predicted, decodeMs) => {
      const t0 = performance.now();
      const mesh = predicted ? decoder.predictedMesh(level) : decoder.mesh(level);
      const geometry = geometryFromMesh(mesh);
      const event = {
        level, predicted, geometry, mesh,
        vertexCount: mesh.vertexCount, triangleCount: mesh.triangleCount,
        bytesReceived: received, bytesTotal: total, levelCount: decoder.levelCount,
        decodeMs: decodeMs + (performance.now() - t0),
        elapsedMs: performance.now() - start - pausedMs,
      };
      if (!predicted) last = geometry;
      const wait = onLevel ? onLevel(event) : undefined;
      if (wait && typeof wait.then === 'function') {
        const t1 = performance.now();
        await wait;
        pausedMs += performance.now() - t1;
      }
    };
    try {
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        for (let offset = 0; offset < value.length; offset += PIECE_BYTES) {
          const piece = value.subarray(offset, offset + PIECE_BYTES);
          await this._pace(start + pausedMs, received + piece.length);
          const t0 = performance.now();
          const ready = decoder.feed(piece);
          const feedMs = performance.now() - t0;
          received += piece.length;
          while (shown < ready) await emit(shown++, false, feedMs);
          const finest = decoder.levelCount - 1;
          if (this.predict && shown > predictedAfter && shown - 1 < finest) {
            predictedAfter = shown;
            await emit(finest, true, 0);
          }
        }
        if (onProgress) onProgress(progressEvent(received, total));
      }
      decoder.finish();
      return last;
    } catch (error) {
      reader.cancel().catch(() => {});
      throw error;
    } finally {
      decoder.dispose();
    }
  }

  /**
   * A region stream (`semiwave encode --format 2 --regions R`) fetched by HTTP range, what is
   * on screen first: the stream up to its region index, then the chunks of the regions
   * `visible(region)` accepts (region: {index, firstFace, faceCount, bboxMin, bboxMax}; called
   * after the base mesh's onRefine, so a viewer can frame its camera there), with their halo's
   * coarser levels (the neighbours sharing a base vertex, all but their finest level: the full
   * stream's quality there to 0.1 dB), then every other chunk, then the end. Each chunk is
   * fetched and decoded once. onRefine(event) fires after the base, the visible regions and
   * the rest: {phase: 'base' | 'visible' | 'all', geometry (the adaptive mesh: every base face
   * at the finest level it has; the whole finest level at the end), mesh, regions (indices
   * refined so far), bytesReceived, bytesTotal, requests, triangleCount, elapsedMs}; a promise
   * it returns is waited for. `fetchRange(begin, end)` (default: fetch with a Range header)
   * resolves to the bytes [begin, end). Resolves to the final geometry.
   */
  async loadRegions(url, { visible = () => true, onRefine, fetchRange } = {}) {
    const fullUrl = this.manager.resolveURL(this.path + url);
    let requests = 0;
    let received = 0;
    fetchRange ??= async (begin, end) => {
      const headers = new Headers(this.requestHeader);
      headers.set('Range', `bytes=${begin}-${end - 1}`);
      const response = await fetch(fullUrl, { headers, credentials: this.withCredentials ? 'include' : 'same-origin' });
      if (response.status === 416) return new Uint8Array(0);
      if (!response.ok) throw new Error(`SemiwaveLoader: ${fullUrl}: HTTP ${response.status} ${response.statusText}`);
      const bytes = new Uint8Array(await response.arrayBuffer());
      // A server without ranges sends the whole file (200): cut it here.
      return response.status === 206 ? bytes : bytes.subarray(begin, end);
    };
    const get = async (begin, end) => {
      ++requests;
      const bytes = await fetchRange(begin, end);
      received += bytes.length;
      await this._pace(start, received);
      return bytes;
    };
    const start = performance.now();
    const decoder = await SemiwaveDecoder.create({ wasm: this.wasm });
    try {
      // Up to the end of the index, whole chunks by their framing (type, length, payload, CRC):
      // a block at a time, doubling (header, base and index take 1 to 3 KB at R = 8 on the
      // dev meshes: one or two requests).
      let prefix = await get(0, 2048);
      const more = async (needed) => {
        if (needed <= prefix.length) return true;
        const next = await get(prefix.length, Math.max(needed, 2 * prefix.length));
        const joined = new Uint8Array(prefix.length + next.length);
        joined.set(prefix);
        joined.set(next, prefix.length);
        prefix = joined;
        return needed <= prefix.length;
      };
      if (!(await more(8))) throw new Error('SemiwaveLoader: not a Semiwave stream (too short)');
      decoder.feed(prefix.subarray(0, 8));
      let pos = 8;
      while (decoder.regionIndex === null) {
        if (decoder.levelsReady > 0 && this._typeAt(prefix, pos) !== 'rIDX') {
          throw new Error('SemiwaveLoader: no region index after the base mesh (encode with --format 2 --regions N)');
        }
        if (!(await more(pos + 8))) throw new Error('SemiwaveLoader: stream ends before its region index');
        const end = pos + 12 + new DataView(prefix.buffer, prefix.byteOffset + pos + 4, 4).getUint32(0, true);
        if (!(await more(end))) throw new Error('SemiwaveLoader: stream ends before its region index');
        decoder.feed(prefix.subarray(pos, end));
        pos = end;
      }
      const index = decoder.regionIndex;
      const total = index.endOffset + 12;
      const refined = new Set();
      const emit = async (phase) => {
        const complete = decoder.complete;
        const mesh = complete ? decoder.mesh(decoder.levelsReady - 1) : decoder.adaptiveMesh();
        const event = {
          phase, geometry: geometryFromMesh(mesh), mesh, regions: [...refined].sort((a, b) => a - b),
          bytesReceived: received, bytesTotal: total, requests, triangleCount: mesh.triangleCount,
          elapsedMs: performance.now() - start,
        };
        const wait = onRefine ? onRefine(event) : undefined;
        if (wait && typeof wait.then === 'function') await wait;
        return event;
      };
      // Bytes [begin, end): what the prefix holds of them, the rest fetched (each byte once).
      const bytesFor = async (begin, end) => {
        if (end <= prefix.length) return prefix.subarray(begin, end);
        if (begin >= prefix.length) return get(begin, end);
        const rest = await get(prefix.length, end);
        const joined = new Uint8Array(end - begin);
        joined.set(prefix.subarray(begin));
        joined.set(rest, prefix.length - begin);
        return joined;
      };
      // Runs of adjacent chunks, one request each.
      const fed = new Set();
      const feedChunks = async (list) => {
        list.sort((a, b) => a.offset - b.offset);
        for (let i = 0; i < list.length;) {
          let j = i + 1;
          while (j < list.length && list[j].offset === list[j - 1].offset + list[j - 1].size) ++j;
          const begin = list[i].offset;
          const end = list[j - 1].offset + list[j - 1].size;
          const bytes = await bytesFor(begin, end);
          for (let k = i; k < j; ++k) {
            const c = list[k];
            decoder.skipTo(c.offset);
            decoder.feed(bytes.subarray(c.offset - begin, c.offset - begin + c.size));
            fed.add(c.offset);
          }
          i = j;
        }
      };
      let last = await emit('base');
      const regions = index.regions.map((r, i) => ({ index: i, ...r }));
      const shown = regions.filter((r) => visible(r)).map((r) => r.index);
      // The halo: regions sharing a base vertex with the visible ones, their levels but the
      // finest; a level's planes in order, so once a chunk is left out, so are the later
      // chunks of that region refining any of its levels.
      const base = decoder.mesh(0);
      const near = new Set();
      const facesOf = (r) => base.indices.subarray(3 * regions[r].firstFace, 3 * (regions[r].firstFace + regions[r].faceCount));
      for (const r of shown) for (const v of facesOf(r)) near.add(v);
      const halo = new Set(regions.filter((r) => !shown.includes(r.index) && facesOf(r.index).some((v) => near.has(v))).map((r) => r.index));
      const coarser = (1 << (decoder.levelCount - 1)) - 2;  // levels 1 .. J-1
      const stopped = new Map();
      const first = index.chunks.filter((c) => {
        if (shown.includes(c.region)) return true;
        if (!halo.has(c.region)) return false;
        const s = stopped.get(c.region) ?? 0;
        if ((c.levels & ~coarser) !== 0 || (c.levels & s) !== 0) {
          stopped.set(c.region, s | c.levels);
          return false;
        }
        return true;
      });
      if (shown.length > 0) {
        await feedChunks(first);
        for (const r of shown) refined.add(r);
        last = await emit('visible');
      }
      await feedChunks(index.chunks.filter((c) => !fed.has(c.offset)));
      for (const r of regions) refined.add(r.index);
      const done = await bytesFor(index.endOffset, index.endOffset + 12);
      decoder.skipTo(index.endOffset);
      decoder.feed(done);
      decoder.finish();
      last = await emit('all');
      return last.geometry;
    } finally {
      decoder.dispose();
    }
  }

  // The four-letter type of the chunk at `pos` of `bytes`, or '' if it is not there yet.
  _typeAt(bytes, pos) {
    if (pos + 4 > bytes.length) return '';
    return String.fromCharCode(...bytes.subarray(pos, pos + 4));
  }

  /** A promise of the finest level's geometry (three.js's loadAsync, with onLevel). */
  loadAsync(url, onProgress, onLevel) {
    return new Promise((resolve, reject) => this.load(url, resolve, onProgress, reject, onLevel));
  }

  // Waits until `bytes` bytes would have crossed the simulated link since `start`.
  async _pace(start, bytes) {
    if (!this.throttleBitsPerSecond) return;
    const due = start + (bytes * 8 * 1000) / this.throttleBitsPerSecond;
    const wait = due - performance.now();
    if (wait > 4) await sleep(wait);
  }
}
