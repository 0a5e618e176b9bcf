// urbanmvs view: the map folder in the browser. Plain ES module, no build step; three.js r111 is
// Debian's libjs-three, served by the viewer under /three/.
//
// Tiles come from /api/tile/X/Y?voxel=V (layout in sdk/viewer/src/lod.h): every tile first at a
// coarse voxel, then the tiles near the camera again at finer voxels (down to the map's own) as the
// camera moves, within a budget of points. Once the first pass is drawn the page counts the canvas
// pixels that are not background and puts the count in document.title and <body data-drawn>,
// which the viewer test reads from headless Chromium.
import * as THREE from '/three/build/three.module.js';
import { OrbitControls } from '/three/examples/jsm/controls/OrbitControls.js';

const BACKGROUND = [22, 25, 29];  // #16191d, the page's background (viewer.css)
const MAX_POINTS = 8e6;           // points on the GPU at most
const MAX_REQUESTS = 3;           // tile requests in flight
const PIXELS_PER_VOXEL = 1.5;     // refine a tile until its voxels are about this many pixels
const FRAME_PICK_PIXELS = 14;     // a click this close to a camera opens it

const $ = (id) => document.getElementById(id);
const canvas = $('view');
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
} catch (e) {
  $('state').textContent = 'no WebGL in this browser: ' + e.message;
  document.title = 'urbanmvs view: no WebGL';
  throw e;
}
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(new THREE.Color(...BACKGROUND.map((c) => c / 255)), 1);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 1e4);
camera.up.set(0, 0, 1);  // the map frame is z-up (before the controls read it)
const controls = new OrbitControls(camera, canvas);
controls.enableKeys = false;  // the arrow keys step through the frames

// --- Points: colour times a two-sided diffuse term of the normal -----------------------------------
const uniforms = {
  scale: { value: 1 },  // pixels per metre at distance 1
  light: { value: new THREE.Vector3(0.35, 0.25, 0.9).normalize() },
  shading: { value: 1 },
  colors: { value: 1 },
};
const materials = new Map();  // voxel size -> material
function pointMaterial(voxel) {
  if (!materials.has(voxel)) {
    materials.set(voxel, new THREE.ShaderMaterial({
      uniforms: { ...uniforms, size: { value: voxel * 1.7 } },  // splats that close the gaps
      vertexShader: `
        attribute vec3 rgb;
        attribute vec3 nrm;
        uniform float size, scale, shading, colors;
        uniform vec3 light;
        varying vec3 vColor;
        void main() {
          vec4 mv = modelViewMatrix * vec4(position, 1.0);
          gl_Position = projectionMatrix * mv;
          gl_PointSize = clamp(size * scale / max(-mv.z, 1e-3), 1.5, 24.0);
          float lit = 1.0;
          if (dot(nrm, nrm) > 0.01) lit = 0.35 + 0.65 * abs(dot(normalize(nrm), light));
          vec3 base = mix(vec3(0.72), rgb, colors);
          vColor = base * mix(1.0, lit, shading);
        }`,
      fragmentShader: `
        varying vec3 vColor;
        void main() {
          vec2 c = gl_PointCoord - 0.5;
          if (dot(c, c) > 0.25) discard;
          gl_FragColor = vec4(vColor, 1.0);
        }`,
    }));
  }
  return materials.get(voxel);
}

// The binary of one tile level (lod.h).
function decodeTile(buffer) {
  const head = new DataView(buffer, 0, 16);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== 'UMVL') throw new Error('not a tile');
  const n = head.getUint32(4, true), flags = head.getUint32(8, true), voxel = head.getFloat32(12, true);
  let offset = 16;
  const position = new Float32Array(buffer, offset, 3 * n);
  offset += 12 * n;
  let rgb = new Uint8Array(3 * n).fill(184);
  if (flags & 1) { rgb = new Uint8Array(buffer, offset, 3 * n); offset += 3 * n; }
  const nrm = (flags & 2) ? new Int8Array(buffer, offset, 3 * n) : new Int8Array(3 * n);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(position, 3));
  g.setAttribute('rgb', new THREE.BufferAttribute(rgb, 3, true));
  g.setAttribute('nrm', new THREE.BufferAttribute(nrm, 3, true));
  return { geometry: g, n, voxel };
}

