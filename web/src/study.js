// The study report (hsri3d study report): the table of runs (sortable), each response against
// each parameter, histograms, correlations, the tornado chart of standardized rank regression
// coefficients and the Sobol indices of a Saltelli design. Drawn as inline SVG from the data in
// <script id="hsri3d-data"> (kind "study"); nothing is fetched.

// The SVG namespace, taken from an <svg> element the HTML parser made (the page names no
// address at all, not even a namespace's).
const SVG = (() => {
  const holder = document.createElement('div');
  holder.innerHTML = '<svg></svg>';
  return holder.firstChild.namespaceURI;
})();
const BLUE = '#1f59bf';
const ORANGE = '#d9540d';

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function svg(tag, attrs = {}, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function header(c) {
  return c.unit ? c.name + ' [' + c.unit + ']' : c.name;
}

function fmt(v) {
  if (v === null || v === undefined) return '';
  if (typeof v !== 'number') return String(v);
  return Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(4) : v.toPrecision(6).replace(/\.?0+$/, '');
}

// ---- Table of runs --------------------------------------------------------------------------

const table = { body: null, rows: [], key: null, ascending: true };

function cellValue(run, col) {
  if (col.kind === 'run') return run.run;
  if (col.kind === 'status') return run.status;
  if (col.kind === 'parameter') return run.values[col.index];
  return run.responses[col.index];
}

function sortBy(col) {
  table.ascending = table.key === col ? !table.ascending : true;
  table.key = col;
  const sign = table.ascending ? 1 : -1;
  table.rows.sort((a, b) => {
    const x = cellValue(a.run, col), y = cellValue(b.run, col);
    if (x === y) return a.run.run - b.run.run;
    if (x === null || x === undefined) return 1;  // empty cells last either way
    if (y === null || y === undefined) return -1;
    return (x < y ? -1 : 1) * sign;
  });
  for (const r of table.rows) table.body.appendChild(r.tr);
}

function buildTable(data, host) {
  const cols = [
    { kind: 'run', title: 'run' },
    { kind: 'status', title: 'status' },
    ...data.parameters.map((p, i) => ({ kind: 'parameter', index: i, title: header(p) })),
    ...data.responses.map((r, i) => ({ kind: 'response', index: i, title: header(r) })),
  ];
  const t = el('table', { id: 'runs-table', class: 'sortable' });
  const head = el('tr');
  cols.forEach((c, i) => {
    const th = el('th', { 'data-col': String(i), title: 'sort' }, c.title);
    th.style.cursor = 'pointer';
    th.addEventListener('click', () => sortBy(c));
    head.appendChild(th);
  });
  head.appendChild(el('th', {}, 'report'));
  const thead = el('thead');
  thead.appendChild(head);
  t.appendChild(thead);
  table.body = el('tbody');
  t.appendChild(table.body);
  for (const run of data.runs) {
    const tr = el('tr', { 'data-run': String(run.run) });
    for (const c of cols) tr.appendChild(el('td', {}, fmt(cellValue(run, c))));
    const td = el('td');
    if (run.report) td.appendChild(el('a', { href: run.report, class: 'run-report' }, 'open'));
    else td.title = 'hsri3d study report DB -o FILE --run-reports ' + run.run;
    if (run.message) tr.title = run.message;
    tr.appendChild(td);
    table.body.appendChild(tr);
    table.rows.push({ run, tr });
  }
  host.appendChild(t);
}

// ---- Charts ---------------------------------------------------------------------------------

function range(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!isFinite(lo)) return [0, 1];
  if (lo === hi) return [lo - 0.5, hi + 0.5];
  const pad = 0.04 * (hi - lo);
  return [lo - pad, hi + pad];
}

const W = 260, H = 190, L = 52, B = 34, T = 18, R = 8;

function frame(title, xLabel, yLabel, xr, yr) {
  const s = svg('svg', { width: W, height: H, viewBox: `0 0 ${W} ${H}`, class: 'plot' });
  s.appendChild(svg('rect', { x: L, y: T, width: W - L - R, height: H - T - B, fill: 'none', stroke: '#999' }));
  s.appendChild(svg('text', { x: L, y: 12, 'font-size': 11 }, title));
  s.appendChild(svg('text', { x: (L + W - R) / 2, y: H - 4, 'font-size': 10, 'text-anchor': 'middle' }, xLabel));
  s.appendChild(svg('text', { x: 10, y: (T + H - B) / 2, 'font-size': 10, 'text-anchor': 'middle', transform: `rotate(-90 10 ${(T + H - B) / 2})` }, yLabel));
  // The axes' ends, to four digits (the ranges are padded by 4 % beyond the data).
  const tick = (v) => String(+v.toPrecision(4));
  for (const [v, x] of [[xr[0], L], [xr[1], W - R]])
    s.appendChild(svg('text', { x, y: H - B + 12, 'font-size': 9, 'text-anchor': x === L ? 'start' : 'end' }, tick(v)));
  for (const [v, y] of [[yr[0], H - B], [yr[1], T + 8]])
    s.appendChild(svg('text', { x: L - 3, y, 'font-size': 9, 'text-anchor': 'end' }, tick(v)));
  const px = (v) => L + ((v - xr[0]) / (xr[1] - xr[0])) * (W - L - R);
  const py = (v) => H - B - ((v - yr[0]) / (yr[1] - yr[0])) * (H - T - B);
  return { s, px, py };
}

