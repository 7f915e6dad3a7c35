// The Semiwave viewer: streams a .swv (?url=, or a dropped file) through SemiwaveLoader and
// swaps in each level as it completes. ?throttle=KBITS simulates a slow link, ?predict=1
// shows the finest level predicted from each level, ?step=1 pauses at each level.
// ?regions=1: a region stream (encode --format 2 --regions R) fetched by HTTP range, the
// regions in view first (SemiwaveLoader.loadRegions), ?zoom=F bringing the camera F times
// as close as the default framing, ?focus=u,v,w aiming it at that point of the bounding box
// (0..1 per axis; default its centre).
// window.semiwaveViewer holds what a test reads: the levels seen, the final hash, errors.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { SemiwaveLoader } from 'semiwave-decoder/three';

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const canvas = $('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x20242a);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(1, 2, 3);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = true;
const material = new THREE.MeshStandardMaterial({ color: 0xd8c8b0, roughness: 0.6, metalness: 0.0 });
const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
scene.add(mesh);

const state = {
  levels: [],        // one entry per onLevel: {level, predicted, triangleCount, bytesReceived, ...}
  done: false,
  error: null,
  finalHash: null,   // FNV-1a 64 of the last level's float32 positions then uint32 indices
  bytesTotal: 0,
  resume: () => {},  // with ?step=1: continues past the current level
  phases: [],        // ?regions=1: one entry per refinement {phase, regions, triangleCount, ...}
  visibleRegions: null,  // ?regions=1: the regions whose boxes the camera's frustum meets
};
window.semiwaveViewer = state;

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();
renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene, camera);
});

const zoom = Number(params.get('zoom')) > 0 ? Number(params.get('zoom')) : 1;
const focus = (params.get('focus') ?? '').split(',').map(Number);
function frame(geometry) {
  const { radius } = geometry.boundingSphere;
  const center = geometry.boundingSphere.center.clone();
  if (focus.length === 3 && focus.every(Number.isFinite)) {
    geometry.computeBoundingBox();
    const { min, max } = geometry.boundingBox;
    center.set(...[0, 1, 2].map((k) => min.getComponent(k) + focus[k] * (max.getComponent(k) - min.getComponent(k))));
  }
  controls.target.copy(center);
  camera.position.copy(center).add(new THREE.Vector3(0.25, 0.35, 1).normalize().multiplyScalar(radius * 3.2 / zoom));
  camera.near = radius / 100;
  camera.far = radius * 100;
  camera.updateProjectionMatrix();
}

function fnv1a(bytes, lo = 0x84222325, hi = 0xcbf29ce4) {
  for (let i = 0; i < bytes.length; ++i) {
    lo = (lo ^ bytes[i]) >>> 0;
    const loMul = lo * 0x1b3;
    hi = (Math.imul(hi, 0x1b3) + Math.imul(lo, 0x100) + Math.floor(loMul / 0x100000000)) >>> 0;
    lo = loMul >>> 0;
  }
  return [lo, hi];
}
function meshHash({ positions, indices }) {
  const bytes = (a) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  const [lo, hi] = fnv1a(bytes(indices), ...fnv1a(bytes(positions)));
  return hi.toString(16).padStart(8, '0') + lo.toString(16).padStart(8, '0');
}

const formatBytes = (n) => (n < 10240 ? `${n} B` : `${(n / 1024).toFixed(1)} KiB`);

function showStatus(text) {
  $('status').textContent = text;
}

// One row of the table: `cells` as text, `className` on the row (may be empty).
function appendRow(cells, className = '') {
  const row = document.createElement('tr');
  if (className) row.className = className;
  for (const c of cells) {
    const td = document.createElement('td');
    td.textContent = c;
    row.append(td);
  }
  $('levels').tBodies[0].append(row);
}

function addRow(event) {
  appendRow([event.predicted ? `${event.level}*` : event.level, event.triangleCount.toLocaleString('en'),
    formatBytes(event.bytesReceived), event.elapsedMs.toFixed(0), event.decodeMs.toFixed(1)],
  event.predicted ? 'predicted' : '');
}

let lastMesh = null;
function onLevel(event) {
  const first = state.levels.length === 0;
  mesh.geometry.dispose();
  mesh.geometry = event.geometry;
  if (first) frame(event.geometry);
  if (!event.predicted) lastMesh = event.mesh;
  const { geometry, mesh: _, ...numbers } = event;
  state.levels.push(numbers);
  addRow(event);
  const share = event.bytesTotal ? ` (${((100 * event.bytesReceived) / event.bytesTotal).toFixed(1)} %)` : '';
  showStatus(`${event.predicted ? 'predicted ' : ''}level ${event.level} of ${event.levelCount - 1}: `
    + `${event.triangleCount.toLocaleString('en')} triangles, ${formatBytes(event.bytesReceived)}`
    + `${event.bytesTotal ? ` of ${formatBytes(event.bytesTotal)}` : ''}${share} in ${event.elapsedMs.toFixed(0)} ms`);
  return pauseIfStepping();
}

