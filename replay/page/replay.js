// gnp replay page: draws one traced episode on the field and plays it back. The data is the JSON
// block #gnp-replay-data written by replay/replay_page.cpp (its layout is documented there).
// No framework, no network: plain DOM and SVG.
(function () {
  "use strict";
  const D = JSON.parse(document.getElementById("gnp-replay-data").textContent);
  const SVG = "http://www.w3.org/2000/svg";
  const W = D.world.field_width_m, H = D.world.field_height_m;
  const EV = { reached: 1, respawned: 2, wall: 4, ball: 8, bounce: 16, goal: 32, end: 64 };

  function $(id) { return document.getElementById(id); }
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function fmt(x, d) { return Number.isFinite(x) ? x.toFixed(d) : "-"; }
  function signed(x, d) { return (x >= 0 ? "+" : "") + x.toFixed(d); }

  // ---- the field -------------------------------------------------------------------------
  // Field coordinates (metres, y up) are drawn through one flip, so every element below uses
  // the simulator's frame directly.
  const margin = 0.08;
  const field = $("field");
  const fieldPx = 640;
  field.setAttribute("viewBox", [-margin, -margin, W + 2 * margin, H + 2 * margin].join(" "));
  field.setAttribute("width", fieldPx);
  field.setAttribute("height", (fieldPx * (H + 2 * margin)) / (W + 2 * margin));
  el("rect", { x: -margin, y: -margin, width: W + 2 * margin, height: H + 2 * margin, fill: "#3b3f46" }, field);
  const world = el("g", { id: "world", transform: "matrix(1 0 0 -1 0 " + H + ")" }, field);

  // The playing area: a rectangle, or an octagon when corner triangles cut it (counter-clockwise).
  function fieldPolygon() {
    const c = D.world.corner_size_m || 0;
    if (c <= 0) return [[0, 0], [W, 0], [W, H], [0, H]];
    return [[c, 0], [W - c, 0], [W, c], [W, H - c], [W - c, H], [c, H], [0, H - c], [0, c]];
  }
  // A convex counter-clockwise polygon moved inwards by d along every edge normal.
  function inset(poly, d) {
    const n = poly.length, lines = [];
    for (let i = 0; i < n; ++i) {
      const a = poly[i], b = poly[(i + 1) % n];
      const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy);
      const nx = -dy / len, ny = dx / len;  // inward normal of a counter-clockwise edge
      lines.push([a[0] + nx * d, a[1] + ny * d, dx, dy]);
    }
    const out = [];
    for (let i = 0; i < n; ++i) {
      const p = lines[(i + n - 1) % n], q = lines[i];
      const den = p[2] * q[3] - p[3] * q[2];
      const t = ((q[0] - p[0]) * q[3] - (q[1] - p[1]) * q[2]) / den;
      out.push([p[0] + p[2] * t, p[1] + p[3] * t]);
    }
    return out;
  }
  function points(poly) { return poly.map((p) => p[0].toFixed(5) + "," + p[1].toFixed(5)).join(" "); }
  const poly = fieldPolygon();
  const band = D.world.close_wall_m;
  el("polygon", { id: "wall-band", points: points(poly), fill: "#c9a43a" }, world);
  el("polygon", { id: "turf", points: points(inset(poly, band)), fill: "#2f7d45" }, world);
  const lineStyle = { fill: "none", stroke: "rgba(255,255,255,0.45)", "stroke-width": 0.004 };
  el("line", Object.assign({ x1: W / 2, y1: 0, x2: W / 2, y2: H }, lineStyle), world);
  el("circle", Object.assign({ cx: W / 2, cy: H / 2, r: 0.2 }, lineStyle), world);
  el("polygon", { id: "walls", points: points(poly), fill: "none", stroke: "#f4f4f4", "stroke-width": 0.012,
    "stroke-linejoin": "miter" }, world);
  if (D.world.goal_width_m > 0) {
    const g = D.world.goal_width_m, y0 = (H - g) / 2, depth = 0.06;
    for (const [x, dir] of [[0, -1], [W, 1]]) {
      el("rect", { x: dir < 0 ? x - depth : x, y: y0, width: depth, height: g, fill: "rgba(255,255,255,0.18)",
        stroke: "#f4f4f4", "stroke-width": 0.006 }, world);
      el("line", { x1: x, y1: y0, x2: x, y2: y0 + g, stroke: "#ffe14d", "stroke-width": 0.012 }, world);
    }
  }
  // The rectangle [0, W] x [0, H], not drawn: it maps field coordinates to the screen.
  el("rect", { id: "field-bounds", x: 0, y: 0, width: W, height: H, fill: "none", stroke: "none" }, world);
  const robotTrail = el("polyline", { id: "robot-trail", fill: "none", stroke: "rgba(120,180,255,0.9)",
    "stroke-width": 0.006, "stroke-linejoin": "round" }, world);
  const ballTrail = el("polyline", { id: "ball-trail", fill: "none", stroke: "rgba(255,190,120,0.9)",
    "stroke-width": 0.004, "stroke-dasharray": "0.01 0.006" }, world);
  const ball = el("circle", { id: "ball", r: D.world.ball_radius_m, fill: "#f08a24", stroke: "#7a3d00",
    "stroke-width": 0.003 }, world);
  const s = D.world.robot_size_m;
  const robot = el("g", { id: "robot" }, world);
  el("rect", { x: -s / 2, y: -s / 2, width: s, height: s, fill: "#1f5fbf", stroke: "#0b2a5c", "stroke-width": 0.003 }, robot);
  el("polygon", { id: "robot-heading", points: points([[s / 2, 0], [-s / 6, s / 3], [-s / 6, -s / 3]]),
    fill: "#ffffff" }, robot);
  el("rect", { x: s / 2 - 0.006, y: -s / 2, width: 0.006, height: s, fill: "#ffd23f" }, robot);

  // ---- per-episode data --------------------------------------------------------------------
  const graph = D.graph;
  const nodeType = graph ? graph.nodes.map((n) => n.type) : [];
  let E = null;       // the episode shown
  let driver = null;  // per record: the processing node whose command the robot follows, or -1
  let k = 0;
  let playing = false, speed = 1, acc = 0, last = null;
  const trailSteps = Math.round(4 / D.dt_s);

  function prepare(e) {
    E = D.episodes[e];
    const n = E.x.length;
    driver = new Int32Array(n).fill(-1);
    E.visits = new Uint32Array(graph ? graph.nodes.length : 0);
    for (let i = 1; i < n; ++i) {
      driver[i] = driver[i - 1];
      const list = E.nodes ? E.nodes[i] : null;
      if (!list) continue;
      for (const v of list) {
        E.visits[v] += 1;
        if (nodeType[v] === "processing") driver[i] = v;
      }
    }
    // Running counts of the metrics, as sim/metrics.hpp counts them (the steps after step 0).
    E.run = { reached: new Uint32Array(n), close: new Uint32Array(n), walls: new Uint32Array(n), balls: new Uint32Array(n) };
    let inContact = false;
    for (let i = 1; i < n; ++i) {
      const ev = E.ev[i];
      E.run.reached[i] = E.run.reached[i - 1] + (ev & EV.reached ? 1 : 0);
      E.run.close[i] = E.run.close[i - 1] + (E.wc[i] < band ? 1 : 0);
      const contact = (ev & EV.wall) !== 0;
      E.run.walls[i] = E.run.walls[i - 1] + (contact && !inContact ? 1 : 0);
      inContact = contact;
      E.run.balls[i] = E.run.balls[i - 1] + (ev & EV.ball ? 1 : 0);
    }
    const tl = $("timeline");
    tl.max = n - 1;
    drawPlots();
    if (graph) markUnused();
  }

  // ---- plots ---------------------------------------------------------------------------------
  const plotBox = { w: 640, h: 96, l: 40, r: 8, t: 14, b: 14 };
  const plots = [];
  function makePlot(svg, title, series, threshold) {
    svg.setAttribute("viewBox", "0 0 " + plotBox.w + " " + plotBox.h);
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const n = E.x.length;
    let top = 0;
    for (const sr of series) for (const v of sr.values) if (v > top) top = v;
    top = top > 0 ? top * 1.05 : 1;
    const iw = plotBox.w - plotBox.l - plotBox.r, ih = plotBox.h - plotBox.t - plotBox.b;
    const X = (i) => plotBox.l + (n > 1 ? (i / (n - 1)) * iw : 0);
    const Y = (v) => plotBox.t + ih - (Math.max(0, v) / top) * ih;
    el("line", { class: "axis", x1: plotBox.l, y1: plotBox.t + ih, x2: plotBox.l + iw, y2: plotBox.t + ih }, svg);
    el("line", { class: "axis", x1: plotBox.l, y1: plotBox.t, x2: plotBox.l, y2: plotBox.t + ih }, svg);
    el("text", { x: plotBox.l, y: 10 }, svg).textContent = title;
    el("text", { x: plotBox.l - 4, y: plotBox.t + 4, "text-anchor": "end" }, svg).textContent = top.toFixed(2);
    el("text", { x: plotBox.l - 4, y: plotBox.t + ih, "text-anchor": "end" }, svg).textContent = "0";
    el("text", { x: plotBox.l + iw, y: plotBox.h - 2, "text-anchor": "end" }, svg).textContent =
      ((n - 1) * D.dt_s).toFixed(1) + " s";
    if (threshold !== undefined) {
      el("line", { class: "threshold", x1: plotBox.l, y1: Y(threshold), x2: plotBox.l + iw, y2: Y(threshold) }, svg);
    }
    let lx = plotBox.l + 170;
    for (const sr of series) {
      // At most the lowest and the highest value per pixel column: the same line, far fewer points.
      const pts = [];
      const perColumn = n / iw;
      if (perColumn <= 2) {
        for (let i = 0; i < n; ++i) pts.push(X(i).toFixed(1) + "," + Y(sr.values[i]).toFixed(1));
      } else {
        for (let c = 0; c < iw; ++c) {
          const a = Math.floor(c * perColumn), b = Math.min(n, Math.floor((c + 1) * perColumn));
          let lo = a, hi = a;
          for (let i = a + 1; i < b; ++i) {
            if (sr.values[i] < sr.values[lo]) lo = i;
            if (sr.values[i] > sr.values[hi]) hi = i;
          }
          for (const i of lo < hi ? [lo, hi] : [hi, lo]) pts.push(X(i).toFixed(1) + "," + Y(sr.values[i]).toFixed(1));
        }
      }
      el("polyline", { class: "series", points: pts.join(" "), stroke: sr.color }, svg);
      el("line", { x1: lx, y1: 7, x2: lx + 14, y2: 7, stroke: sr.color, "stroke-width": 2 }, svg);
      el("text", { x: lx + 18, y: 10 }, svg).textContent = sr.name;
      lx += 24 + 6 * sr.name.length;
    }
    const cursor = el("line", { class: "cursor", x1: X(0), y1: plotBox.t, x2: X(0), y2: plotBox.t + ih }, svg);
    const seek = (ev) => {
      const r = svg.getBoundingClientRect();
      const x = ((ev.clientX - r.left) / r.width) * plotBox.w;
      setStep(Math.round(((x - plotBox.l) / iw) * (n - 1)));
    };
    svg.onmousedown = (ev) => { pause(); seek(ev); svg.onmousemove = (m) => { if (m.buttons & 1) seek(m); }; };
    plots.push({ cursor, X });
  }
  function drawPlots() {
    plots.length = 0;
    makePlot($("plot-ball"), "distance to the ball (m)", [{ name: "robot centre to ball centre", values: E.bd, color: "#f08a24" }]);
    makePlot($("plot-wall"), "distance to the nearest wall (m)", [
      { name: "robot centre", values: E.wd, color: "#1f5fbf" },
      { name: "robot body (close below " + (band * 100).toFixed(0) + " cm)", values: E.wc, color: "#c9a43a" }], band);
  }

  // ---- the GNP graph -------------------------------------------------------------------------
  const gnodes = [], edgesFrom = new Map();
  function buildGraph() {
    const svg = $("graph");
    svg.setAttribute("viewBox", "0 0 " + graph.width + " " + graph.height);
    // Fitted to the panel's width (never enlarged); a click shows it at its own size.
    let fitted = true;
    const size = () => {
      svg.style.width = fitted ? "min(100%, " + graph.width + "px)" : graph.width + "px";
      svg.style.height = "auto";
      $("graph-wrap").title = fitted ? "click: actual size" : "click: fit to the panel";
    };
    svg.addEventListener("click", () => { fitted = !fitted; size(); });
    size();
    for (const e of graph.edges) {
      const p = el("path", { class: "edge", d: e.d, "data-from": e.from, "data-to": e.to, "marker-end": "url(#arrow)" }, svg);
      if (e.label !== undefined) {
        el("text", { class: "elabel", x: e.lx, y: e.ly, "text-anchor": "middle" }, svg).textContent = e.label;
      }
      const key = e.from + ">" + e.to;
      if (!edgesFrom.has(key)) edgesFrom.set(key, []);
      edgesFrom.get(key).push(p);
    }
    const defs = el("defs", {}, svg);
    const m = el("marker", { id: "arrow", viewBox: "0 0 10 10", refX: 10, refY: 5, markerWidth: 6, markerHeight: 6,
      markerUnits: "userSpaceOnUse", orient: "auto" }, defs);
    el("path", { d: "M0,0 L10,5 L0,10 z", fill: "#9aa1ab" }, m);
    for (const n of graph.nodes) {
      const g = el("g", { class: "gnode", id: "gnode-" + n.index, "data-node": n.index }, svg);
      const cx = n.x + n.w / 2, cy = n.y + n.h / 2;
      if (n.type === "start") {
        el("ellipse", { cx, cy, rx: n.w / 2, ry: n.h / 2 }, g);
      } else if (n.type === "judgment") {
        el("polygon", { points: [[n.x, cy], [cx, n.y], [n.x + n.w, cy], [cx, n.y + n.h]].map((p) => p.join(",")).join(" ") }, g);
      } else {
        el("rect", { x: n.x, y: n.y, width: n.w, height: n.h, rx: 2 }, g);
      }
      const lines = n.lines;
      lines.forEach((line, i) => {
        el("text", { x: cx, y: cy + (i - (lines.length - 1) / 2) * 12 + 3.5, "text-anchor": "middle" }, g).textContent = line;
      });
      const t = el("title", {}, g);
      t.textContent = n.lines.join("\n");
      gnodes[n.index] = g;
    }
  }
  function markUnused() {
    for (let i = 0; i < gnodes.length; ++i) gnodes[i].classList.toggle("unused", i !== 0 && E.visits[i] === 0);
    for (const p of $("graph").querySelectorAll(".edge")) {
      const from = +p.getAttribute("data-from");
      p.classList.toggle("unused", from !== 0 && E.visits[from] === 0);
    }
    const used = E.visits.reduce((a, v) => a + (v > 0 ? 1 : 0), 0);
    $("graph-note").textContent = "(" + used + " of " + (gnodes.length - 1) + " nodes run in this episode; dashed: never)";
  }
  let marked = [], markedEdges = [];
  function showNodes() {
    for (const g of marked) g.classList.remove("active", "visited");
    for (const p of markedEdges) p.classList.remove("taken");
    marked = []; markedEdges = [];
    const list = E.nodes ? E.nodes[k] : null;
    if (!list || list.length === 0) return;
    // The step resumes where the previous one stopped: the edge out of its last node is taken too.
    const prev = k > 1 && E.nodes[k - 1] && E.nodes[k - 1].length ? E.nodes[k - 1][E.nodes[k - 1].length - 1] : 0;
    const path = [prev].concat(list);
    for (let i = 0; i + 1 < path.length; ++i) {
      const edges = edgesFrom.get(path[i] + ">" + path[i + 1]) || [];
      for (const p of edges) { p.classList.add("taken"); markedEdges.push(p); }
    }
    for (const v of list) { gnodes[v].classList.add("visited"); marked.push(gnodes[v]); }
    gnodes[list[list.length - 1]].classList.add("active");
  }
  function showShares() {
    const counts = new Map();
    for (let i = 1; i <= k; ++i) if (driver[i] >= 0) counts.set(driver[i], (counts.get(driver[i]) || 0) + 1);
    const final = new Map();
    for (let i = 1; i < driver.length; ++i) if (driver[i] >= 0) final.set(driver[i], 1);
    const rows = [];
    for (const n of graph.nodes) {
      if (n.type !== "processing" || !final.has(n.index)) continue;
      const c = counts.get(n.index) || 0;
      const share = k > 0 ? c / k : 0;
      rows.push("<tr" + (driver[k] === n.index ? ' class="driving"' : "") + " data-node=\"" + n.index + "\"><td>" +
        escapeHtml(n.lines[0]) + "</td><td>" + c + "</td><td>" + (100 * share).toFixed(1) +
        " %</td><td class=\"bar\"><div style=\"width:" + (100 * share).toFixed(1) + "%\"></div></td></tr>");
    }
    const processing = graph.nodes.filter((n) => n.type === "processing").length;
    rows.push("<tr><td colspan=\"4\" style=\"color:#6b7380\">" + (processing - final.size) + " of " + processing +
      " processing nodes never drive in this episode</td></tr>");
    $("shares").innerHTML = rows.join("");
  }
  function escapeHtml(t) {
    return t.replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  }

  // ---- drawing one step ------------------------------------------------------------------------
  function trail(xs, ys) {
    const from = Math.max(0, k - trailSteps), pts = [];
    for (let i = from; i <= k; ++i) pts.push(xs[i].toFixed(4) + "," + ys[i].toFixed(4));
    return pts.join(" ");
  }
  function commandText() {
    if (k === 0 || E.cm[k] === 0) return "start: no command yet";
    if (E.cm[k] === 1) return "command: steer, speed " + fmt(E.c1[k], 3) + " m/s, steering " + signed(E.c2[k], 2) + "\u00b0 per step";
    return "command: wheels, left " + fmt(E.c1[k], 3) + " m/s, right " + fmt(E.c2[k], 3) + " m/s";
  }
  function eventText(ev) {
    const names = [];
    if (ev & EV.reached) names.push("ball reached");
    if (ev & EV.respawned) names.push("ball respawned");
    if (ev & EV.wall) names.push("wall contact");
    if (ev & EV.ball) names.push("ball contact");
    if (ev & EV.bounce) names.push("ball bounced off a wall");
    if (ev & EV.goal) names.push("goal");
    return names.length ? " \u2014 " + names.join(", ") : "";
  }
  function showMetrics() {
    const m = E.metrics || {};
    const total = (key) => (m[key] === undefined || m[key] === null ? "-" : m[key]);
    const rows = [["", "so far", "episode"],
      ["balls reached", E.run.reached[k], total("balls_reached")],
      ["close-to-wall steps", E.run.close[k], total("close_to_wall_steps")],
      ["wall contacts", E.run.walls[k], total("wall_contacts")],
      ["ball contacts", E.run.balls[k], total("ball_contacts")]];
    $("metrics").innerHTML = rows.map((r, i) => "<tr>" + r.map((c, j) =>
      i === 0 || j === 0 ? "<th>" + c + "</th>" : "<td>" + c + "</td>").join("") + "</tr>").join("");
  }
  function draw() {
    robot.setAttribute("transform", "translate(" + E.x[k] + " " + E.y[k] + ") rotate(" + E.h[k] + ")");
    ball.setAttribute("cx", E.bx[k]);
    ball.setAttribute("cy", E.by[k]);
    robotTrail.setAttribute("points", trail(E.x, E.y));
    ballTrail.setAttribute("points", trail(E.bx, E.by));
    for (const p of plots) {
      const x = p.X(k);
      p.cursor.setAttribute("x1", x);
      p.cursor.setAttribute("x2", x);
    }
    const n = E.x.length;
    $("readout").textContent = "step " + k + " / " + (n - 1) + " \u00b7 " + (k * D.dt_s).toFixed(2) + " s";
    $("timeline").value = k;
    $("command").textContent = commandText() + eventText(E.ev[k]);
    $("action").textContent = E.act && E.act[k] >= 0 ? E.acts[E.act[k]] : "";
    showMetrics();
    if (graph) { showNodes(); showShares(); }
    document.body.dataset.step = k;
  }
  function setStep(i) {
    const n = E.x.length;
    k = Math.max(0, Math.min(n - 1, i | 0));
    draw();
  }

  // ---- playback --------------------------------------------------------------------------------
  function tick(t) {
    if (!playing) return;
    if (window.gnpReplay.playingAt === null) window.gnpReplay.playingAt = performance.now();
    if (last !== null) acc += (((t - last) / 1000) * speed) / D.dt_s;
    last = t;
    const advance = Math.floor(acc);
    if (advance > 0) {
      acc -= advance;
      setStep(k + advance);
      if (k >= E.x.length - 1) { pause(); return; }
    }
    requestAnimationFrame(tick);
  }
  function play() {
    if (playing) return;
    if (k >= E.x.length - 1) setStep(0);
    playing = true; acc = 0; last = null;
    $("btn-play").classList.add("playing");
    requestAnimationFrame(tick);
  }
  function pause() {
    playing = false;
    $("btn-play").classList.remove("playing");
  }

  // ---- set-up ----------------------------------------------------------------------------------
  document.title = D.title;
  $("title").textContent = D.title;
  $("subtitle").textContent = D.subtitle;
  $("source").textContent = D.source;
  const epSel = $("episode");
  D.episodes.forEach((e, i) => {
    const o = document.createElement("option");
    o.value = i;
    o.textContent = e.index + " (" + (e.x.length - 1) + " steps)";
    epSel.appendChild(o);
  });
  if (D.episodes.length < 2) $("episode-label").style.display = "none";
  if (graph) buildGraph();
  else for (const e of document.querySelectorAll(".gnp-only")) e.style.display = "none";

  const params = new URLSearchParams(location.hash.replace(/^#/, ""));
  const startEpisode = Math.max(0, Math.min(D.episodes.length - 1, parseInt(params.get("episode") || "0", 10) || 0));
  epSel.value = startEpisode;
  prepare(startEpisode);
  setStep(parseInt(params.get("step") || "0", 10) || 0);

  $("timeline").addEventListener("input", (e) => { pause(); setStep(parseInt(e.target.value, 10)); });
  $("btn-play").onclick = () => (playing ? pause() : play());
  $("btn-back").onclick = () => { pause(); setStep(k - 1); };
  $("btn-forward").onclick = () => { pause(); setStep(k + 1); };
  $("btn-start").onclick = () => { pause(); setStep(0); };
  $("speed").onchange = (e) => { speed = parseFloat(e.target.value); };
  epSel.onchange = (e) => { pause(); prepare(parseInt(e.target.value, 10)); setStep(0); };
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT" || e.target.tagName === "INPUT" && e.target.type !== "range") return;
    if (e.key === " ") { e.preventDefault(); playing ? pause() : play(); }
    else if (e.key === "ArrowRight") { e.preventDefault(); pause(); setStep(k + 1); }
    else if (e.key === "ArrowLeft") { e.preventDefault(); pause(); setStep(k - 1); }
    else if (e.key === "Home") { pause(); setStep(0); }
    else if (e.key === "End") { pause(); setStep(E.x.length - 1); }
  });

  // For tests and measurements: when the page was ready and when playback drew its first frame
  // (milliseconds since navigation start).
  window.gnpReplay = { readyAt: performance.now(), playingAt: null, step: () => k, play, pause, setStep };
  if (!params.has("paused")) play();
})();