const drawn = { scatters: 0, points: 0, histograms: 0, bars: 0, tornadoBars: 0 };

function buildScatters(data, host) {
  data.responses.forEach((resp, r) => {
    const group = el('details', { open: '' });
    group.appendChild(el('summary', {}, header(resp)));
    const row = el('div', { class: 'plots' });
    data.parameters.forEach((par, p) => {
      const pts = data.runs.filter((run) => run.responses[r] !== null).map((run) => [run.values[p], run.responses[r], run.run]);
      const f = frame(resp.name + ' vs ' + par.name, header(par), header(resp), range(pts.map((q) => q[0])), range(pts.map((q) => q[1])));
      for (const [x, y, n] of pts) {
        const c = svg('circle', { cx: f.px(x).toFixed(1), cy: f.py(y).toFixed(1), r: 2.4, fill: BLUE, 'fill-opacity': 0.7, class: 'point' });
        c.appendChild(svg('title', {}, 'run ' + n + ': ' + fmt(x) + ', ' + fmt(y)));
        f.s.appendChild(c);
        ++drawn.points;
      }
      row.appendChild(f.s);
      ++drawn.scatters;
    });
    group.appendChild(row);
    host.appendChild(group);
  });
}

function histogram(title, label, values) {
  const xr = range(values);
  const bins = Math.max(5, Math.min(30, Math.round(Math.sqrt(values.length))));
  const counts = new Array(bins).fill(0);
  for (const v of values) counts[Math.min(bins - 1, Math.floor(((v - xr[0]) / (xr[1] - xr[0])) * bins))]++;
  const f = frame(title, label, 'runs', xr, [0, Math.max(1, ...counts)]);
  counts.forEach((c, i) => {
    const x0 = f.px(xr[0] + ((xr[1] - xr[0]) * i) / bins), x1 = f.px(xr[0] + ((xr[1] - xr[0]) * (i + 1)) / bins);
    const y = f.py(c);
    const bar = svg('rect', { x: x0.toFixed(1), y: y.toFixed(1), width: Math.max(0.5, x1 - x0 - 1).toFixed(1), height: (f.py(0) - y).toFixed(1), fill: ORANGE, class: 'bar' });
    bar.appendChild(svg('title', {}, c + ' runs'));
    f.s.appendChild(bar);
    ++drawn.bars;
  });
  ++drawn.histograms;
  return f.s;
}

function buildHistograms(data, host) {
  const row = el('div', { class: 'plots' });
  data.responses.forEach((resp, r) => {
    const values = data.runs.map((run) => run.responses[r]).filter((v) => v !== null);
    row.appendChild(histogram(resp.name, header(resp), values));
  });
  data.parameters.forEach((par, p) => row.appendChild(histogram(par.name, header(par), data.runs.map((run) => run.values[p]))));
  host.appendChild(row);
}

function shade(v) {
  if (v === null) return '#fff';
  const a = Math.min(1, Math.abs(v));
  return v >= 0 ? `rgba(31, 89, 191, ${0.6 * a})` : `rgba(217, 84, 13, ${0.6 * a})`;
}

function buildCorrelation(data, host) {
  const t = el('table', { id: 'correlation-matrix' });
  const head = el('tr');
  head.appendChild(el('th', {}, 'response'));
  head.appendChild(el('th', {}, ''));
  for (const p of data.parameters) head.appendChild(el('th', {}, header(p)));
  t.appendChild(head);
  data.responses.forEach((resp, r) => {
    for (const [name, m] of [['Pearson', data.pearson], ['Spearman', data.spearman]]) {
      const tr = el('tr');
      tr.appendChild(el('th', {}, header(resp)));
      tr.appendChild(el('td', {}, name));
      m[r].forEach((v) => {
        const td = el('td', { class: 'corr' }, v === null ? '-' : v.toFixed(3));
        td.style.background = shade(v);
        tr.appendChild(td);
      });
      t.appendChild(tr);
    }
  });
  host.appendChild(t);
}

