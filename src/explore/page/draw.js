// What the pages' scripts share (the explorer, explorer.js, and the
// catalog page, catalog.js; this file comes first in each page's script):
// the packed integers of the embedded data, the comic of k panels of §6.1's
// sequence, and a node's scene drawn as the renderer draws it
// (render/panel_painter.h), in the template's colours and line widths.
'use strict';

// The integers of `text` (explore/page_data.h, packed_ints): zigzag-coded
// in base64 digits of five bits, the lowest first, the sixth bit set on all
// but a value's last digit; each the difference from the value `lag`
// places earlier.
const DYNCOMIC_DIGITS = (() => {
  const digits = new Int8Array(128).fill(-1);
  const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
  for (let i = 0; i < 64; ++i) digits[alphabet.charCodeAt(i)] = i;
  return digits;
})();
function dyncomicUnpack(text, lag) {
  let count = 0;
  for (let i = 0; i < text.length; ++i) if (!(DYNCOMIC_DIGITS[text.charCodeAt(i)] & 0x20)) ++count;
  const out = new Int32Array(count);
  let at = 0;
  for (let i = 0; i < count; ++i) {
    let value = 0, shift = 0, digit;
    do { digit = DYNCOMIC_DIGITS[text.charCodeAt(at++)]; value += (digit & 0x1f) * 2 ** shift; shift += 5; } while (digit & 0x20);
    const delta = value % 2 ? -(value + 1) / 2 : value / 2;
    out[i] = delta + (i >= lag ? out[i - lag] : 0);
  }
  return out;
}

// The displayed nodes of a tree whose internal nodes `expanded` marks (a
// node is shown when it is not expanded and all its ancestors are), in time
// order (compose/complexity_cuts: collect_displayed).
function dyncomicDisplayed(nodes, root, expanded) {
  const out = [];
  const stack = [root];
  while (stack.length) {
    const n = stack.pop();
    if (nodes[n].c !== null && expanded[n]) {
      stack.push(nodes[n].c[1]);
      stack.push(nodes[n].c[0]);
    } else {
      out.push(n);
    }
  }
  return out;
}

// `expanded` set to the comic of k panels of §6.1's sequence: the root
// after the first k − 1 expansions of `order` (compose/complexity_cuts.h,
// expansion_order), which is `dyncomic comic --panels k`'s cut.
function dyncomicExpandSequence(expanded, order, k) {
  expanded.fill(0);
  for (let i = 0; i < k - 1 && i < order.length; ++i) expanded[order[i]] = 1;
}