function onDone(geometry) {
  state.done = true;
  state.finalHash = lastMesh ? meshHash(lastMesh) : null;
  if (geometry && geometry !== mesh.geometry) {
    mesh.geometry.dispose();
    mesh.geometry = geometry;
  }
  showStatus(`${$('status').textContent} — complete`);
  $('restart').disabled = false;
}

function onError(error) {
  state.error = String(error?.message ?? error);
  state.done = true;
  showStatus(`error: ${state.error}`);
  $('restart').disabled = false;
}

function newLoader() {
  $('levels').tBodies[0].replaceChildren();
  state.levels = [];
  state.done = false;
  state.error = null;
  $('restart').disabled = true;
  return new SemiwaveLoader()
    .setThrottle(Number($('throttle').value))
    .setPredict($('predict').checked);
}

// Whether the camera's view meets a region's box (called once the base mesh framed it).
function inView(region) {
  camera.updateMatrixWorld();
  const frustum = new THREE.Frustum().setFromProjectionMatrix(
    new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
  return frustum.intersectsBox(new THREE.Box3(new THREE.Vector3(...region.bboxMin), new THREE.Vector3(...region.bboxMax)));
}

function onRefine(event) {
  mesh.geometry.dispose();
  mesh.geometry = event.geometry;
  if (event.phase === 'base') frame(event.geometry);
  const { geometry, mesh: m, ...numbers } = event;
  state.phases.push(numbers);
  if (event.phase === 'all') lastMesh = m;
  appendRow([event.phase, event.triangleCount.toLocaleString('en'), formatBytes(event.bytesReceived),
    event.elapsedMs.toFixed(0), `${event.regions.length} regions`]);
  showStatus(`${event.phase}: ${event.regions.length} regions refined, ${event.triangleCount.toLocaleString('en')} triangles, `
    + `${formatBytes(event.bytesReceived)} of ${formatBytes(event.bytesTotal)} in ${event.requests} requests`);
  return pauseIfStepping();
}

// With ?step=1 (the checkbox): a promise resolved by the Resume button (state.resume).
function pauseIfStepping() {
  if (!$('step').checked) return undefined;
  $('resume').disabled = false;
  return new Promise((resolve) => {
    state.resume = () => {
      $('resume').disabled = true;
      state.resume = () => {};
      resolve();
    };
  });
}

function startRegions(url) {
  const loader = newLoader();
  state.phases = [];
  state.visibleRegions = [];
  const visible = (region) => {
    const seen = inView(region);
    if (seen) state.visibleRegions.push(region.index);
    return seen;
  };
  loader.loadRegions(url, { visible, onRefine }).then(onDone, onError);
}

let source = null;  // what restart streams again: {url} or {file}
let generation = 0;  // a stream started before the current one (a second drop) is ignored
function start() {
  if (!source) return;
  const loader = newLoader();
  const mine = ++generation;
  const current = (fn) => (arg) => (mine === generation ? fn(arg) : undefined);
  if (source.file) {
    state.bytesTotal = source.file.size;
    loader.loadStream(source.file.stream(), { total: source.file.size, onLevel: current(onLevel) })
      .then(current(onDone), current(onError));
  } else {
    loader.load(source.url, current(onDone), current((p) => { state.bytesTotal = p.total; }),
      current(onError), current(onLevel));
  }
}

const throttle = params.get('throttle');
if (throttle !== null) {
  const bps = String(Number(throttle) * 1000);
  if (![...$('throttle').options].some((o) => o.value === bps)) $('throttle').add(new Option(`${throttle} kbit/s`, bps));
  $('throttle').value = bps;
} else {
  $('throttle').value = '256000';
}
$('predict').checked = params.get('predict') === '1';
$('step').checked = params.get('step') === '1';
$('resume').addEventListener('click', () => state.resume());
$('restart').addEventListener('click', start);

window.addEventListener('dragover', (e) => {
  e.preventDefault();
  document.body.classList.add('dragging');
});
window.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  const file = e.dataTransfer.files[0];
  if (file) {
    source = { file };
    start();
  }
});

if (params.get('url') && params.get('regions') === '1') {
  startRegions(params.get('url'));
} else if (params.get('url')) {
  source = { url: params.get('url') };
  start();
}
