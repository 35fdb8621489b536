// The catalog page's script: a motion library, one motion per row as its
// full-frame comic, as in the paper's motion database browser (§6.1).
//
// It reads the data that `dyncomic catalog -o PAGE.html` embedded
// (docs/catalog.md): the page's data (titles, descriptions, tags, the look)
// and one element per row holding that motion's tree, parsed only when the
// row is first drawn. Each row starts as the comic the book prints (§6.3's
// choice for the rows of the content width) and is lengthened and
// shortened along §6.1's sequence: the comic of k panels is the root after
// the first k − 1 expansions of the embedded order, `comic --panels k`'s
// cut. Rows have one height, so the rows in view are known without drawing
// any: only those within a screen of the window are in the document.
// Nothing here loads anything: the page works from disk, offline.
(function () {
  'use strict';

  const D = JSON.parse(document.getElementById('dyncomic-data').textContent);
  const look = D.look;
  const rules = D.rows;
  const motions = D.motions;
  const { css, sceneMarkup } = dyncomicDrawing(look);
  const sources = document.querySelectorAll('script.dyncomic-row');
  const PX_PER_PT = 4 / 3;  // CSS: 96 px to the inch, 72 pt
  // The catalog layouts' 28 mm panel against the explorer's 40 mm one: a
  // library is browsed with more rows on screen.
  const CATALOG_PANEL_SCALE = 28 / 40;
  const panelHeight = Math.round(rules.panel_height * CATALOG_PANEL_SCALE * PX_PER_PT);
  const gutter = Math.round(rules.gutter * PX_PER_PT);
  const pad = (look.padding + look.frame / 2) * PX_PER_PT;
  // A row: its heading, the strip (the panels and a scroll bar's room), the
  // line of its description and tags, and a gap.
  const HEADING_PX = 22, STRIP_ROOM_PX = 10, ABOUT_PX = 18, ROW_GAP_PX = 8;
  const ROW_PX = HEADING_PX + panelHeight + STRIP_ROOM_PX + ABOUT_PX + ROW_GAP_PX;
  const EDGE_PX = 16;
  // Dragging a row's edge this many CSS pixels lengthens or shortens it by one panel.
  const DRAG_PX_PER_PANEL = 24;

  const rowsView = document.getElementById('rows');
  const filterBox = document.getElementById('filter');
  const countText = document.getElementById('count');

  // ---- the rows' state: their trees (read when first drawn) and lengths ----
  const trees = new Array(motions.length).fill(null);
  // The comic's length on §6.1's sequence; 0: still the first view.
  const lengths = new Int32Array(motions.length);

  function checkRow(row) {
    const i = Number(row);
    if (!Number.isInteger(i) || i < 0 || i >= motions.length) throw new RangeError('no row ' + row);
    return i;
  }

  function tree(i) {
    let t = trees[i];
    if (t) return t;
    t = JSON.parse(sources[i].textContent);
    t.leaves = (t.nodes.length + 1) / 2;
    t.expanded = new Uint8Array(t.nodes.length);
    t.markup = new Map();  // node → its picture's SVG markup
    trees[i] = t;
    return t;
  }

  const lengthOf = (i) => lengths[i] || tree(i).first_view.length;

  // The displayed nodes of row i, in time order.
  function shownOf(i) {
    const t = tree(i);
    if (!lengths[i]) return t.first_view;
    dyncomicExpandSequence(t.expanded, t.order, lengths[i]);
    return dyncomicDisplayed(t.nodes, t.root, t.expanded);
  }

  function setLength(i, k) {
    const t = tree(i);
    lengths[i] = Math.max(1, Math.min(t.leaves, Math.round(Number(k)) || 1));
    const e = drawnRows.get(i);
    if (e) drawStrip(e, i);
    return lengths[i];
  }

  const seconds = (frames, frameTime) => (frames * frameTime).toFixed(frames * frameTime < 10 ? 2 : 1) + ' s';

  // ---- drawing a row ----
  function pictureOf(t, n) {
    let m = t.markup.get(n);
    if (m === undefined) {
      m = sceneMarkup(t.nodes[n].s, (panelHeight - 2 * pad) / PX_PER_PT);
      t.markup.set(n, m);
    }
    return m;
  }

  // The panels of row i at their widths (compose/panel_width.h: the height ×
  // the aspect within its bounds), justified to the strip as the planner
  // justifies a row (at most max_row_stretch; shrunk no more than to
  // min_row_scale, beyond which the strip scrolls).
  function drawStrip(e, i) {
    const t = tree(i);
    const shown = shownOf(i);
    const room = Math.max(panelHeight, rowsView.clientWidth - EDGE_PX - 4);
    const widths = shown.map((n) => {
      let a = t.nodes[n].a;
      if (!(a > 0) || !isFinite(a)) a = 1;
      return panelHeight * Math.min(Math.max(a, rules.min_aspect), rules.max_aspect);
    });
    let sum = 0;
    for (const w of widths) sum += w;
    let scale = Math.min(rules.max_row_stretch, (room - gutter * (shown.length - 1)) / sum);
    if (scale < rules.min_row_scale) scale = 1;
    const frame = look.frame * PX_PER_PT;
    const box = 'height:' + panelHeight + 'px;background:' + css(look.fill) + ';border:' + frame + 'px solid ' +
                (frame > 0 ? css(look.frame_color) : 'transparent') + ';border-radius:' + look.corner * PX_PER_PT + 'px';
    let html = '';
    shown.forEach((n, j) => {
      const node = t.nodes[n];
      const w = Math.floor(widths[j] * scale);
      html += '<div class="panel" data-node="' + n + '" title="frames ' + node.f + '–' + node.l + '" style="' + box + ';width:' + w +
              'px;margin-right:' + (j + 1 < shown.length ? gutter : 0) + 'px"><svg xmlns="http://www.w3.org/2000/svg" aria-hidden="true" viewBox="0 0 ' +
              node.s.w + ' ' + node.s.h + '" preserveAspectRatio="xMidYMid meet" style="left:' + (pad - frame) + 'px;top:' + (pad - frame) +
              'px;width:calc(100% - ' + 2 * (pad - frame) + 'px);height:calc(100% - ' + 2 * (pad - frame) +
              'px)"><g fill="none" stroke-linecap="round" stroke-linejoin="round">' + pictureOf(t, n) + '</g></svg></div>';
    });
    e._panels.innerHTML = html;
    const k = shown.length;
    e._value.textContent = k + ' / ' + t.leaves;
    e._edge.setAttribute('aria-valuenow', k);
    e._edge.setAttribute('aria-valuemax', t.leaves);
    e._edge.setAttribute('aria-valuetext', k + ' panels of ' + t.leaves);
    e._shorter.disabled = k <= 1;
    e._longer.disabled = k >= t.leaves;
  }

  function textElement(tag, className, text) {
    const e = document.createElement(tag);
    if (className) e.className = className;
    e.textContent = text;
    return e;
  }

  function rowElement(i) {
    const m = motions[i];
    const e = document.createElement('article');
    e.className = 'row';
    e.dataset.row = i;
    e.style.height = ROW_PX + 'px';
    e.setAttribute('aria-label', m.title);
    const heading = document.createElement('div');
    heading.className = 'heading';
    heading.appendChild(textElement('h2', '', m.title));
    heading.appendChild(textElement('span', 'meta', (m.section ? m.section + ' · ' : '') + seconds(m.frame_count, m.frame_time) + ' · ' +
                                    m.frame_count + ' frames'));
    const length = document.createElement('span');
    length.className = 'length';
    length.setAttribute('role', 'group');
    length.setAttribute('aria-label', 'Length of the comic of ' + m.title);
    const shorter = textElement('button', 'shorter', '−');
    shorter.type = 'button';
    shorter.setAttribute('aria-label', 'Shorten the comic of ' + m.title + ' by one panel');
    const value = textElement('output', '', '');
    const longer = textElement('button', 'longer', '+');
    longer.type = 'button';
    longer.setAttribute('aria-label', 'Lengthen the comic of ' + m.title + ' by one panel');
    length.append(shorter, value, longer);
    heading.appendChild(length);
    const strip = document.createElement('div');
    strip.className = 'strip';
    strip.style.height = panelHeight + STRIP_ROOM_PX + 'px';
    strip.style.display = 'flex';
    const panels = document.createElement('div');
    panels.className = 'panels';
    panels.style.display = 'flex';
    panels.style.flex = 'none';
    const edge = document.createElement('div');
    edge.className = 'edge';
    edge.style.height = panelHeight + 'px';
    edge.style.flex = 'none';
    edge.tabIndex = 0;
    edge.setAttribute('role', 'slider');
    edge.setAttribute('aria-label', 'Drag to lengthen or shorten the comic of ' + m.title + ' (arrow keys)');
    edge.setAttribute('aria-valuemin', 1);
    strip.append(panels, edge);
    const about = document.createElement('p');
    about.className = 'about';
    const parts = [];
    if (m.description) parts.push(textElement('span', 'description', m.description));
    if (m.tags) parts.push(textElement('span', 'tags', m.tags));
    for (const [name, text] of m.columns) if (text) parts.push(textElement('span', 'column', name + ': ' + text));
    parts.forEach((p, j) => { if (j) about.appendChild(document.createTextNode(' · ')); about.appendChild(p); });
    e.append(heading, strip, about);
    e._panels = panels;
    e._edge = edge;
    e._value = value;
    e._shorter = shorter;
    e._longer = longer;

    shorter.addEventListener('click', () => setLength(i, lengthOf(i) - 1));
    longer.addEventListener('click', () => setLength(i, lengthOf(i) + 1));
    edge.addEventListener('keydown', (event) => {
      const steps = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10 };
      let k = null;
      if (event.key in steps) k = lengthOf(i) + steps[event.key];
      else if (event.key === 'Home') k = 1;
      else if (event.key === 'End') k = tree(i).leaves;
      if (k === null) return;
      event.preventDefault();
      setLength(i, k);
    });
    let dragFrom = null;
    edge.addEventListener('pointerdown', (event) => {
      dragFrom = { x: event.clientX, k: lengthOf(i) };
      edge.setPointerCapture(event.pointerId);
      event.preventDefault();
    });
    edge.addEventListener('pointermove', (event) => {
      if (!dragFrom) return;
      const k = dragFrom.k + Math.round((event.clientX - dragFrom.x) / DRAG_PX_PER_PANEL);
      if (k !== lengthOf(i)) setLength(i, k);
    });
    const endDrag = () => { dragFrom = null; };
    edge.addEventListener('pointerup', endDrag);
    edge.addEventListener('pointercancel', endDrag);
    drawStrip(e, i);
    return e;
  }

  // ---- the rows in view (virtualised) ----
  let visible = motions.map((_, i) => i);  // the rows the filter keeps, in order
  const drawnRows = new Map();             // row → its element, for the rows in the document

  function placeRows() {
    rowsView.style.height = visible.length * ROW_PX + 'px';
    attachInView();
  }

  // The rows within a screen's height above and below the window are in
  // the document; the others are not (a focused row stays while it is kept).
  function attachInView() {
    const offset = rowsView.getBoundingClientRect().top;
    const screen = window.innerHeight;
    const first = Math.max(0, Math.floor((-offset - screen) / ROW_PX));
    const last = Math.min(visible.length - 1, Math.floor((-offset + 2 * screen) / ROW_PX));
    const want = new Map();
    for (let p = first; p <= last; ++p) want.set(visible[p], p);
    for (const [i, e] of drawnRows) {
      if (want.has(i)) continue;
      if (e.contains(document.activeElement) && keptRow(i)) continue;
      e.remove();
      drawnRows.delete(i);
    }
    for (const [i, p] of want) {
      let e = drawnRows.get(i);
      if (!e) {
        e = rowElement(i);
        drawnRows.set(i, e);
      }
      const top = p * ROW_PX + 'px';
      if (e.style.top !== top) e.style.top = top;
      if (!e.isConnected) rowsView.appendChild(e);
    }
  }
  let keptSet = new Set(visible);
  const keptRow = (i) => keptSet.has(i);

  let scrollQueued = false;
  window.addEventListener('scroll', () => {
    if (scrollQueued) return;
    scrollQueued = true;
    requestAnimationFrame(() => { scrollQueued = false; attachInView(); });
  }, { passive: true });
  let resizeQueued = false;
  let lastWidth = rowsView.clientWidth;
  window.addEventListener('resize', () => {
    if (resizeQueued) return;
    resizeQueued = true;
    requestAnimationFrame(() => {
      resizeQueued = false;
      if (rowsView.clientWidth !== lastWidth) {
        lastWidth = rowsView.clientWidth;
        for (const [i, e] of drawnRows) drawStrip(e, i);
      }
      attachInView();
    });
  });

  // ---- the filter: every word typed in the title, description or tags ----
  const haystacks = motions.map((m) => (m.title + '\n' + m.description + '\n' + m.tags).toLowerCase());
  function applyFilter() {
    const words = filterBox.value.toLowerCase().split(/\s+/).filter((w) => w.length > 0);
    visible = [];
    motions.forEach((_, i) => { if (words.every((w) => haystacks[i].includes(w))) visible.push(i); });
    keptSet = new Set(visible);
    countText.textContent = visible.length === motions.length
      ? motions.length + (motions.length === 1 ? ' motion' : ' motions')
      : visible.length + ' of ' + motions.length + ' motions';
    placeRows();
  }
  let filterQueued = false;
  filterBox.addEventListener('input', () => {
    if (filterQueued) return;
    filterQueued = true;
    requestAnimationFrame(() => { filterQueued = false; applyFilter(); });
  });

  // ---- motions left out ----
  if (D.not_included.length) {
    const details = document.getElementById('not-included');
    details.hidden = false;
    details.querySelector('summary').textContent = 'Not included: ' + D.not_included.length +
      (D.not_included.length === 1 ? ' motion' : ' motions') + ' that could not be read';
    const list = details.querySelector('ul');
    for (const message of D.not_included) list.appendChild(textElement('li', '', message));
  }

  // ---- the script API (docs/explorer.md, the catalog page) ----
  window.dyncomic = Object.freeze({
    count: () => motions.length,
    shown: () => visible.slice(),
    drawn: () => [...drawnRows.keys()].sort((a, b) => a - b),
    filter: (text) => { filterBox.value = text == null ? '' : String(text); applyFilter(); return visible.length; },
    motion: (row) => {
      const m = motions[checkRow(row)];
      return { title: m.title, path: m.path, description: m.description, tags: m.tags, section: m.section,
               frame_count: m.frame_count, frame_time: m.frame_time };
    },
    panels: (row) => {
      const i = checkRow(row);
      const t = tree(i);
      return shownOf(i).map((n) => ({ node: n, first: t.nodes[n].f, last: t.nodes[n].l }));
    },
    length: (row) => lengthOf(checkRow(row)),
    leafCount: (row) => tree(checkRow(row)).leaves,
    setLength: (row, k) => setLength(checkRow(row), k),
    scrollTo: (row) => {
      const p = visible.indexOf(checkRow(row));
      if (p < 0) return false;
      window.scrollTo(0, window.scrollY + rowsView.getBoundingClientRect().top + p * ROW_PX -
                      document.querySelector('header').offsetHeight);
      attachInView();
      return true;
    },
  });

  applyFilter();
  performance.mark('dyncomic-interactive');
})();