// --- State ---------------------------------------------------------------------------------------
let index = null;
let tiles = [];        // {info, key, box, level, points, object, loading}
let levels = [];       // voxel sizes, fine to coarse
let frames = [];       // index.frames
let frameMarkers = null, frameLines = null, selectedMarker = null;
let selected = -1;
let inFlight = 0;
let loadedPoints = 0;
let firstPassReported = false;

function tileKey(t) { return t.x + '_' + t.y; }

function resize() {
  const w = window.innerWidth, h = window.innerHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
  uniforms.scale.value = (h * renderer.getPixelRatio()) / (2 * Math.tan((camera.fov * Math.PI / 180) / 2));
  requestRender();
}

let renderPending = false;
function render() { renderer.render(scene, camera); }
function requestRender() {
  if (renderPending) return;
  renderPending = true;
  requestAnimationFrame(() => { renderPending = false; render(); });
}

function distanceToBox(box, p) {
  return box.distanceToPoint(p);
}

// The voxel tile t should have for the camera where it is now.
function wantedLevel(t) {
  const d = Math.max(1, distanceToBox(t.box, camera.position));
  const metresPerPixel = (d * 2 * Math.tan((camera.fov * Math.PI / 180) / 2)) /
                         (window.innerHeight * renderer.getPixelRatio());
  const want = metresPerPixel * PIXELS_PER_VOXEL;
  let level = levels[levels.length - 1];
  for (const v of levels) if (v >= want) { level = v; break; }
  return level;
}

function estimatePoints(t, level) {
  const ratio = levels[0] / level;
  return Math.ceil(t.info.voxels * Math.min(1, ratio * ratio));
}

async function loadTile(t, level) {
  t.loading = true;
  inFlight++;
  try {
    const r = await fetch(`/api/tile/${t.info.x}/${t.info.y}?voxel=${level}`);
    if (!r.ok) throw new Error(await r.text());
    const { geometry, n, voxel } = decodeTile(await r.arrayBuffer());
    if (!tiles.includes(t)) { geometry.dispose(); return; }  // the map changed meanwhile
    if (t.object) {
      scene.remove(t.object);
      t.object.geometry.dispose();
      loadedPoints -= t.points;
    }
    t.object = new THREE.Points(geometry, pointMaterial(voxel));
    t.points = n;
    t.level = level;
    loadedPoints += n;
    scene.add(t.object);
  } catch (e) {
    t.failed = String(e.message || e).trim();
    showProblems();
  } finally {
    t.loading = false;
    inFlight--;
    requestRender();
    showStats();
    schedule();
  }
}

// Coarse first everywhere, nearest first; then finer levels where the camera is near.
function schedule() {
  if (!index) return;
  const p = camera.position;
  const byDistance = tiles.filter((t) => !t.loading && !t.failed)
    .sort((a, b) => distanceToBox(a.box, p) - distanceToBox(b.box, p));
  const coarse = levels[levels.length - 1];
  for (const t of byDistance) {
    if (inFlight >= MAX_REQUESTS) return;
    if (t.level === null) loadTile(t, coarse);
  }
  if (tiles.some((t) => t.level === null && !t.failed)) return;
  if (inFlight === 0 && !firstPassReported) reportFirstPass();
  for (const t of byDistance) {
    if (inFlight >= MAX_REQUESTS) return;
    const want = wantedLevel(t);
    if (want === t.level) continue;
    const extra = estimatePoints(t, want) - t.points;
    if (want < t.level && loadedPoints + extra > MAX_POINTS) continue;
    loadTile(t, want);
  }
}

