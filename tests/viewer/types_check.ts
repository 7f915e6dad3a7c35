// tsc --noEmit over the package's declarations (tools/viewer_test.sh): the calls a viewer
// makes type-check against semiwave_decoder.d.ts and semiwave_loader.d.ts.
import { SemiwaveDecoder, SemiwaveError } from 'semiwave-decoder';
import { SemiwaveLoader } from 'semiwave-decoder/three';
import { BufferGeometry, LoadingManager } from 'three';

export async function decode(bytes: Uint8Array): Promise<[Float32Array, Float64Array]> {
  const decoder = await SemiwaveDecoder.create({ limits: { maxVertices: 1 << 20 } });
  const ready: number = decoder.feed(bytes);
  const mesh = decoder.mesh(ready - 1);
  const predicted = decoder.predictedMesh(decoder.levelCount - 1, { double: true });
  try {
    decoder.finish();
  } catch (e) {
    if (e instanceof SemiwaveError) console.log(e.statusName, e.status, e.message);
  }
  console.log(decoder.header?.bboxMin[0], mesh.indices.length, mesh.triangleCount);
  decoder.dispose();
  return [mesh.positions, predicted.positions];
}

export function load(manager: LoadingManager): Promise<BufferGeometry> {
  const loader = new SemiwaveLoader(manager).setThrottle(256000).setPredict(true);
  loader.load('bunny.swv', (g) => g.computeBoundingBox(), (p) => console.log(p.loaded),
              (e) => console.error(e), (event) => {
                console.log(event.level, event.predicted, event.geometry.getIndex()?.count);
                return Promise.resolve();
              });
  return loader.loadAsync('bunny.swv');
}

export async function regions(): Promise<BufferGeometry> {
  const decoder = await SemiwaveDecoder.create();
  const index = decoder.regionIndex;
  if (index) {
    decoder.skipTo(index.chunks[0].offset);
    console.log(index.regions[0].bboxMin[2], index.chunks[0].levels, index.endOffset);
  }
  console.log(decoder.adaptiveMesh().triangleCount);
  return new SemiwaveLoader().loadRegions('bunny_regions.swv', {
    visible: (r) => r.bboxMax[2] > 0 && r.index >= 0,
    onRefine: (e) => console.log(e.phase, e.regions.length, e.requests, e.geometry.getIndex()?.count),
    fetchRange: async (begin, end) => new Uint8Array(end - begin),
  });
}
