// Types of semiwave_decoder.js: the Semiwave stream decoder (WebAssembly build of the C
// library in codec/decoder, API of semiwave_decoder.h).

/** Status names, one per swv_status code (semiwave_decoder.h). */
export type SemiwaveStatusName =
  | 'ok' | 'not a stream' | 'unsupported version' | 'unsupported feature' | 'checksum'
  | 'malformed' | 'truncated' | 'trailing data' | 'limit exceeded' | 'base mesh'
  | 'coefficients' | 'invalid argument' | 'buffer too small' | 'level not ready'
  | 'out of memory' | 'internal' | 'unknown';

/** Thrown by every call on a bad stream or a bad call; `message` is the C library's. */
export class SemiwaveError extends Error {
  readonly status: number;
  readonly statusName: SemiwaveStatusName;
}

/** Where the .wasm comes from: a URL, its bytes or a compiled module. */
export type WasmSource = string | URL | ArrayBuffer | ArrayBufferView | WebAssembly.Module;

export interface SemiwaveLimits {
  maxStreamBytes?: number;
  maxChunkBytes?: number;
  maxVertices?: number;
  maxFaces?: number;
  maxLevels?: number;
}

export interface SemiwaveHeader {
  formatMajor: number;
  formatMinor: number;
  /** 0 linear, 1 Loop, 2 butterfly, 3 butterfly-normal, 4 Loop-crease, 5 butterfly-normal-crease */
  transform: number;
  /** 0 none, 1 edge-eighth, 2 Loop vertex rule */
  update: number;
  /** J: the stream holds levels 0..J */
  levels: number;
  baseVertexCount: number;
  baseFaceCount: number;
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
}

export interface SemiwaveMesh<P extends Float32Array | Float64Array = Float32Array> {
  /** x, y, z per vertex */
  positions: P;
  /** 3 per triangle, counter-clockwise, 0-based */
  indices: Uint32Array;
  vertexCount: number;
  triangleCount: number;
}

export interface SemiwaveRegion {
  firstFace: number;
  faceCount: number;
  /** a box of the region's finest-level positions once the whole stream is in */
  bboxMin: [number, number, number];
  bboxMax: [number, number, number];
}

export interface SemiwaveIndexedChunk {
  offset: number;
  /** bytes to fetch, framing included */
  size: number;
  region: number;
  /** bit j set: the chunk refines level j */
  levels: number;
}

export interface SemiwaveRegionIndex {
  regions: SemiwaveRegion[];
  /** the coefficient chunks after the index, in stream order */
  chunks: SemiwaveIndexedChunk[];
  layersOffset: number;
  /** where 'DONE' is (12 bytes) */
  endOffset: number;
}

/** Compiles the module once (default: semiwave_decoder.wasm beside the JS file). */
export function initSemiwave(source?: WasmSource): Promise<WebAssembly.Module>;

export class SemiwaveDecoder {
  static create(options?: { wasm?: WasmSource; limits?: SemiwaveLimits }): Promise<SemiwaveDecoder>;
  /** Appends bytes; returns levelsReady. Throws SemiwaveError (sticky) on a bad stream. */
  feed(bytes: Uint8Array): number;
  /** End of input: throws SemiwaveError ('truncated') before the end chunk. */
  finish(): void;
  readonly levelsReady: number;
  readonly levelCount: number;
  readonly complete: boolean;
  readonly bytesFed: number;
  readonly header: SemiwaveHeader | null;
  mesh(level: number, options?: { double?: false }): SemiwaveMesh<Float32Array>;
  mesh(level: number, options: { double: true }): SemiwaveMesh<Float64Array>;
  /** Any level 0..J from the ready levels, missing coefficients taken as zero. */
  predictedMesh(level: number, options?: { double?: false }): SemiwaveMesh<Float32Array>;
  predictedMesh(level: number, options: { double: true }): SemiwaveMesh<Float64Array>;
  /** A region stream's index once it is in, else null (spec/FORMAT-2.md 4.3). */
  readonly regionIndex: SemiwaveRegionIndex | null;
  /** The next bytes fed are stream byte `offset`: an indexed chunk not yet fed, in any order,
   *  or the index's endOffset. Throws SemiwaveError ('invalid argument', not sticky). */
  skipTo(offset: number): void;
  /** Every base face at the finest level it has coefficients of, crack-free. */
  adaptiveMesh(): SemiwaveMesh<Float32Array>;
  dispose(): void;
}
