// Front end of the hsri3d HTML report: time-history charts (uPlot: drag to zoom, double-click to
// reset, values under the cursor) and the 3D view of the motion (three.js: orbit camera, play,
// pause, scrub). Everything it needs is in the page: the data in <script id="hsri3d-data">, this
// bundle inline. Nothing is fetched.
//
// Coordinates: the data are in the simulator's inertial system (x forward, y right, z down,
// inches); the view uses the stick-figure system of report 5.3 (X forward, Y up, Z right).
import uPlot from 'uplot';
import uplotCss from 'uplot/dist/uPlot.min.css';
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildStudy } from './study.js';

const COLORS = ['#1f59bf', '#d9540d', '#1a8c40', '#9926a6', '#bf1a26', '#4d4d4d', '#0d99a6', '#a68c0d'];

function stick(x, y, z) {
  return new THREE.Vector3(x, -z, y);
}

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// ---- Charts ---------------------------------------------------------------------------------

const charts = [];

function makeChart(container, chart, width) {
  // Series may have their own times (a reference curve): uPlot.join aligns them on one axis.
  const tables = chart.series.map((s) => [s.t, s.v]);
  const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
  const box = el('div', { class: 'chart', id: 'chart-' + chart.id });
  container.appendChild(box);
  const opts = {
    title: chart.title,
    width,
    height: 300,
    scales: { x: { time: false } },
    cursor: { drag: { x: true, y: true, uni: 20 } },
    axes: [
      { label: 'TIME (s)' },
      { label: chart.quantity + ' (' + chart.unit + ')', size: 70 },
    ],
    series: [
      { label: 't (s)', value: (u, v) => (v == null ? '-' : v.toFixed(4)) },
      ...chart.series.map((s, i) => ({
        label: s.name,
        stroke: s.reference ? '#000' : COLORS[i % COLORS.length],
        width: s.reference ? 1 : 1.6,
        dash: s.reference ? [4, 3] : undefined,
        spanGaps: true,
        value: (u, v) => (v == null ? '-' : v.toPrecision(5) + ' ' + chart.unit),
      })),
    ],
  };
  const plot = new uPlot(opts, data, box);
  charts.push(plot);
  return plot;
}

function buildCharts(data) {
  const root = document.getElementById('charts');
  if (!root) return;
  const width = Math.max(480, Math.min(900, root.clientWidth - 10 || 900));
  const groups = new Map();
  for (const c of data.charts) {
    if (!groups.has(c.group)) groups.set(c.group, []);
    groups.get(c.group).push(c);
  }
  for (const [group, list] of groups) {
    const details = el('details', { open: '' });
    details.appendChild(el('summary', {}, group));
    root.appendChild(details);
    for (const c of list) makeChart(details, c, width);
  }
}

// ---- 3D view --------------------------------------------------------------------------------

const view = { renderer: null, frame: 0, playing: false };