// The drawing of scenes in the template's look (the embedded `look`).
function dyncomicDrawing(look) {
  // ---- colours ----
  const rgb = (c) => 'rgb(' + c[0] + ',' + c[1] + ',' + c[2] + ')' ;
  const css = (c) => c[3] < 1 ? 'rgba(' + c[0] + ',' + c[1] + ',' + c[2] + ',' + c[3] + ')' : rgb(c);
  // `c` mixed towards `to` by t (layout/color.h: mix).
  const mix = (c, to, t) => [0, 1, 2].map((i) => Math.round(c[i] + (to[i] - c[i]) * t)).concat([c[3] + (to[3] - c[3]) * t]);
  const num = (v) => String(Math.round(v * 10) / 10);

  // ---- drawing one scene (render/panel_painter.cpp, same look) ----
  // Limbs at most 3% of the figure's size thick, at least 0.35 pt (the
  // renderer's kMaxLimbWidthPerFigure, kMinLimbWidth); the nose tick 0.8 of a
  // limb; arrowheads at most a third of the panel and 45% of their path.
  const MAX_LIMB_PER_FIGURE = 0.03, MIN_LIMB = 0.35, NOSE_WIDTH = 0.8;
  const ARROW_HALF_WIDTH = 0.42, ARROW_MAX_PATH = 0.45, PANEL_HEIGHTS_PER_CUE = 3;
  const TRAJECTORY_HALO = 0.7, STILL_DOT = 1.6, START_DOT = 1.1;

  // The SVG markup of a node's picture for a panel of inner height `inner`
  // points, in picture units (the element's viewBox is the picture).
  function sceneMarkup(s, inner) {
    const k = inner / Math.max(1, s.h);  // points per picture unit
    const fill = look.fill;
    const parts = [];
    if (s.floor !== null && look.ground > 0) {
      parts.push('<line x1="0" x2="' + s.w + '" y1="' + s.floor + '" y2="' + s.floor + '" stroke="' +
                 css(look.ground_color) + '" stroke-width="' + num(look.ground / k) + '"/>');
    }
    // The packed bones and points, read once (the data keeps them read).
    for (const subject of s.s) {
      for (const pose of subject.k) if (typeof pose.b === 'string') pose.b = dyncomicUnpack(pose.b, 5);
      for (const trajectory of subject.t) if (typeof trajectory.p === 'string') trajectory.p = dyncomicUnpack(trajectory.p, 2);
    }
    const poses = [];
    let figure = 0;
    s.s.forEach((subject, si) => {
      const count = subject.k.length;
      for (const pose of subject.k) {
        const strength = count <= 1 ? 1 : 1 - (1 - look.ghost_lightest) * pose.g / (count - 1);
        poses.push({ pose, strength, si });
        let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        for (let i = 0; i < pose.b.length; i += 5) {
          x0 = Math.min(x0, pose.b[i], pose.b[i + 2]); x1 = Math.max(x1, pose.b[i], pose.b[i + 2]);
          y0 = Math.min(y0, pose.b[i + 1], pose.b[i + 3]); y1 = Math.max(y1, pose.b[i + 1], pose.b[i + 3]);
        }
        if (x0 <= x1) figure = Math.max(figure, (x1 - x0) * k, (y1 - y0) * k);
      }
    });
    poses.sort((a, b) => b.pose.g - a.pose.g);
    const limb = Math.min(Math.max(figure * MAX_LIMB_PER_FIGURE, MIN_LIMB), Math.max(look.limb, MIN_LIMB));
    const halo = look.halo * limb / Math.max(look.limb, MIN_LIMB);
    for (const { pose, strength, si } of poses) {
      const colours = look.subjects[si % look.subjects.length].map((c) => css(mix(fill, c, strength)));
      let lines = '';
      for (let i = 0; i < pose.b.length; i += 5)
        lines += 'M' + pose.b[i] + ' ' + pose.b[i + 1] + 'L' + pose.b[i + 2] + ' ' + pose.b[i + 3];
      const h = pose.h;
      let nose = '';
      if (h && (h[3] !== h[0] || h[4] !== h[1])) {
        const tx = h[0] + (h[3] - h[0]) * look.head_scale, ty = h[1] + (h[4] - h[1]) * look.head_scale;
        nose = 'M' + h[0] + ' ' + h[1] + 'L' + num(tx) + ' ' + num(ty);
      }
      const r = h ? h[2] * look.head_scale : 0;
      if (halo > 0) {
        parts.push('<path d="' + lines + nose + '" stroke="' + css(fill) + '" stroke-width="' + num((limb + 2 * halo) / k) + '"/>');
        if (h) parts.push('<circle cx="' + h[0] + '" cy="' + h[1] + '" r="' + num(r + halo / k) + '" fill="' + css(fill) + '"/>');
      }
      for (let i = 0; i < pose.b.length; i += 5) {
        parts.push('<path d="M' + pose.b[i] + ' ' + pose.b[i + 1] + 'L' + pose.b[i + 2] + ' ' + pose.b[i + 3] +
                   '" stroke="' + colours[pose.b[i + 4]] + '" stroke-width="' + num(limb / k) + '"/>');
      }
      if (h) {
        if (nose) parts.push('<path d="' + nose + '" stroke="' + colours[0] + '" stroke-width="' + num(limb * NOSE_WIDTH / k) + '"/>');
        parts.push('<circle cx="' + h[0] + '" cy="' + h[1] + '" r="' + num(r) + '" fill="' + colours[0] + '"/>');
      }
    }
    const cueScale = Math.min(1, inner / (PANEL_HEIGHTS_PER_CUE * Math.max(look.cue, 1e-9)));
    let t = 0;
    for (const subject of s.s) {
      for (const trajectory of subject.t) {
        const style = look.trajectories[Math.min(t, 1)];
        ++t;
        parts.push(trajectoryMarkup(trajectory.p, trajectory.a, style, k, cueScale, fill));
      }
    }
    return parts.join('');
  }

  function trajectoryMarkup(p, arrow, style, k, cueScale, fill) {
    if (p.length < 2) return '';
    const width = style.width / k;
    const colour = css(style.color);
    const n = p.length / 2;
    let length = 0;
    for (let i = 1; i < n; ++i) length += Math.hypot(p[2 * i] - p[2 * i - 2], p[2 * i + 1] - p[2 * i - 1]);
    const lx = p[2 * n - 2], ly = p[2 * n - 1];
    if (!arrow || length < 2 * width) {
      return '<circle cx="' + lx + '" cy="' + ly + '" r="' + num(width * STILL_DOT + TRAJECTORY_HALO / k) + '" fill="' + css(fill) + '"/>' +
             '<circle cx="' + lx + '" cy="' + ly + '" r="' + num(width * STILL_DOT) + '" fill="' + colour + '"/>';
    }
    let d = 'M' + p[0] + ' ' + p[1];
    for (let i = 1; i < n; ++i) d += 'L' + p[2 * i] + ' ' + p[2 * i + 1];
    const dash = style.dash.length ? '" stroke-dasharray="' + style.dash.map((v) => num(v / k)).join(' ') : '';
    let out = '<path d="' + d + '" stroke="' + css(fill) + '" stroke-width="' + num(width + 2 * TRAJECTORY_HALO / k) + '"/>' +
              '<path d="' + d + '" stroke="' + colour + '" stroke-width="' + num(width) + dash + '"/>' +
              '<circle cx="' + p[0] + '" cy="' + p[1] + '" r="' + num(width * START_DOT) + '" fill="' + colour + '"/>';
    const arrowLength = Math.min(look.cue * cueScale / k, length * ARROW_MAX_PATH);
    if (look.cue > 0 && arrowLength > width) {
      // The arrowhead along the path's last arrowLength.
      let i = n - 1, back = 0;
      while (i > 0 && back < arrowLength) { back += Math.hypot(p[2 * i] - p[2 * i - 2], p[2 * i + 1] - p[2 * i - 1]); --i; }
      let dx = lx - p[2 * i], dy = ly - p[2 * i + 1];
      const norm = Math.hypot(dx, dy) || 1;
      dx /= norm; dy /= norm;
      const bx = lx - dx * arrowLength, by = ly - dy * arrowLength, hw = arrowLength * ARROW_HALF_WIDTH;
      out += '<path d="M' + num(lx) + ' ' + num(ly) + 'L' + num(bx - dy * hw) + ' ' + num(by + dx * hw) +
             'L' + num(bx + dy * hw) + ' ' + num(by - dx * hw) + 'Z" fill="' + colour + '"/>';
    }
    return out;
  }

  return { css, mix, num, sceneMarkup, MIN_LIMB };
}
