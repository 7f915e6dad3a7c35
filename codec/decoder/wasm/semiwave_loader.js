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