function buildView(data) {
  const m = data.motion;
  const host = document.getElementById('view3d');
  if (!host || !m || m.times.length === 0) return;
  const width = host.clientWidth || 800;
  const height = 520;
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    host.appendChild(el('p', { class: 'error' }, '3D view: WebGL is not available in this browser (' + e.message + ')'));
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff, 1);
  host.appendChild(renderer.domElement);
  view.renderer = renderer;

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, width / height, 1, 5000);
  const controls = new OrbitControls(camera, renderer.domElement);

  // Stick figure: one LineSegments per intensity (double-intensity lines drawn thicker is not
  // possible with WebGL lines; they are drawn darker instead).
  const strong = new THREE.BufferGeometry();
  const weak = new THREE.BufferGeometry();
  const strongLines = m.lines.filter((l) => l[2] === 2);
  const weakLines = m.lines.filter((l) => l[2] !== 2);
  strong.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(strongLines.length * 6), 3));
  weak.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(weakLines.length * 6), 3));
  scene.add(new THREE.LineSegments(strong, new THREE.LineBasicMaterial({ color: 0x000000 })));
  scene.add(new THREE.LineSegments(weak, new THREE.LineBasicMaterial({ color: 0x666666 })));

  const ellipsoids = m.ellipsoids.map((e) => {
    const mesh = new THREE.Mesh(
      new THREE.SphereGeometry(1, 24, 16),
      new THREE.MeshBasicMaterial({ color: 0x1f59bf, wireframe: true, transparent: true, opacity: 0.35 }),
    );
    mesh.matrixAutoUpdate = false;
    scene.add(mesh);
    return mesh;
  });
  const surfaces = m.surfaces.map(() => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(12), 3));
    g.setIndex([0, 1, 2, 0, 2, 3]);
    const mesh = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: 0x1a8c40, transparent: true, opacity: 0.18, side: THREE.DoubleSide }));
    const edge = new THREE.LineLoop(g, new THREE.LineBasicMaterial({ color: 0x1a8c40 }));
    scene.add(mesh);
    scene.add(edge);
    return g;
  });
  const belts = m.belts.map(() => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(6), 3));
    scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xd9540d })));
    return g;
  });
  const axes = new THREE.AxesHelper(10);
  axes.matrixAutoUpdate = false;
  scene.add(axes);

  const relative = document.getElementById('relative');
  // Vehicle pose of frame k: position p (inertial) and rows of (2.3.3) R.
  function toFrame(k, x, y, z) {
    if (relative && relative.checked) {
      const v = m.vehicle[k];
      const dx = x - v.p[0], dy = y - v.p[1], dz = z - v.p[2];
      const R = v.R;
      return stick(R[0] * dx + R[1] * dy + R[2] * dz, R[3] * dx + R[4] * dy + R[5] * dz, R[6] * dx + R[7] * dy + R[8] * dz);
    }
    return stick(x, y, z);
  }
  function setLines(geometry, lines, guy, k) {
    const a = geometry.attributes.position.array;
    lines.forEach((l, i) => {
      const p = guy[l[0] - 1], q = guy[l[1] - 1];
      const absent = l[3] && p[0] === 0 && p[1] === 0 && p[2] === 0 && q[0] === 0 && q[1] === 0 && q[2] === 0;
      const P = absent ? new THREE.Vector3() : toFrame(k, p[0], p[1], p[2]);
      const Q = absent ? P : toFrame(k, q[0], q[1], q[2]);
      a.set([P.x, P.y, P.z, Q.x, Q.y, Q.z], 6 * i);
    });
    geometry.attributes.position.needsUpdate = true;
    geometry.computeBoundingSphere();
  }
  const timeLabel = document.getElementById('time-label');
  const slider = document.getElementById('scrub');
  slider.max = String(m.times.length - 1);

  function show(k) {
    view.frame = k;
    const guy = m.guy[k];
    setLines(strong, strongLines, guy, k);
    setLines(weak, weakLines, guy, k);
    m.ellipsoids.forEach((e, i) => {
      const f = e.frames[k];
      const c = toFrame(k, f[0], f[1], f[2]);
      // Columns of the axes matrix (i, j, k of the segment, inertial) scaled by the semiaxes.
      const cols = [0, 1, 2].map((j) => {
        const o = toFrame(k, 0, 0, 0);
        const t = toFrame(k, f[3 + j], f[6 + j], f[9 + j]);
        return t.sub(o).multiplyScalar(e.semiaxes[j]);
      });
      ellipsoids[i].matrix.set(
        cols[0].x, cols[1].x, cols[2].x, c.x,
        cols[0].y, cols[1].y, cols[2].y, c.y,
        cols[0].z, cols[1].z, cols[2].z, c.z,
        0, 0, 0, 1,
      );
      ellipsoids[i].matrixWorldNeedsUpdate = true;
    });
    m.surfaces.forEach((s, i) => {
      const f = s.frames[k];
      const a = surfaces[i].attributes.position.array;
      for (let j = 0; j < 4; ++j) {
        const P = toFrame(k, f[3 * j], f[3 * j + 1], f[3 * j + 2]);
        a.set([P.x, P.y, P.z], 3 * j);
      }
      surfaces[i].attributes.position.needsUpdate = true;
      surfaces[i].computeBoundingSphere();
    });
    m.belts.forEach((b, i) => {
      const f = b.frames[k];
      const a = belts[i].attributes.position.array;
      const P = toFrame(k, f[0], f[1], f[2]), Q = toFrame(k, f[3], f[4], f[5]);
      a.set([P.x, P.y, P.z, Q.x, Q.y, Q.z]);
      belts[i].attributes.position.needsUpdate = true;
      belts[i].computeBoundingSphere();
    });
    const v = m.vehicle[k];
    const o = toFrame(k, v.p[0], v.p[1], v.p[2]);
    const ax = [0, 1, 2].map((r) => toFrame(k, v.p[0] + v.R[3 * r], v.p[1] + v.R[3 * r + 1], v.p[2] + v.R[3 * r + 2]).sub(o));
    axes.matrix.set(ax[0].x, ax[1].x, ax[2].x, o.x, ax[0].y, ax[1].y, ax[2].y, o.y, ax[0].z, ax[1].z, ax[2].z, o.z, 0, 0, 0, 1);
    axes.matrixWorldNeedsUpdate = true;
    slider.value = String(k);
    timeLabel.textContent = 'T = ' + m.times[k].toFixed(4) + ' s';
    renderer.render(scene, camera);
  }

  // Aim at the first frame's figure from its right side, a little above and in front.
  show(0);
  const box = new THREE.Box3();
  for (const l of m.lines) {
    const p = m.guy[0][l[0] - 1];
    if (!(l[3] && p[0] === 0 && p[1] === 0 && p[2] === 0)) box.expandByPoint(toFrame(0, p[0], p[1], p[2]));
  }
  const center = box.getCenter(new THREE.Vector3());
  const size = Math.max(20, box.getSize(new THREE.Vector3()).length());
  controls.target.copy(center);
  camera.position.copy(center).add(new THREE.Vector3(0.5 * size, 0.35 * size, 1.6 * size));
  controls.update();
  controls.addEventListener('change', () => renderer.render(scene, camera));
  renderer.render(scene, camera);

  const play = document.getElementById('play');
  let last = 0;
  function tick(now) {
    if (!view.playing) return;
    if (now - last > 1000 / 15) {
      last = now;
      show((view.frame + 1) % m.times.length);
    }
    requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    view.playing = !view.playing;
    play.textContent = view.playing ? 'Pause' : 'Play';
    if (view.playing) requestAnimationFrame(tick);
  });
  slider.addEventListener('input', () => show(Number(slider.value)));
  if (relative) relative.addEventListener('change', () => show(view.frame));
  view.show = show;
}