let scheduleTimer = null;
function scheduleSoon() {
  clearTimeout(scheduleTimer);
  scheduleTimer = setTimeout(schedule, 120);
}

// Draws now and counts what is not background: the test's evidence that points were drawn.
function reportFirstPass() {
  firstPassReported = true;
  render();
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let drawn = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.abs(px[i] - BACKGROUND[0]) + Math.abs(px[i + 1] - BACKGROUND[1]) +
        Math.abs(px[i + 2] - BACKGROUND[2]) > 12) drawn++;
  }
  const tilesDrawn = tiles.filter((t) => t.object).length;
  document.body.dataset.tiles = tilesDrawn;
  document.body.dataset.points = loadedPoints;
  document.body.dataset.drawn = drawn;
  document.body.dataset.ready = '1';
  document.title = `urbanmvs view: ${tilesDrawn} tiles, ${loadedPoints} points, ${drawn} pixels drawn`;
}

// --- The index -------------------------------------------------------------------------------------
function levelsFor(map) {
  const out = [map.voxel_size];
  const coarse = Math.max(map.voxel_size, map.tile_size / 50);
  while (out[out.length - 1] < coarse * 0.999) out.push(out[out.length - 1] * 2);
  return out;
}

function applyTiles(map) {
  const old = new Map(tiles.map((t) => [t.key, t]));
  const next = [];
  for (const info of (map && map.readable ? map.tiles : [])) {
    if (info.voxels === 0 && !info.error) continue;
    const key = tileKey(info);
    let t = old.get(key);
    if (t && t.info.points === info.points && !t.failed) {
      t.info = info;
      old.delete(key);
    } else {
      t = { info, key, level: null, points: 0, object: null, loading: false, failed: info.error || null };
      t.box = new THREE.Box3(new THREE.Vector3(info.x_min, info.y_min, info.z_min),
                             new THREE.Vector3(info.x_min + info.size, info.y_min + info.size, info.z_max));
    }
    next.push(t);
  }
  for (const t of old.values()) {  // gone or changed: drop what is drawn
    if (t.object) {
      scene.remove(t.object);
      t.object.geometry.dispose();
      loadedPoints -= t.points;
    }
  }
  tiles = next;
}

function frustumGeometry(f, size) {
  const R = f.rotation, c = f.center, k = f.camera;
  const corners = [[0, 0], [k.width, 0], [k.width, k.height], [0, k.height]].map(([u, v]) => {
    const x = (u - k.cx) / k.fx * size, y = (v - k.cy) / k.fy * size, z = size;
    return [c[0] + R[0] * x + R[1] * y + R[2] * z, c[1] + R[3] * x + R[4] * y + R[5] * z,
            c[2] + R[6] * x + R[7] * y + R[8] * z];
  });
  const seg = [];
  for (let i = 0; i < 4; i++) seg.push(c, corners[i], corners[i], corners[(i + 1) % 4]);
  return seg;
}

