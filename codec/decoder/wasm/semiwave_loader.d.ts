// Types of semiwave_loader.js: the three.js loader for Semiwave streams.
import { BufferGeometry, Loader, LoadingManager } from 'three';
import { SemiwaveMesh, SemiwaveRegion, WasmSource } from './semiwave_decoder.js';

export interface SemiwaveRefineEvent {
  /** 'base': the base mesh; 'visible': the visible regions (and their halo's coarser levels);
   *  'all': the whole stream */
  phase: 'base' | 'visible' | 'all';
  /** the adaptive mesh (every base face at the finest level it has), the finest level at 'all' */
  geometry: BufferGeometry;
  mesh: SemiwaveMesh;
  /** regions refined so far, ascending */
  regions: number[];
  bytesReceived: number;
  /** the whole stream's size */
  bytesTotal: number;
  /** range requests so far */
  requests: number;
  triangleCount: number;
  elapsedMs: number;
}

export interface SemiwaveLevelEvent {
  /** the level this geometry shows (J for a prediction) */
  level: number;
  /** true: level J predicted from the ready levels, missing coefficients taken as zero */
  predicted: boolean;
  geometry: BufferGeometry;
  mesh: SemiwaveMesh;
  vertexCount: number;
  triangleCount: number;
  bytesReceived: number;
  /** Content-Length, or 0 when unknown */
  bytesTotal: number;
  /** J + 1 */
  levelCount: number;
  /** decoding time of this level: the feed that completed it plus the mesh copy */
  decodeMs: number;
  /** since the stream started */
  elapsedMs: number;
}

export function geometryFromMesh(mesh: SemiwaveMesh): BufferGeometry;

export class SemiwaveLoader extends Loader<BufferGeometry> {
  constructor(manager?: LoadingManager);
  predict: boolean;
  throttleBitsPerSecond: number;
  /** may return a promise: the stream waits for it */
  onLevel: ((event: SemiwaveLevelEvent) => void | Promise<unknown>) | null;
  setPredict(predict: boolean): this;
  setThrottle(bitsPerSecond: number): this;
  setWasm(source: WasmSource): this;
  load(url: string, onLoad?: (geometry: BufferGeometry) => void,
       onProgress?: (event: ProgressEvent) => void, onError?: (error: unknown) => void,
       onLevel?: (event: SemiwaveLevelEvent) => void | Promise<unknown>): void;
  loadAsync(url: string, onProgress?: (event: ProgressEvent) => void,
            onLevel?: (event: SemiwaveLevelEvent) => void | Promise<unknown>): Promise<BufferGeometry>;
  /** A region stream by HTTP range: the visible regions first, then the rest. */
  loadRegions(url: string, options?: {
    visible?: (region: SemiwaveRegion & { index: number }) => boolean;
    onRefine?: (event: SemiwaveRefineEvent) => void | Promise<unknown>;
    fetchRange?: (begin: number, end: number) => Promise<Uint8Array>;
  }): Promise<BufferGeometry>;
  loadStream(stream: ReadableStream<Uint8Array>, options?: {
    total?: number;
    onProgress?: (event: ProgressEvent) => void;
    onLevel?: (event: SemiwaveLevelEvent) => void | Promise<unknown>;
  }): Promise<BufferGeometry>;
}