// ---- Self-check (used by the headless browser test) -----------------------------------------

function nonBlank(ctx, w, h) {
  const d = ctx.getImageData(0, 0, w, h).data;
  let inked = 0;
  for (let i = 0; i < d.length; i += 4) {
    const a = d[i + 3];
    if (a > 0 && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) ++inked;
  }
  return inked;
}

function selfCheck() {
  const out = { charts: charts.length, chartsDrawn: 0, viewPixels: 0, frames: 0 };
  // Test overlays (ISO/TS 18571 comparison): their charts and the ratings table's rows.
  out.testCharts = document.querySelectorAll('[id^="chart-test-"]').length;
  out.ratingsRows = Math.max(0, document.querySelectorAll('#ratings tr').length - 1);
  for (const u of charts) {
    const c = u.ctx.canvas;
    if (nonBlank(u.ctx, c.width, c.height) > 50) ++out.chartsDrawn;
  }
  if (view.renderer) {
    const src = view.renderer.domElement;
    const copy = document.createElement('canvas');
    copy.width = src.width;
    copy.height = src.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(src, 0, 0);
    out.viewPixels = nonBlank(ctx, copy.width, copy.height);
    out.frames = Number(document.getElementById('scrub').max) + 1;
  }
  return out;
}

function main() {
  const style = document.createElement('style');
  style.textContent = uplotCss;
  document.head.appendChild(style);
  const data = JSON.parse(document.getElementById('hsri3d-data').textContent);
  // A study's report (hsri3d study report) is drawn by study.js from the same bundle.
  if (data.kind === 'study') {
    buildStudy(data);
    document.body.setAttribute('data-ready', '1');
    return;
  }
  buildCharts(data);
  buildView(data);
  window.hsri3dReport = { selfCheck, show: (k) => view.show && view.show(k) };
  document.body.setAttribute('data-ready', '1');
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