function applyFrames(list, extent) {
  frames = list;
  for (const o of [frameMarkers, frameLines]) if (o) { scene.remove(o); o.geometry.dispose(); }
  frameMarkers = frameLines = null;
  const posed = frames.filter((f) => f.center);
  if (posed.length === 0) return;
  const pos = [], col = [], lines = [], lineCol = [];
  const size = Math.min(2, Math.max(0.3, extent / 120));
  for (const f of frames) {
    if (!f.center) continue;
    const color = f.in_map ? [1.0, 0.69, 0.0] : [0.55, 0.57, 0.6];
    pos.push(...f.center);
    col.push(...color);
    if (f.camera && frames.length <= 5000) {
      for (const p of frustumGeometry(f, size)) { lines.push(...p); lineCol.push(...color); }
    }
  }
  for (let i = 1; i < posed.length; i++) {
    lines.push(...posed[i - 1].center, ...posed[i].center);
    lineCol.push(1, 0.85, 0.4, 1, 0.85, 0.4);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
  frameMarkers = new THREE.Points(g, new THREE.PointsMaterial({ size: 7, sizeAttenuation: false, vertexColors: THREE.VertexColors }));
  scene.add(frameMarkers);
  const lg = new THREE.BufferGeometry();
  lg.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
  lg.setAttribute('color', new THREE.Float32BufferAttribute(lineCol, 3));
  frameLines = new THREE.LineSegments(lg, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
  scene.add(frameLines);
}

// What to frame: the tiles that hold most of the map (a few stray far points make the box of all
// tiles much larger than the street) and the cameras.
function bounds() {
  const box = new THREE.Box3();
  const most = Math.max(0, ...tiles.map((t) => t.info.voxels));
  for (const t of tiles) if (t.info.voxels > 0.05 * most) box.union(t.box);
  for (const f of frames) if (f.center) box.expandByPoint(new THREE.Vector3(...f.center));
  return box;
}

// Behind the first frame, looking down the drive; without frames, obliquely at the middle.
function placeCamera() {
  const box = bounds();
  if (box.isEmpty()) return;
  const size = box.getSize(new THREE.Vector3());
  const extent = Math.max(10, size.x, size.y);
  const center = box.getCenter(new THREE.Vector3());
  camera.near = Math.max(0.05, extent / 4000);
  camera.far = extent * 20;
  const posed = frames.filter((f) => f.center);
  if (posed.length >= 2) {
    const a = new THREE.Vector3(...posed[0].center), b = new THREE.Vector3(...posed[posed.length - 1].center);
    const dir = b.clone().sub(a).setZ(0);
    if (dir.length() < 1e-3) dir.set(0, 1, 0);
    dir.normalize();
    controls.target.copy(a).addScaledVector(dir, 0.3 * extent).setZ(center.z);
    camera.position.copy(a).addScaledVector(dir, -0.22 * extent).add(new THREE.Vector3(0, 0, 0.24 * extent));
  } else {
    controls.target.copy(center);
    camera.position.copy(center).add(new THREE.Vector3(-0.45 * extent, -0.75 * extent, 0.6 * extent));
  }
  camera.updateProjectionMatrix();
  controls.update();
}

function describeMap(map) {
  const n = frames.length;
  if (!map) return n ? `no map here: the previews of ${n} frames` : 'no map here';
  if (!map.readable) return map.problem;
  const tileCount = map.tiles.length;
  if (map.complete) return `map of ${n || map.next_frame} frames, ${tileCount} tiles of ${map.tile_size} m, voxel ${map.voxel_size} m`;
  const of = n ? ` of ${n}` : '';
  return `interrupted run: frames 0–${map.next_frame - 1}${of} are in the map (its last checkpoint), ` +
         `${tileCount} tiles; grey cameras are not in it yet`;
}

function showStats() {
  const drawn = tiles.filter((t) => t.object).length;
  const fused = index && index.map && index.map.tiles ? index.map.tiles.reduce((s, t) => s + t.points, 0) : 0;
  $('stats').textContent = tiles.length
    ? `${drawn}/${tiles.length} tiles drawn, ${loadedPoints.toLocaleString()} points on screen` +
      (fused ? ` (the map fused ${fused.toLocaleString()})` : '')
    : (frames.length ? `${frames.length} frames` : '');
}

function showProblems() {
  const lines = tiles.filter((t) => t.failed).map((t) => `tile (${t.info.x}, ${t.info.y}): ${t.failed}`);
  if (index && index.frames.length && !index.frames.some((f) => f.center) && index.run)
    lines.push('the frames of run.txt could not be read: no trajectory (see the terminal)');
  $('problems').textContent = lines.join('\n');
}

function showFiles(files, truncated) {
  const ul = $('files');
  ul.textContent = '';
  for (const f of files) {
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = '/files/' + f.path.split('/').map(encodeURIComponent).join('/');
    a.textContent = f.path;
    li.append(a, ` ${(f.bytes / 1024).toFixed(f.bytes < 10240 ? 1 : 0)} KiB`);
    ul.append(li);
  }
  if (truncated) ul.append(Object.assign(document.createElement('li'), { textContent: '…' }));
  $('files-box').hidden = files.length === 0;
}

async function refreshIndex(first) {
  const r = await fetch('/api/index');
  if (!r.ok) throw new Error('index: ' + (await r.text()));
  index = await r.json();
  if (first) {
    $('name').textContent = index.name;
    $('name').title = index.folder;
  }
  if (!levels.length && index.map && index.map.readable) levels = levelsFor(index.map);
  const hadTiles = tiles.length > 0;
  applyTiles(index.map);
  const box = bounds();
  const size = box.isEmpty() ? new THREE.Vector3(10, 10, 10) : box.getSize(new THREE.Vector3());
  applyFrames(index.frames, Math.max(10, size.x, size.y));
  if (first || (!hadTiles && tiles.length)) placeCamera();  // again once a running map has tiles
  $('state').textContent = describeMap(index.map);
  if (index.run) { $('run').textContent = index.run; $('run-box').hidden = false; }
  showFiles(index.files, index.files_truncated);
  showStats();
  showProblems();
  if (selected >= 0) showFrame(selected);
  requestRender();
  schedule();
  if (!tiles.length && first && !firstPassReported) reportFirstPass();
  // A map still being written: follow its checkpoints.
  if (index.map && !index.map.complete) setTimeout(() => refreshIndex(false).catch(console.error), 5000);
}

// --- Frames ----------------------------------------------------------------------------------------
function setImage(id, url, missing) {
  const img = $(id);
  const caption = img.nextElementSibling;
  caption.dataset.label = caption.dataset.label || caption.textContent;
  if (!url) {
    img.removeAttribute('src');
    img.hidden = true;
    caption.textContent = missing;
    return;
  }
  img.hidden = false;
  caption.textContent = caption.dataset.label;
  img.onerror = async () => {
    img.hidden = true;
    const r = await fetch(url).catch(() => null);
    caption.textContent = r ? (await r.text()).trim() : 'not available';
  };
  img.src = url;
}

function showFrame(i) {
  if (i < 0 || i >= frames.length) return;
  selected = i;
  const f = frames[i];
  $('frame').hidden = false;
  const where = index.map ? (f.in_map ? ' · in the map' : ' · not in the map yet') : '';
  $('frame-title').textContent = `frame ${i + 1}/${frames.length}: ${f.name}` +
    (f.index >= 0 ? ` (number ${f.index})` : '') + where;
  setImage('frame-image', f.image, 'no image: the folder does not say which dataset it came from');
  setImage('frame-depth', f.depth, 'no depth preview (urbanmvs reconstruct --previews or urbanmvs depth --out MAP writes them)');
  setImage('frame-cost', f.cost, 'no cost map (urbanmvs reconstruct --previews or urbanmvs depth --out MAP writes them)');
  if (selectedMarker) { scene.remove(selectedMarker); selectedMarker.geometry.dispose(); selectedMarker = null; }
  if (f.center) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(f.center, 3));
    selectedMarker = new THREE.Points(g, new THREE.PointsMaterial({ size: 13, sizeAttenuation: false, color: 0xff4060 }));
    scene.add(selectedMarker);
  }
  requestRender();
}