function buildTornado(data, host) {
  const row = el('div', { class: 'plots' });
  data.srrc.forEach((entry) => {
    const items = entry.srrc.map((v, p) => ({ v, name: data.parameters[p].name })).filter((x) => x.v !== null);
    items.sort((a, b) => Math.abs(b.v) - Math.abs(a.v));
    const h = 26 + 22 * Math.max(1, items.length);
    const s = svg('svg', { width: 340, height: h, viewBox: `0 0 340 ${h}`, class: 'tornado' });
    const r2 = entry.r2 === null ? '-' : entry.r2.toFixed(2);
    s.appendChild(svg('text', { x: 4, y: 12, 'font-size': 11 }, entry.response + ' (R² ' + r2 + ', ' + entry.runs + ' runs)'));
    const mid = 220, half = 110;
    s.appendChild(svg('line', { x1: mid, y1: 18, x2: mid, y2: h, stroke: '#999' }));
    items.forEach((it, i) => {
      const y = 22 + 22 * i;
      const w = Math.min(1, Math.abs(it.v)) * half;
      s.appendChild(svg('text', { x: mid - half - 4, y: y + 12, 'font-size': 10, 'text-anchor': 'end' }, it.name));
      const bar = svg('rect', { x: (it.v >= 0 ? mid : mid - w).toFixed(1), y, width: w.toFixed(1), height: 16, fill: it.v >= 0 ? BLUE : ORANGE, class: 'tornado-bar' });
      bar.appendChild(svg('title', {}, it.name + ': ' + it.v.toFixed(3)));
      s.appendChild(bar);
      ++drawn.tornadoBars;
    });
    row.appendChild(s);
  });
  host.appendChild(row);
}

function buildSobol(data, host) {
  if (!data.sobol || !host) return;
  const t = el('table', { id: 'sobol-indices' });
  const head = el('tr');
  head.appendChild(el('th', {}, 'response'));
  head.appendChild(el('th', {}, 'index'));
  for (const p of data.parameters) head.appendChild(el('th', {}, p.name));
  head.appendChild(el('th', {}, 'base points'));
  t.appendChild(head);
  for (const s of data.sobol) {
    for (const [name, list] of [['S (first order)', s.first], ['ST (total)', s.total]]) {
      const tr = el('tr', { class: 'sobol-row' });
      tr.appendChild(el('th', {}, s.response));
      tr.appendChild(el('td', {}, name));
      for (const v of list) {
        const td = el('td', {}, v === null ? '-' : v.toFixed(3));
        td.style.background = shade(v === null ? null : Math.max(0, Math.min(1, v)));
        tr.appendChild(td);
      }
      tr.appendChild(el('td', {}, String(s.base_points)));
      t.appendChild(tr);
    }
  }
  host.appendChild(t);
}

const STYLE = `
.plots { display: flex; flex-wrap: wrap; gap: 8px; }
svg.plot, svg.tornado { border: 1px solid #eee; background: #fff; }
#runs-table { max-height: 32em; display: block; overflow: auto; }
#runs-table th { position: sticky; top: 0; }
td.corr { text-align: right; }
`;

// What the headless browser test checks: what was drawn, and that sorting sorts.
function selfCheck() {
  const out = { ...drawn };
  out.rows = document.querySelectorAll('#runs-table tbody tr').length;
  out.links = document.querySelectorAll('a.run-report').length;
  out.correlationCells = document.querySelectorAll('#correlation-matrix td.corr').length;
  out.sobolRows = document.querySelectorAll('#sobol-indices tr.sobol-row').length;
  out.svgCircles = document.querySelectorAll('circle.point').length;
  return out;
}

// The values of column `i` of the table, top to bottom (for the sort check).
function column(i) {
  return Array.from(document.querySelectorAll('#runs-table tbody tr')).map((tr) => tr.children[i].textContent);
}

export function buildStudy(data) {
  const style = document.createElement('style');
  style.textContent = STYLE;
  document.head.appendChild(style);
  buildTable(data, document.getElementById('run-table'));
  buildScatters(data, document.getElementById('scatters'));
  buildHistograms(data, document.getElementById('histogram-charts'));
  buildCorrelation(data, document.getElementById('correlation-table'));
  buildTornado(data, document.getElementById('tornado'));
  buildSobol(data, document.getElementById('sobol-table'));
  window.hsri3dStudy = {
    selfCheck,
    column,
    sort: (i) => document.querySelectorAll('#runs-table thead th')[i].click(),
  };
}
