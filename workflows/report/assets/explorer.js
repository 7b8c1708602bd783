// The Pareto explorer of the rotorstudy HTML report (workflows/report/explorer.py prepares its data).
// Plain JavaScript over inline SVG, no library, no network. Reads the JSON of #explorer-data and draws:
// the front (hover or click a point), the point's outputs and design against the bounds, its ground
// track on the map and its altitude profile; and the accepted-trade control, which looks up the
// design that `study select` chooses on the Pareto model (computed in Python, never here).
(function () {
  "use strict";
  var holder = document.getElementById("explorer-data");
  if (!holder) { return; }
  var D = JSON.parse(holder.textContent);
  var SVG = "http://www.w3.org/2000/svg";
  var W = 460, H = 330, M = {l: 62, r: 14, t: 12, b: 44};
  var COL = {base: "#1b1b1b", sel: "#ff7f0e", pt: "#1f77b4", hi: "#d62728", cand: "#2ca02c", pred: "#7f9fbf",
             area: "#8e44ad"};

  // Display text of a number: 4 significant figures, as the report's tables (tables.format_value).
  function fmt(v) {
    if (v === null || v === undefined || !isFinite(v)) { return "\u2013"; }
    if (v !== 0 && Math.abs(v) < 1e-4) { return v.toExponential(3); }
    if (Number.isInteger(v) && Math.abs(v) < 1e15) { return String(v); }
    var d = Math.max(0, 3 - Math.floor(Math.log10(Math.abs(v))));
    var t = v.toFixed(d);
    return parseFloat(t) === 0 ? t.replace("-", "") : t;
  }
  function el(name, attrs, parent) {
    var e = document.createElementNS(SVG, name);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (parent) { parent.appendChild(e); }
    return e;
  }
  function html(tag, text, parent, cls) {
    var e = document.createElement(tag);
    if (text !== undefined && text !== null) { e.textContent = text; }
    if (cls) { e.className = cls; }
    if (parent) { parent.appendChild(e); }
    return e;
  }
  function ticks(lo, hi, n) {
    var span = hi - lo || Math.abs(hi) || 1, step = Math.pow(10, Math.floor(Math.log10(span / n)));
    [1, 2, 5, 10].some(function (m) { if (span / (step * m) <= n) { step *= m; return true; } return false; });
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) { out.push(+v.toFixed(12)); }
    return out;
  }
  // A plot: SVG with axes over [x0,x1] x [y0,y1]; equal: same scale on both axes (the map).
  function plot(parent, xs, ys, xlabel, ylabel, equal, title) {
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs);
    var y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    var px = (x1 - x0) * 0.06 || 1, py = (y1 - y0) * 0.08 || 1;
    x0 -= px; x1 += px; y0 -= py; y1 += py;
    var iw = W - M.l - M.r, ih = H - M.t - M.b;
    if (equal) {
      var k = Math.max((x1 - x0) / iw, (y1 - y0) / ih), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
      x0 = cx - k * iw / 2; x1 = cx + k * iw / 2; y0 = cy - k * ih / 2; y1 = cy + k * ih / 2;
    }
    var svg = el("svg", {viewBox: "0 0 " + W + " " + H, width: W, height: H, role: "img",
                         "aria-label": title}, parent);
    el("title", {}, svg).textContent = title;
    var P = {svg: svg, X: function (x) { return M.l + (x - x0) / (x1 - x0) * iw; },
             Y: function (y) { return M.t + (1 - (y - y0) / (y1 - y0)) * ih; }};
    el("rect", {x: M.l, y: M.t, width: iw, height: ih, fill: "none", stroke: "#999"}, svg);
    ticks(x0, x1, 6).forEach(function (t) {
      el("line", {x1: P.X(t), x2: P.X(t), y1: M.t, y2: M.t + ih, stroke: "#eee"}, svg);
      el("text", {x: P.X(t), y: M.t + ih + 14, "text-anchor": "middle", "font-size": 10}, svg).textContent = fmt(t);
    });
    ticks(y0, y1, 6).forEach(function (t) {
      el("line", {x1: M.l, x2: M.l + iw, y1: P.Y(t), y2: P.Y(t), stroke: "#eee"}, svg);
      el("text", {x: M.l - 4, y: P.Y(t) + 3, "text-anchor": "end", "font-size": 10}, svg).textContent = fmt(t);
    });
    el("text", {x: M.l + iw / 2, y: H - 8, "text-anchor": "middle", "font-size": 11}, svg).textContent = xlabel;
    el("text", {x: 12, y: M.t + ih / 2, "text-anchor": "middle", "font-size": 11,
                transform: "rotate(-90 12 " + (M.t + ih / 2) + ")"}, svg).textContent = ylabel;
    return P;
  }
  function line(P, pts, attrs) {
    if (!pts || pts.length < 2) { return null; }
    var d = pts.map(function (p, i) { return (i ? "L" : "M") + P.X(p[0]).toFixed(1) + " " + P.Y(p[1]).toFixed(1); });
    return el("path", Object.assign({d: d.join(""), fill: "none"}, attrs), P.svg);
  }

  var A = D.objectives[0], B = D.objectives[1];
  function value(p, name) {
    if (p.simulated && isFinite(p.simulated[name])) { return p.simulated[name]; }
    return p.predicted ? p.predicted[name] : NaN;
  }
  var state = {point: null};

  // ---------------------------------------------------------------------------- the front
  var front = document.getElementById("explorer-front");
  var xs = [], ys = [];
  D.points.forEach(function (p) { xs.push(value(p, A), p.predicted[A]); ys.push(value(p, B), p.predicted[B]); });
  if (D.baseline) { xs.push(D.baseline.outputs[A]); ys.push(D.baseline.outputs[B]); }
  var FP = plot(front, xs.filter(isFinite), ys.filter(isFinite), D.labels[A], D.labels[B], false,
                "Pareto front " + A + " against " + B);
  var pred = D.points.map(function (p) { return [p.predicted[A], p.predicted[B]]; })
    .sort(function (a, b) { return a[0] - b[0]; });
  line(FP, pred, {stroke: COL.pred, "stroke-dasharray": "4 3"});
  var marks = {};
  D.points.forEach(function (p) {
    var x = FP.X(value(p, A)), y = FP.Y(value(p, B)), m;
    if (p.simulated && p.excluded) {
      m = el("path", {d: "M" + (x - 5) + " " + (y - 5) + "l10 10m0 -10l-10 10", stroke: "#555",
                      "stroke-width": 2}, FP.svg);
    } else {
      m = el("circle", {cx: x, cy: y, r: 6, stroke: COL.pt, "stroke-width": 1.6,
                        fill: p.simulated ? COL.pt : "#fff"}, FP.svg);
    }
    m.setAttribute("class", "explorer-pt");
    m.setAttribute("data-index", p.index);
    m.setAttribute("tabindex", "0");
    el("title", {}, m).textContent = "point " + p.index + (p.simulated ? " (simulated)" : " (predicted)");
    m.addEventListener("mouseenter", function () { show(p); });
    m.addEventListener("click", function () { show(p); });
    m.addEventListener("focus", function () { show(p); });
    marks[p.index] = m;
  });
  if (D.baseline) {
    var bx = FP.X(D.baseline.outputs[A]), by = FP.Y(D.baseline.outputs[B]);
    el("path", {d: "M" + bx + " " + (by - 7) + "l7 7l-7 7l-7 -7z", fill: COL.base}, FP.svg);
  }
  if (D.selection && D.selection.outputs) {
    el("circle", {cx: FP.X(D.selection.outputs[A]), cy: FP.Y(D.selection.outputs[B]), r: 9, fill: "none",
                  stroke: COL.sel, "stroke-width": 2.5}, FP.svg);
  }
  var cand = el("circle", {r: 7, fill: "none", stroke: COL.cand, "stroke-width": 2.5, visibility: "hidden"}, FP.svg);

  // ------------------------------------------------------------------------- map and profile
  function extent(sets) {
    var ax = [], ay = [];
    sets.forEach(function (s) { (s || []).forEach(function (p) { ax.push(p[0]); ay.push(p[1]); }); });
    return [ax, ay];
  }
  var trackSets = Object.keys(D.tracks).map(function (k) { return D.tracks[k]; }).concat(D.areas);
  var MP = null, PP = null, hiTrack = null, hiProfile = null;
  if (trackSets.length) {
    var e = extent(trackSets);
    MP = plot(document.getElementById("explorer-map"), e[0], e[1], "East [km]", "North [km]", true, "Ground tracks");
    D.areas.forEach(function (a) { line(MP, a, {stroke: COL.area, "stroke-width": 1.4, "stroke-dasharray": "2 2"}); });
    line(MP, D.tracks.baseline, {stroke: COL.base, "stroke-width": 1.6});
    line(MP, D.tracks.selection, {stroke: COL.sel, "stroke-width": 1.6, "stroke-dasharray": "5 3"});
  }
  var profSets = Object.keys(D.profiles).map(function (k) { return D.profiles[k]; });
  if (profSets.length) {
    var f = extent(profSets);
    PP = plot(document.getElementById("explorer-profile"), f[0], f[1], "Mission time [min]", "Altitude [ft]",
              false, "Altitude profiles");
    line(PP, D.profiles.baseline, {stroke: COL.base, "stroke-width": 1.4});
    line(PP, D.profiles.selection, {stroke: COL.sel, "stroke-width": 1.4, "stroke-dasharray": "5 3"});
  }
  function legend(box, items) {
    var p = html("p", null, box, "explorer-legend");
    items.forEach(function (it) {
      var s = html("span", "\u25a0 ", p); s.style.color = it[1];
      html("span", it[0] + "  ", p);
    });
  }
  legend(document.getElementById("explorer-map"), [["baseline", COL.base], ["selection", COL.sel],
    ["pointed front point", COL.hi], ["populated area", COL.area]]);

  // ------------------------------------------------------------------------------ panels
  function designBars(box, design) {
    var t = html("table", null, box, "explorer-design");
    D.variables.forEach(function (v) {
      var x = design ? design[v.name] : NaN, tr = html("tr", null, t);
      html("td", v.name, tr);
      html("td", fmt(x) + (v.units && v.units !== "-" ? " " + v.units : ""), tr, "num");
      var cell = html("td", null, tr), bar = html("span", null, cell, "explorer-bar");
      var frac = function (u) { return Math.max(0, Math.min(1, (u - v.lower) / (v.upper - v.lower))); };
      if (v.baseline !== null) { html("i", null, bar, "explorer-base").style.left = (100 * frac(v.baseline)) + "%"; }
      if (isFinite(x)) { html("b", null, bar).style.left = (100 * frac(x)) + "%"; }
      html("td", "[" + fmt(v.lower) + ", " + fmt(v.upper) + "]", tr, "explorer-bounds");
    });
  }
  function outputsTable(box, cols) {
    var t = html("table", null, box), head = html("tr", null, t);
    html("th", "Output", head);
    cols.forEach(function (c) { html("th", c[0], head); });
    D.outputs.forEach(function (o) {
      var tr = html("tr", null, t);
      html("td", D.labels[o], tr);
      cols.forEach(function (c) { html("td", fmt(c[1] ? c[1][o] : NaN), tr, "num"); });
    });
  }
  function show(p) {
    if (state.point !== null && marks[state.point]) { marks[state.point].classList.remove("explorer-on"); }
    state.point = p.index;
    marks[p.index].classList.add("explorer-on");
    var box = document.getElementById("explorer-point");
    box.textContent = "";
    html("h4", "Front point " + p.index + (p.simulated ? (p.excluded ? " (simulated, excluded)" : " (simulated)")
                                                   : " (predicted by the surfaces only)"), box);
    outputsTable(box, [["Simulated", p.simulated], ["Predicted", p.predicted],
                       ["Baseline", D.baseline ? D.baseline.outputs : null]]);
    html("p", "Design variables against their bounds (bar: lower to upper; grey tick: baseline):", box, "caption");
    designBars(box, p.design);
    var key = "p" + p.index;
    [[MP, D.tracks, "hiTrack"], [PP, D.profiles, "hiProfile"]].forEach(function (it) {
      var old = it[2] === "hiTrack" ? hiTrack : hiProfile;
      if (old) { old.remove(); }
      var made = it[0] ? line(it[0], it[1][key], {stroke: COL.hi, "stroke-width": 2.6}) : null;
      if (made) { made.setAttribute("class", "explorer-highlight"); }
      if (it[2] === "hiTrack") { hiTrack = made; } else { hiProfile = made; }
    });
    if (MP && !D.tracks[key]) { html("p", "This point was not simulated: no ground track.", box, "caption"); }
  }

  // --------------------------------------------------------------------- accepted trade
  var T = D.trade, tradeBox = document.getElementById("explorer-trade");
  if (!T || !T.candidates.length) {
    html("p", "No Pareto model of this front could be read: the accepted-trade control is not available.",
         tradeBox, "caption");
  } else {
    var unit = T.relative ? "%" : (D.units[T.objective] && D.units[T.objective] !== "-" ? D.units[T.objective] : "");
    var label = html("label", "Accepted increase of " + T.objective + " over its optimum on the front" +
                     (unit ? " [" + unit + "]" : "") + ": ", tradeBox);
    label.setAttribute("for", "explorer-slider");
    var slider = html("input", null, tradeBox);
    slider.type = "range"; slider.id = "explorer-slider"; slider.min = 0; slider.max = T.candidates.length - 1;
    slider.step = 1;
    var start = 0;
    T.candidates.forEach(function (c, i) { if (T.chosen !== null && c.increase === T.chosen) { start = i; } });
    slider.value = start;
    var shown = html("output", "", tradeBox);
    shown.id = "explorer-increase";
    var choose = function () {
      var c = T.candidates[+slider.value], box = document.getElementById("explorer-choice");
      shown.textContent = " " + fmt(c.increase) + (unit ? " " + unit : "");
      box.textContent = "";
      shown.setAttribute("data-increase", String(c.increase));
      html("h4", "study select --accept-increase " + T.objective + "=" + fmt(c.increase) +
           (T.relative ? "%" : "") + " chooses: trade parameter s = " + fmt(c.s) + ", " + T.objective + " limit " + fmt(c.limit), box);
      var cols = [["Pareto model", c.predicted], ["Baseline", D.baseline ? D.baseline.outputs : null]];
      if (T.chosen !== null && c.increase === T.chosen && D.selection) {
        cols.splice(1, 0, ["Simulated (" + D.selection.label + ")", D.selection.outputs]);
      }
      outputsTable(box, cols);
      designBars(box, c.design);
      html("p", "Predicted by the Pareto model; study select simulates this design and returns a simulated " +
           "front point instead if one dominates the simulation.", box, "caption");
      cand.setAttribute("cx", FP.X(c.predicted[A]));
      cand.setAttribute("cy", FP.Y(c.predicted[B]));
      cand.setAttribute("visibility", "visible");
    };
    slider.addEventListener("input", choose);
    slider.addEventListener("change", choose);
    choose();
  }
  var first = D.points.filter(function (p) { return p.simulated && !p.excluded; })[0] || D.points[0];
  if (first) { show(first); }
  if (window.performance && performance.mark) { performance.mark("explorer-drawn"); }  // benchmarks
})();