function closeFrame() {
  $('frame').hidden = true;
  selected = -1;
  if (selectedMarker) { scene.remove(selectedMarker); selectedMarker = null; }
  requestRender();
}

function pickFrame(x, y) {
  const rect = canvas.getBoundingClientRect();
  let best = -1, bestD = FRAME_PICK_PIXELS;
  const v = new THREE.Vector3();
  frames.forEach((f, i) => {
    if (!f.center) return;
    v.set(...f.center).project(camera);
    if (v.z > 1) return;  // behind the camera
    const sx = (v.x + 1) / 2 * rect.width, sy = (1 - v.y) / 2 * rect.height;
    const d = Math.hypot(sx - (x - rect.left), sy - (y - rect.top));
    if (d < bestD) { bestD = d; best = i; }
  });
  if (best >= 0) showFrame(best);
}

let down = null;
canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
canvas.addEventListener('pointerup', (e) => {
  if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) pickFrame(e.clientX, e.clientY);
  down = null;
});
window.addEventListener('keydown', (e) => {
  if (e.key === 'Escape') closeFrame();
  if (frames.length && (e.key === 'ArrowRight' || e.key === 'ArrowLeft')) {
    const step = e.key === 'ArrowRight' ? 1 : -1;
    showFrame(Math.min(frames.length - 1, Math.max(0, (selected < 0 ? 0 : selected + step))));
  }
});
$('frame-close').addEventListener('click', closeFrame);
$('shading').addEventListener('change', (e) => { uniforms.shading.value = e.target.checked ? 1 : 0; requestRender(); });
$('colors').addEventListener('change', (e) => { uniforms.colors.value = e.target.checked ? 1 : 0; requestRender(); });

