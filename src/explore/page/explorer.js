// The explorer page's script: the dynamic comic of one motion (§6).
//
// It reads the data that `dyncomic explore` embedded (docs/explorer.md) and
// repeats, on screen, what the command line computes:
// - the comic of k panels is the root after the first k − 1 expansions of
//   the embedded expansion order, the order in which compose/'s lengthening
//   rule (§6.1) unfolds the tree — so it is `comic --panels k`'s cut;
// - rows are wrapped by the dynamic programme of §6.3 (compose/row_wrapping.h):
//   the row count free, rows that justification would shrink below the
//   embedded min_row_scale not allowed, the sum of squared differences
//   between row width and natural row length least;
// - scenes are drawn as the renderer draws them (draw.js), in
//   the template's colours and line widths.
// Nothing here loads anything: the page works from disk, offline.
(function () {
  'use strict';

  const D = JSON.parse(document.getElementById('dyncomic-data').textContent);
  const nodes = D.nodes;
  const order = D.order;
  const look = D.look;
  const { css, num, sceneMarkup, MIN_LIMB } = dyncomicDrawing(look);
  const rules = D.rows;
  const leafCount = (nodes.length + 1) / 2;
  const SVG = 'http://www.w3.org/2000/svg';
  const PX_PER_PT = 4 / 3;  // CSS: 96 px to the inch, 72 pt
  // The drag handle: this many CSS pixels of drag lengthen or shorten by one panel.
  const DRAG_PX_PER_PANEL = 24;

  // ---- state: which internal nodes are expanded ----
  const expanded = new Uint8Array(nodes.length);
  // The rank of each internal node in the expansion order (−1 for leaves).
  const rank = new Int32Array(nodes.length).fill(-1);
  order.forEach((n, i) => { rank[n] = i; });
  // Whether the state is the sequence's comic of `onSequence` panels
  // (setLength), so + and − step along the sequence exactly.
  let onSequence = 0;
  let playhead = 0;
  let hovered = -1;

  const isLeaf = (n) => nodes[n].c === null;

  // The displayed nodes, depth first (compose/complexity_cuts: collect_displayed).
  const displayed = () => dyncomicDisplayed(nodes, D.root, expanded);

  function setLength(k) {
    k = Math.max(1, Math.min(leafCount, Math.round(Number(k)) || 1));
    dyncomicExpandSequence(expanded, order, k);
    onSequence = k;
    update();
  }

  // The displayed internal node of greatest complexity (ties: earlier frames,
  // then the lower index): the lengthening rule of §6.1.
  function mostComplexShown(shown) {
    let best = -1;
    for (const n of shown) {
      if (isLeaf(n)) continue;
      if (best < 0) { best = n; continue; }
      const a = nodes[n], b = nodes[best];
      const ca = a.x ?? 0, cb = b.x ?? 0;
      if (ca > cb || (ca === cb && (a.f < b.f || (a.f === b.f && n < best)))) best = n;
    }
    return best;
  }

  // The collapsible node (expanded, both children shown) of least complexity:
  // the shortening rule of §6.1.
  function leastComplexCollapsible(shown) {
    const set = new Set(shown);
    let best = -1;
    for (const n of shown) {
      const p = nodes[n].p;
      if (p < 0 || !set.has(nodes[p].c[0]) || !set.has(nodes[p].c[1])) continue;
      if (best < 0 || (nodes[p].x ?? 0) < (nodes[best].x ?? 0) ||
          ((nodes[p].x ?? 0) === (nodes[best].x ?? 0) && rank[p] > rank[best])) best = p;
    }
    return best;
  }

  function lengthen() {
    if (onSequence) return setLength(onSequence + 1);
    const n = mostComplexShown(displayed());
    if (n >= 0) { expanded[n] = 1; update(); }
  }

  function shorten() {
    if (onSequence) return setLength(onSequence - 1);
    const n = leastComplexCollapsible(displayed());
    if (n >= 0) { expanded[n] = 0; update(); }
  }

  function checkNode(node) {
    const n = Number(node);
    if (!Number.isInteger(n) || n < 0 || n >= nodes.length) throw new RangeError('no node ' + node);
    return n;
  }

  // Expands a displayed internal node into its two children.
  function expand(node) {
    const n = checkNode(node);
    if (isLeaf(n) || expanded[n]) return false;
    for (let a = nodes[n].p; a >= 0; a = nodes[a].p) if (!expanded[a]) return false;  // not shown
    expanded[n] = 1;
    onSequence = 0;
    update();
    return true;
  }

  // Collapses an expanded node (its whole subtree) back into one panel; given
  // a displayed node, collapses its parent (the pair it belongs to).
  function collapse(node) {
    let n = checkNode(node);
    if (isLeaf(n) || !expanded[n]) n = nodes[n].p;
    if (n < 0) return false;
    const stack = [n];
    while (stack.length) {
      const m = stack.pop();
      if (isLeaf(m)) continue;
      expanded[m] = 0;
      stack.push(nodes[m].c[0], nodes[m].c[1]);
    }
    onSequence = 0;
    update();
    return true;
  }

  const cutText = (shown) => shown.map((n) => nodes[n].f + '-' + nodes[n].l).join(',');


  // ---- panels: one element per node, made once when first shown ----
  const panelHeight = rules.panel_height * PX_PER_PT;  // CSS px
  const gutter = rules.gutter * PX_PER_PT;
  const elements = new Map();

  const seconds = (frames) => (frames * D.frame_time).toFixed(frames * D.frame_time < 10 ? 2 : 1) + ' s';

  function panelElement(n) {
    let e = elements.get(n);
    if (e) return e;
    const node = nodes[n];
    const s = node.s;
    e = document.createElement('div');
    e.className = 'panel' + (isLeaf(n) ? ' leaf' : '');
    e.tabIndex = 0;
    e.dataset.node = n;
    e.setAttribute('role', 'button');
    e.setAttribute('aria-label', 'Panel of frames ' + node.f + ' to ' + node.l + ' (' + seconds(node.l - node.f + 1) + ')' +
                   (isLeaf(n) ? ', a leaf' : '; Enter expands it into its two children') + '; Backspace collapses it with its neighbour');
    const pad = (look.padding + look.frame / 2) * PX_PER_PT;
    const inner = panelHeight - 2 * pad;
    const frame = look.frame * PX_PER_PT;
    const radius = look.corner * PX_PER_PT;
    // The outer svg is the panel (its width set by the layout); the inner
    // one the picture, fitted and centred in the padding as fit_scene does.
    // The box is the panel (its width set by the layout; the frame's stroke
    // inside it, as the renderer draws it); the picture in it keeps its size
    // at the panel's height, centred (fit_scene), and is scaled down by a
    // transform only where a row is shrunk: a new width lays out no picture.
    const pw = inner * s.w / Math.max(1, s.h);
    e._pw = pw;
    e.innerHTML =
      '<div class="box" style="height:' + panelHeight + 'px;background:' + css(look.fill) + ';border:' + frame + 'px solid ' +
      (frame > 0 ? css(look.frame_color) : 'transparent') + ';border-radius:' + radius + 'px">' +
      '<svg class="picture" xmlns="' + SVG + '" aria-hidden="true" width="' + num(pw) + '" height="' + num(inner) + '" viewBox="0 0 ' + s.w + ' ' + s.h +
      '"><g class="scene" fill="none" stroke-linecap="round" stroke-linejoin="round"></g><g class="live"></g></svg></div>' +
      '<div class="caption">' + node.f + '–' + node.l + ' · ' + seconds(node.l - node.f + 1) + '</div>';
    if (!isLeaf(n) || node.p >= 0) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'collapse';
      b.textContent = '⊟';
      b.setAttribute('aria-label', 'Collapse frames ' + node.f + ' to ' + node.l + ' with its neighbour into their parent');
      b.addEventListener('click', (event) => { event.stopPropagation(); collapse(n); });
      if (node.p < 0) b.hidden = true;
      e.appendChild(b);
    }
    e.addEventListener('click', () => { if (!isLeaf(n)) expand(n); });
    e.addEventListener('mouseenter', () => { hovered = n; markTimebar(); });
    e.addEventListener('mouseleave', () => { if (hovered === n) { hovered = -1; markTimebar(); } });
    e.addEventListener('focus', () => { hovered = n; markTimebar(); });
    e.addEventListener('blur', () => { if (hovered === n) { hovered = -1; markTimebar(); } });
    e.addEventListener('keydown', (event) => {
      if (event.key === 'Enter' || event.key === ' ') { event.preventDefault(); expandFocused(n); }
      if (event.key === 'Backspace' || event.key === 'Delete') { event.preventDefault(); collapseFocused(n); }
    });
    elements.set(n, e);
    // The picture is drawn when the panel first comes into view: a long
    // motion's comic of hundreds of panels costs only the ones on screen.
    if (viewObserver) viewObserver.observe(e); else drawPicture(e);
    return e;
  }

  function drawPicture(e) {
    if (e._drawn) return;
    e._drawn = true;
    const n = Number(e.dataset.node);
    const inner = panelHeight - 2 * (look.padding + look.frame / 2) * PX_PER_PT;
    e.querySelector('.scene').innerHTML = sceneMarkup(nodes[n].s, inner / PX_PER_PT);
  }

  // Panels within a screen's height of the window are drawn.
  const viewObserver = typeof IntersectionObserver === 'function'
    ? new IntersectionObserver((entries) => {
        for (const entry of entries) {
          if (!entry.isIntersecting) continue;
          drawPicture(entry.target);
          viewObserver.unobserve(entry.target);
        }
      }, { rootMargin: '100% 0px' })
    : null;

  function expandFocused(n) {
    if (isLeaf(n) || !expand(n)) return;
    panelElement(nodes[n].c[0]).focus();
  }

  function collapseFocused(n) {
    const p = nodes[n].p;
    if (p >= 0 && collapse(n)) panelElement(p).focus();
  }

  function setPanelWidth(e, w) {
    if (e._w === w) return;
    e._w = w;
    e.style.width = w + 'px';
    const room = w - 2 * (look.padding + look.frame / 2) * PX_PER_PT;
    const zoom = room < e._pw ? Math.max(0, room) / e._pw : 1;
    if (zoom !== e._zoom) {
      e._zoom = zoom;
      e.querySelector('.picture').style.transform = 'translate(-50%, -50%) scale(' + zoom + ')';
    }
  }

  // ---- rows (§6.3, compose/row_wrapping.h) ----
  // compose/panel_width.h: height × aspect within [min, max] aspect, never
  // wider than the row.
  function naturalWidth(aspect, rowWidth) {
    if (!(aspect > 0) || !isFinite(aspect)) aspect = 1;
    return Math.min(panelHeight * Math.min(Math.max(aspect, rules.min_aspect), rules.max_aspect), rowWidth);
  }

  // The row starts of least Σ (rowWidth − natural length)² over every row
  // count, rows whose panels would shrink below min_row_scale not allowed;
  // ties go to the earlier break, as the planner's programme keeps them.
  function wrapRows(widths, rowWidth) {
    const n = widths.length;
    const reach = new Float64Array(n + 1), shrunk = new Float64Array(n + 1);
    for (let m = 0; m < n; ++m) {
      reach[m + 1] = reach[m] + widths[m] + gutter;
      shrunk[m + 1] = shrunk[m] + widths[m] * rules.min_row_scale + gutter;
    }
    const best = new Float64Array(n + 1).fill(Infinity), split = new Int32Array(n + 1);
    best[0] = 0;
    for (let j = 1; j <= n; ++j) {
      // Rows (i, j] from the longest allowed one: i grows until the row fits.
      let i = j - 1;
      while (i > 0 && shrunk[j] - shrunk[i - 1] - gutter <= rowWidth) --i;
      for (; i < j; ++i) {
        const length = reach[j] - reach[i] - gutter;
        const cost = best[i] + (rowWidth - length) * (rowWidth - length);
        if (cost < best[j]) { best[j] = cost; split[j] = i; }
      }
    }
    const starts = [];
    for (let j = n; j > 0; j = split[j]) starts.push(split[j]);
    return starts.reverse();
  }

  // ---- the page ----
  const comic = document.getElementById('comic');
  const slider = document.getElementById('length');
  const sliderValue = document.getElementById('length-value');
  const command = document.getElementById('command');
  const timebar = document.getElementById('timebar');
  const treeView = document.getElementById('tree');
  const clock = document.getElementById('clock');
  slider.max = leafCount;
  timebar.setAttribute('aria-valuemax', D.frame_count - 1);
  let shown = [];
  let shownSet = new Set();
  const handle = document.createElement('div');
  handle.className = 'handle';
  handle.setAttribute('role', 'slider');
  handle.tabIndex = 0;
  handle.setAttribute('aria-label', 'Drag to lengthen or shorten the comic');
  handle.setAttribute('aria-valuemin', 1);
  handle.setAttribute('aria-valuemax', leafCount);

  // Panels are placed absolutely; only those within a screen's height of
  // the window are in the document (a long motion's comic has hundreds).
  // Re-wrapping moves the attached ones, it does not re-attach them (which
  // would lay out and paint their pictures again).
  const CAPTION_PX = 16, ROW_GAP_PX = 6;
  const attached = new Set();
  let placements = [];  // [element, x, y, width] of every shown panel, in order
  function layoutRows() {
    const style = getComputedStyle(comic);
    const left = parseFloat(style.paddingLeft), top = parseFloat(style.paddingTop);
    const rowWidth = Math.max(panelHeight, comic.clientWidth - left - parseFloat(style.paddingRight) - 16);
    const widths = shown.map((n) => naturalWidth(nodes[n].a, rowWidth));
    const starts = wrapRows(widths, rowWidth);
    const pitch = panelHeight + CAPTION_PX + ROW_GAP_PX;
    placements = [];
    let x = left;
    starts.forEach((start, r) => {
      const end = r + 1 < starts.length ? starts[r + 1] : shown.length;
      // Justification (row_wrapping.h, justify_row): one factor for the
      // row, at most max_row_stretch.
      let sum = 0;
      for (let i = start; i < end; ++i) sum += widths[i];
      const scale = Math.min(rules.max_row_stretch, (rowWidth - gutter * (end - start - 1)) / sum);
      x = left;
      const y = top + r * pitch;
      for (let i = start; i < end; ++i) {
        const w = Math.floor(widths[i] * scale);
        placements.push([shown[i], x, y, w]);
        x += w + gutter;
      }
    });
    handle.style.left = (x - gutter + 4) + 'px';
    handle.style.top = (top + (starts.length - 1) * pitch) + 'px';
    handle.style.height = panelHeight + 'px';
    if (handle.parentNode !== comic) comic.appendChild(handle);
    comic.style.height = (top + starts.length * pitch + parseFloat(style.paddingBottom)) + 'px';
    attachInView();
  }

  // Attaches the panels within a screen's height above and below the window.
  function attachInView() {
    const offset = comic.getBoundingClientRect().top;
    const screen = window.innerHeight;
    const lo = -offset - screen, hi = -offset + 2 * screen;
    const now = new Set();
    for (const [n, x, y, w] of placements) {
      if (y + panelHeight < lo || y > hi) continue;
      const e = panelElement(n);
      setPanelWidth(e, w);
      if (e._x !== x || e._y !== y) {
        e._x = x;
        e._y = y;
        e.style.left = x + 'px';
        e.style.top = y + 'px';
      }
      now.add(e);
      if (!attached.has(e)) comic.appendChild(e);
    }
    // A focused panel still shown stays (focus is not lost by scrolling).
    for (const e of attached) {
      if (!now.has(e) && !(e === document.activeElement && shownSet.has(Number(e.dataset.node)))) e.remove();
    }
    for (const e of attached) if (e.isConnected) now.add(e);
    attached.clear();
    for (const e of now) attached.add(e);
  }
  let scrollQueued = false;
  window.addEventListener('scroll', () => {
    if (scrollQueued) return;
    scrollQueued = true;
    requestAnimationFrame(() => { scrollQueued = false; attachInView(); });
  }, { passive: true });

  function drawTimebar() {
    const w = 1000;
    let out = '<rect x="0" y="4" width="' + w + '" height="18" fill="#f0f0f0"/>';
    // The panels' stretches, alternately shaded: two paths, whatever their number.
    const shades = ['', ''];
    shown.forEach((n, i) => {
      const x0 = nodes[n].f / D.frame_count * w, x1 = (nodes[n].l + 1) / D.frame_count * w;
      shades[i % 2] += 'M' + num(x0) + ' 4h' + num(Math.max(0.5, x1 - x0)) + 'v18h' + num(-Math.max(0.5, x1 - x0)) + 'z';
    });
    out += '<path d="' + shades[0] + '" fill="#bcbcbc"/><path d="' + shades[1] + '" fill="#d6d6d6"/>';
    out += '<rect id="mark" y="2" height="22" fill="' + css(look.trajectories[1].color) + '" opacity="0.45" width="0"/>';
    out += '<line id="playhead" y1="0" y2="30" stroke="' + css(look.trajectories[0].color) + '" stroke-width="2"/>';
    timebar.setAttribute('viewBox', '0 0 ' + w + ' 30');
    timebar.setAttribute('preserveAspectRatio', 'none');
    timebar.innerHTML = out;
  }

  // The tree overview: every node as a bar over its frames, one band per
  // depth (the first bands only); the displayed nodes dark.
  const TREE_BANDS = 12;
  const depth = new Int32Array(nodes.length);
  for (let n = nodes.length - 1; n >= 0; --n) if (nodes[n].p >= 0) depth[n] = depth[nodes[n].p] + 1;
  const treeBars = new Map();
  function drawTree() {
    let out = '';
    const band = 48 / TREE_BANDS;
    nodes.forEach((node, n) => {
      if (depth[n] >= TREE_BANDS) return;
      const x0 = node.f / D.frame_count * 1000, x1 = (node.l + 1) / D.frame_count * 1000;
      out += '<rect data-node="' + n + '" x="' + num(x0 + 0.3) + '" y="' + num(depth[n] * band) + '" width="' + num(Math.max(0.4, x1 - x0 - 0.6)) +
             '" height="' + num(band - 0.6) + '"/>';
    });
    treeView.setAttribute('viewBox', '0 0 1000 48');
    treeView.setAttribute('preserveAspectRatio', 'none');
    treeView.innerHTML = out;
    for (const r of treeView.children) treeBars.set(Number(r.dataset.node), r);
  }
  function markTree() {
    // A displayed node dark, its ancestors (expanded) mid, the rest light.
    for (const [n, r] of treeBars) {
      const fill = shownSet.has(n) ? '#333' : expanded[n] ? '#aaa' : '#e4e4e4';
      if (r._fill !== fill) { r._fill = fill; r.setAttribute('fill', fill); }
    }
  }

  function markTimebar() {
    const mark = timebar.querySelector('#mark');
    if (mark) {
      if (hovered >= 0) {
        mark.setAttribute('x', num(nodes[hovered].f / D.frame_count * 1000));
        mark.setAttribute('width', num((nodes[hovered].l - nodes[hovered].f + 1) / D.frame_count * 1000));
      } else {
        mark.setAttribute('width', 0);
      }
    }
    if (markedPanel !== hovered) {
      if (markedPanel >= 0 && elements.has(markedPanel)) elements.get(markedPanel).classList.remove('marked');
      if (hovered >= 0) panelElement(hovered).classList.add('marked');
      markedPanel = hovered;
    }
  }
  let markedPanel = -1;

  // ---- the playhead and play ----
  const play = D.play;
  // play.delta: packed integers (draw.js, dyncomicUnpack), each the
  // difference from the same coordinate one sample earlier.
  const samples = play.samples;
  const positions = dyncomicUnpack(play.delta, play.points * 3);
  let currentPanel = -1;

  function panelAt(frame) {
    // Binary search of the displayed panels by first frame.
    let lo = 0, hi = shown.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (nodes[shown[mid]].f <= frame) lo = mid; else hi = mid - 1;
    }
    return shown[lo];
  }

  // The figure at the playhead, drawn in the view of the panel that holds it.
  function drawLive(n) {
    const e = panelElement(n);
    const live = e.querySelector('.live');
    const sample = Math.min(samples - 1, Math.floor(playhead / play.stride));
    if (sample < 0) { live.innerHTML = ''; return; }
    const m = nodes[n].m;
    const base = sample * play.points * 3;
    const xy = new Float64Array(play.points * 2);
    for (let q = 0; q < play.points; ++q) {
      const X = positions[base + 3 * q], Y = positions[base + 3 * q + 1], Z = positions[base + 3 * q + 2];
      xy[2 * q] = m[0] * X + m[1] * Y + m[2] * Z + m[6];
      xy[2 * q + 1] = m[3] * X + m[4] * Y + m[5] * Z + m[7];
    }
    const inner = (panelHeight - 2 * (look.padding + look.frame / 2) * PX_PER_PT) / PX_PER_PT;
    const k = inner / Math.max(1, nodes[n].s.h);
    const width = num(Math.max(look.limb, MIN_LIMB) / k);
    const colour = css(look.trajectories[0].color);
    let d = '';
    for (const b of play.bones) d += 'M' + num(xy[2 * b[0]]) + ' ' + num(xy[2 * b[0] + 1]) + 'L' + num(xy[2 * b[1]]) + ' ' + num(xy[2 * b[1] + 1]);
    let out = '<path d="' + d + '" stroke="' + colour + '" stroke-width="' + width + '" fill="none" stroke-linecap="round" opacity="0.85"/>';
    play.heads.forEach((_, h) => {
      const q = play.joints + h;
      out += '<circle cx="' + num(xy[2 * q]) + '" cy="' + num(xy[2 * q + 1]) + '" r="' + play.head_radius * look.head_scale + '" fill="' + colour + '" opacity="0.85"/>';
    });
    live.innerHTML = out;
  }

  function setPlayhead(frame) {
    playhead = Math.max(0, Math.min(D.frame_count - 1, Math.round(Number(frame)) || 0));
    const x = (playhead + 0.5) / D.frame_count * 1000;
    const line = timebar.querySelector('#playhead');
    if (line) { line.setAttribute('x1', num(x)); line.setAttribute('x2', num(x)); }
    timebar.setAttribute('aria-valuenow', playhead);
    timebar.setAttribute('aria-valuetext', 'frame ' + playhead + ', ' + seconds(playhead));
    clock.textContent = 'frame ' + playhead + ' · ' + seconds(playhead);
    const n = panelAt(playhead);
    if (n !== currentPanel) {
      if (currentPanel >= 0 && elements.has(currentPanel)) {
        const old = elements.get(currentPanel);
        old.classList.remove('current');
        old.querySelector('.live').innerHTML = '';
      }
      currentPanel = n;
      panelElement(n).classList.add('current');
    }
    if (playing || playhead > 0) drawLive(n);
  }

  let playing = false, lastTime = 0, playFrom = 0;
  const playButton = document.getElementById('play');
  function togglePlay() {
    playing = !playing;
    playButton.textContent = playing ? 'Pause' : 'Play';
    playButton.setAttribute('aria-pressed', String(playing));
    if (playing) {
      if (playhead >= D.frame_count - 1) setPlayhead(0);
      lastTime = 0;
      playFrom = playhead;
      requestAnimationFrame(step);
    }
  }
  function step(time) {
    if (!playing) return;
    if (!lastTime) lastTime = time;
    const frame = playFrom + Math.floor((time - lastTime) / 1000 / D.frame_time);
    if (frame >= D.frame_count - 1) { setPlayhead(D.frame_count - 1); togglePlay(); return; }
    setPlayhead(frame);
    requestAnimationFrame(step);
  }

  // ---- updating everything after a change of the cut ----
  function update() {
    shown = displayed();
    shownSet = new Set(shown);
    layoutRows();
    drawTimebar();
    markTree();
    const k = shown.length;
    slider.value = k;
    sliderValue.textContent = k + ' / ' + leafCount;
    handle.setAttribute('aria-valuenow', k);
    const cut = cutText(shown);
    command.textContent = D.print + ' --cut ' + cut + ' -o ' + D.output + '.pdf';
    if (currentPanel >= 0 && elements.has(currentPanel)) {
      const old = elements.get(currentPanel);
      old.classList.remove('current');
      old.querySelector('.live').innerHTML = '';
    }
    currentPanel = -1;
    if (hovered >= 0 && !shownSet.has(hovered)) hovered = -1;
    setPlayhead(playhead);
    markTimebar();
  }

  // ---- events ----
  slider.addEventListener('input', () => setLength(slider.value));
  document.getElementById('longer').addEventListener('click', lengthen);
  document.getElementById('shorter').addEventListener('click', shorten);
  playButton.addEventListener('click', togglePlay);
  document.getElementById('copy').addEventListener('click', () => {
    if (navigator.clipboard) navigator.clipboard.writeText(command.textContent).catch(() => {});
  });
  document.getElementById('download').addEventListener('click', () => {
    const text = '# dyncomic plan: ' + D.motion + ', ' + shown.length + ' panels\n' +
                 '# print it with: ' + D.print + ' --cut @' + D.output + '.cut -o ' + D.output + '.pdf\n' +
                 cutText(shown) + '\n';
    const a = document.createElement('a');
    a.href = 'data:text/plain;charset=utf-8,' + encodeURIComponent(text);
    a.download = D.output + '.cut';
    document.body.appendChild(a);
    a.click();
    a.remove();
  });
  function frameOfEvent(event) {
    const box = timebar.getBoundingClientRect();
    return Math.floor((event.clientX - box.left) / Math.max(1, box.width) * D.frame_count);
  }
  let scrubbing = false;
  timebar.addEventListener('pointerdown', (event) => { scrubbing = true; timebar.setPointerCapture(event.pointerId); setPlayhead(frameOfEvent(event)); });
  timebar.addEventListener('pointermove', (event) => { if (scrubbing) setPlayhead(frameOfEvent(event)); });
  timebar.addEventListener('pointerup', () => { scrubbing = false; });
  let dragFrom = null;
  handle.addEventListener('pointerdown', (event) => {
    dragFrom = { x: event.clientX, k: shown.length };
    handle.setPointerCapture(event.pointerId);
  });
  handle.addEventListener('pointermove', (event) => {
    if (!dragFrom) return;
    const k = dragFrom.k + Math.round((event.clientX - dragFrom.x) / DRAG_PX_PER_PANEL);
    if (k !== shown.length) setLength(k);
  });
  handle.addEventListener('pointerup', () => { dragFrom = null; });
  handle.addEventListener('keydown', (event) => {
    if (event.key === 'ArrowRight' || event.key === 'ArrowUp') { event.preventDefault(); event.stopPropagation(); lengthen(); handle.focus(); }
    if (event.key === 'ArrowLeft' || event.key === 'ArrowDown') { event.preventDefault(); event.stopPropagation(); shorten(); handle.focus(); }
  });
  document.addEventListener('keydown', (event) => {
    if (event.target instanceof HTMLInputElement || event.ctrlKey || event.metaKey || event.altKey) return;
    const big = event.shiftKey ? Math.max(1, Math.round(1 / D.frame_time)) : play.stride;
    if (event.key === 'ArrowRight') { event.preventDefault(); setPlayhead(playhead + big); }
    else if (event.key === 'ArrowLeft') { event.preventDefault(); setPlayhead(playhead - big); }
    else if (event.key === '+' || event.key === '=') { event.preventDefault(); lengthen(); }
    else if (event.key === '-' || event.key === '_') { event.preventDefault(); shorten(); }
  });
  let resizeQueued = false;
  window.addEventListener('resize', () => {
    if (resizeQueued) return;
    resizeQueued = true;
    requestAnimationFrame(() => { resizeQueued = false; layoutRows(); });
  });

  // ---- the script API (docs/explorer.md) ----
  window.dyncomic = Object.freeze({
    panels: () => shown.map((n) => ({ node: n, first: nodes[n].f, last: nodes[n].l })),
    setLength: (k) => { setLength(k); return shown.length; },
    expand: (node) => expand(node),
    collapse: (node) => collapse(node),
    cut: () => cutText(shown),
    setPlayhead: (frame) => { setPlayhead(frame); return playhead; },
    playhead: () => playhead,
    leafCount: () => leafCount,
    command: () => command.textContent,
  });

  // ---- the first view ----
  drawTree();
  for (const n of D.first_view) for (let a = nodes[n].p; a >= 0; a = nodes[a].p) expanded[a] = 1;
  // On the sequence when it is one of its comics (the default comic and
  // --threshold comics always are, compose/complexity_cuts.h).
  {
    const k = D.first_view.length;
    let same = true;
    for (let i = 0; i < order.length && same; ++i) same = (expanded[order[i]] === 1) === (i < k - 1);
    onSequence = same ? k : 0;
  }
  update();
  performance.mark('dyncomic-interactive');
})();