// --- Seed studies ----------------------------------------------------------------------------------
const STUDY_COLUMNS = ['provider', 'method', 'requested_count', 'noise_percent', 'mean_samples', 'rmse',
                       'abs_rel', 'delta1', 'completeness', 'frames', 'seconds'];

function formatCell(column, text) {
  if (column === 'requested_count' && text === '-1') return 'all';
  const x = Number(text);
  if (text === '' || !Number.isFinite(x) || Number.isInteger(x)) return text;
  return x.toPrecision(4);
}

async function showStudies(studies, alone) {
  const box = $('study');
  box.textContent = '';
  box.hidden = studies.length === 0;
  box.classList.toggle('full', alone);
  for (const s of studies) {
    const h = document.createElement('h2');
    h.textContent = 'seed study' + (s.folder ? ': ' + s.folder : '');
    box.append(h);
    if (s.plot) box.append(Object.assign(document.createElement('img'), { src: s.plot, alt: 'seed study plot' }));
    const text = await (await fetch(s.table)).text();
    const rows = text.trim().split('\n').map((l) => l.split(','));
    const header = rows.shift() || [];
    const cols = STUDY_COLUMNS.map((c) => header.indexOf(c)).filter((i) => i >= 0);
    const use = cols.length >= 3 ? cols : header.map((_, i) => i);
    const table = document.createElement('table');
    const tr = table.insertRow();
    for (const i of use) tr.append(Object.assign(document.createElement('th'), { textContent: header[i] }));
    for (const r of rows) {
      const row = table.insertRow();
      for (const i of use) row.insertCell().textContent = formatCell(header[i], r[i] || '');
    }
    box.append(table);
    const links = document.createElement('p');
    for (const [label, url] of [['table (CSV)', s.table], ['options', s.options]]) {
      if (!url) continue;
      links.append(Object.assign(document.createElement('a'), { href: url, textContent: label }), ' ');
    }
    box.append(links);
  }
}

// --- Start -----------------------------------------------------------------------------------------
controls.addEventListener('change', () => { requestRender(); scheduleSoon(); });
window.addEventListener('resize', () => { resize(); scheduleSoon(); });
resize();
refreshIndex(true)
  .then(() => {
    const m = /frame=(\d+)/.exec(location.hash);  // #frame=3 opens the fourth frame
    if (m) showFrame(Number(m[1]));
    else if (!tiles.length && frames.length) showFrame(0);  // previews only: show the first
    for (const id of ['shading', 'colors']) $(id).parentElement.hidden = !tiles.length;
    return showStudies(index.seed_studies, !index.map && !frames.length);
  })
  .catch((e) => {
    $('state').textContent = String(e.message || e);
    $('state').className = 'problem';
    document.title = 'urbanmvs view: error';
  });
