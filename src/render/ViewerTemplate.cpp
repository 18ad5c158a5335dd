// The viewer page (see ViewerPage.hpp). Kept as one readable raw string: the HTML, its style and
// the script that decodes the data, builds the three.js scene and runs the controls and the plot.
// Coordinates are the simulation's (x along the compartments, y across, z up), so the camera's up
// is +z. The script marks <body data-viewer-ready="frames=F spheres=N"> when the scene is built and
// drawn, and an error as data-viewer-error (also shown on the page): the tests read both.
#include "render/ViewerTemplate.hpp"

namespace granclock::render {

namespace {

constexpr std::string_view kTemplate = R"VIEWER(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>granclock view: @@TITLE@@</title>
<style>
  body { margin: 0; font: 14px/1.4 system-ui, sans-serif; background: #f3f3f1; color: #222; }
  header { padding: 6px 12px; font-weight: 600; }
  #view { position: relative; width: 100%; height: 60vh; min-height: 320px; background: #fff; }
  #view canvas { display: block; }
  #hint { position: absolute; right: 10px; bottom: 6px; color: #888; font-size: 12px; pointer-events: none; }
  #bar { display: flex; gap: 12px; align-items: center; padding: 6px 12px; flex-wrap: wrap; }
  #bar button { min-width: 5em; }
  #slider { flex: 1; min-width: 200px; }
  #time { min-width: 9em; font-variant-numeric: tabular-nums; }
  #counts { display: flex; gap: 22px; padding: 2px 12px 6px; font-variant-numeric: tabular-nums; flex-wrap: wrap; }
  #counts .l { color: #c01410; } #counts .h { color: #1438c8; }
  #plot { width: 100%; height: 220px; display: block; background: #fff; cursor: crosshair; }
  footer { padding: 6px 12px 12px; color: #555; font-size: 12px; }
  #error { color: #b00; white-space: pre-wrap; padding: 0 12px; font-weight: 600; }
</style>
</head>
<body>
<script>
  // Any error (bad data, no WebGL) is shown and marked on <body> for headless checks.
  window.onerror = function (message, source, line) {
    var text = String(message) + (line ? " (line " + line + ")" : "");
    document.body.dataset.viewerError = text;
    var box = document.getElementById("error");
    if (box) box.textContent = "viewer error: " + text;
  };
</script>
<header id="title"></header>
<div id="error"></div>
<div id="view"><div id="hint">drag: orbit, right-drag: pan, wheel: zoom</div></div>
<div id="bar">
  <button id="play" type="button">Play</button>
  <input id="slider" type="range" min="0" max="0" value="0" step="1" aria-label="frame">
  <span id="time"></span>
  <label>speed <select id="speed">
    <option value="2">2 frames/s</option><option value="5">5 frames/s</option>
    <option value="10" selected>10 frames/s</option><option value="20">20 frames/s</option>
    <option value="40">40 frames/s</option></select></label>
  <label>plot <select id="quantity">
    <option value="total">all spheres</option><option value="light">light</option>
    <option value="heavy">heavy</option></select></label>
</div>
<div id="counts"></div>
<canvas id="plot"></canvas>
<footer id="footer"></footer>
<script>@@THREE_JS@@</script>
<script>@@ORBIT_CONTROLS_JS@@</script>
<script type="application/json" id="meta">@@META_JSON@@</script>
<script type="application/octet-stream" id="positions">@@POSITIONS_B64@@</script>
<script>
(function () {
  "use strict";
  var meta = JSON.parse(document.getElementById("meta").textContent);
  var F = meta.frames, N = meta.spheres, K = meta.cell.K;
  var COMPARTMENT_COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"];

  // ---- data: uint16 per axis, [frame][sphere][axis], little-endian (as every browser's host) ----
  function decodePositions() {
    var text = atob(document.getElementById("positions").textContent.trim());
    var bytes = new Uint8Array(text.length);
    for (var i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    var q = new Uint16Array(bytes.buffer);
    if (q.length !== F * N * 3) throw new Error("position data holds " + q.length + " values, expected " + F * N * 3);
    return q;
  }
  var q = decodePositions();
  var scale = [0, 1, 2].map(function (a) { return (meta.hi[a] - meta.lo[a]) / 65535; });

  // ---- scene ----
  var view = document.getElementById("view");
  var renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.insertBefore(renderer.domElement, view.firstChild);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  var camera = new THREE.PerspectiveCamera(30, 1, 0.5, 20000);
  camera.up.set(0, 0, 1);  // z is up in the simulation
  var L = K * meta.cell.Lx, W = meta.cell.Ly, Z = meta.zTop;
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.65);
  sun.position.set(-0.4 * L, -1.2 * L, 1.5 * L);
  scene.add(sun);
  var fill = new THREE.DirectionalLight(0xffffff, 0.25);
  fill.position.set(L, 0.5 * L, 0.3 * L);
  scene.add(fill);

  function box(lo, hi, material) {
    var m = new THREE.Mesh(new THREE.BoxBufferGeometry(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]), material);
    m.position.set(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]));
    return m;
  }
  // Partitions: translucent panes around their window slot (the slot is the gap between panes),
  // with their edges drawn so the slot reads at any angle. depthWrite off: spheres behind show.
  function addWalls() {
    var pane = new THREE.MeshPhongMaterial({ color: 0x8fb3cc, transparent: true, opacity: 0.28,
      depthWrite: false, side: THREE.DoubleSide });
    var back = new THREE.MeshPhongMaterial({ color: 0xb8c4cc, transparent: true, opacity: 0.12,
      depthWrite: false, side: THREE.DoubleSide });
    var edge = new THREE.LineBasicMaterial({ color: 0x4d6a80, transparent: true, opacity: 0.7 });
    meta.panes.forEach(function (p) {
      var m = box(p.lo, p.hi, p.kind === "back" ? back : pane);
      m.renderOrder = 1;
      scene.add(m);
      if (p.kind !== "back") {
        var e = new THREE.LineSegments(new THREE.EdgesGeometry(m.geometry), edge);
        e.position.copy(m.position);
        scene.add(e);
      }
    });
    var floor = box([-2, -2, -1.5], [L + 2, W + 2, 0], new THREE.MeshPhongMaterial({ color: 0x9a9a96 }));
    scene.add(floor);
  }
  // Compartment numbers 1..K under the floor's front edge, as sprites that always face the camera.
  function addLabels() {
    for (var k = 0; k < K; ++k) {
      var c = document.createElement("canvas");
      c.width = c.height = 64;
      var g = c.getContext("2d");
      g.font = "bold 44px sans-serif"; g.fillStyle = "#333"; g.textAlign = "center"; g.textBaseline = "middle";
      g.fillText(String(k + 1), 32, 34);
      var s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c), depthTest: false }));
      var size = 0.12 * meta.cell.Lx;
      s.scale.set(size, size, 1);
      s.position.set((k + 0.5) * meta.cell.Lx, -0.08 * W, -0.6 * size);
      scene.add(s);
    }
  }
  // Two instanced meshes, light (red) and heavy (blue): r111's InstancedMesh has no per-instance
  // colour. Each instance matrix is the radius on the diagonal; a frame writes the translations.
  var groups = [];
  function addSpheres() {
    var geometry = new THREE.SphereBufferGeometry(1, 16, 12);
    [[0, 0xcc1410], [1, 0x1438cc]].forEach(function (sc) {
      var ids = [];
      meta.species.forEach(function (s, i) { if (s === sc[0]) ids.push(i); });
      if (ids.length === 0) return;
      var mesh = new THREE.InstancedMesh(geometry, new THREE.MeshPhongMaterial({ color: sc[1], shininess: 40 }),
        ids.length);
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;  // its bounding sphere is the unit sphere at the origin, not the gas
      var a = mesh.instanceMatrix.array;
      for (var i = 0; i < ids.length; ++i) {
        a[16 * i] = a[16 * i + 5] = a[16 * i + 10] = meta.radius;
        a[16 * i + 15] = 1;
      }
      scene.add(mesh);
      groups.push({ mesh: mesh, ids: ids });
    });
  }
  function showPositions(f) {
    var base = f * N * 3;
    groups.forEach(function (gr) {
      var a = gr.mesh.instanceMatrix.array;
      for (var i = 0; i < gr.ids.length; ++i) {
        var o = base + 3 * gr.ids[i];
        a[16 * i + 12] = meta.lo[0] + q[o] * scale[0];
        a[16 * i + 13] = meta.lo[1] + q[o + 1] * scale[1];
        a[16 * i + 14] = meta.lo[2] + q[o + 2] * scale[2];
      }
      gr.mesh.instanceMatrix.needsUpdate = true;
    });
  }
  addWalls();
  addLabels();
  addSpheres();

  // ---- camera: from the front (-y), a little to the left and above, fitted to the cell ----
  var target = new THREE.Vector3(0.5 * L, 0.5 * W, 0.42 * Z);
  var direction = new THREE.Vector3(-Math.sin(18 * Math.PI / 180), -Math.cos(18 * Math.PI / 180),
    Math.tan(22 * Math.PI / 180)).normalize();
  function fitCamera() {
    // Projection scales as 1/distance from far away: a few rescalings fit the corners to 90 %.
    var d = 2 * Math.max(L, W, Z);
    for (var pass = 0; pass < 5; ++pass) {
      camera.position.copy(direction).multiplyScalar(d).add(target);
      camera.lookAt(target);
      camera.updateMatrixWorld();
      var extent = 0;
      for (var c = 0; c < 8; ++c) {
        var p = new THREE.Vector3(c & 1 ? L : 0, c & 2 ? W : 0, c & 4 ? Z : -1.5).project(camera);
        extent = Math.max(extent, Math.abs(p.x), Math.abs(p.y));
      }
      d *= extent / 0.9;
    }
    camera.position.copy(direction).multiplyScalar(d).add(target);
  }
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(target);
  var dirty = true;
  controls.addEventListener("change", function () { dirty = true; });
  function resize() {
    var w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    dirty = true;
  }
  resize();
  fitCamera();
  controls.update();
  window.addEventListener("resize", function () { resize(); drawPlot(); });

  // ---- counts plot: per-compartment counts vs time, with the shown frame's time as a cursor ----
  var plot = document.getElementById("plot");
  var quantity = document.getElementById("quantity");
  var series = meta.series;
  var PLOT_LEFT = 56, PLOT_RIGHT = 180;  // margins: the axis labels, the legend
  function seriesValue(i, k) {
    var v = quantity.value;
    return (v === "heavy" ? 0 : series.Nl[i][k]) + (v === "light" ? 0 : series.Nh[i][k]);
  }
  // A tick spacing of 1, 2 or 5 times a power of ten, near `raw`.
  function niceStep(raw) {
    var p = Math.pow(10, Math.floor(Math.log10(raw))), m = raw / p;
    return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
  }
  function drawPlot() {
    var dpr = window.devicePixelRatio || 1, w = plot.clientWidth, h = plot.clientHeight;
    plot.width = Math.round(w * dpr); plot.height = Math.round(h * dpr);
    var g = plot.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    var left = PLOT_LEFT, right = PLOT_RIGHT, top = 12, bottom = 34;
    var t0 = series.t[0], t1 = series.t[series.t.length - 1];
    if (!(t1 > t0)) t1 = t0 + 1;
    var ymax = 1;
    for (var i = 0; i < series.t.length; ++i) for (var k = 0; k < K; ++k) ymax = Math.max(ymax, seriesValue(i, k));
    var X = function (t) { return left + (t - t0) / (t1 - t0) * (w - left - right); };
    var Y = function (n) { return h - bottom - n / ymax * (h - top - bottom); };
    g.strokeStyle = "#999"; g.lineWidth = 1; g.font = "12px sans-serif"; g.fillStyle = "#333";
    g.strokeRect(left, top, w - left - right, h - top - bottom);
    g.textAlign = "right"; g.textBaseline = "middle";
    [0, 0.5, 1].forEach(function (f) { g.fillText(String(Math.round(f * ymax)), left - 6, Y(f * ymax)); });
    g.textAlign = "center"; g.textBaseline = "top";
    var step = niceStep((t1 - t0) / 6);
    for (var t = Math.ceil(t0 / step) * step; t <= t1 + 1e-9 * step; t += step)
      g.fillText(String(Number(t.toPrecision(6))), X(t), h - bottom + 4);
    g.fillText("time t", left + 0.5 * (w - left - right), h - 16);
    for (var kk = 0; kk < K; ++kk) {
      g.strokeStyle = COMPARTMENT_COLOURS[kk % COMPARTMENT_COLOURS.length]; g.lineWidth = 1.5;
      g.beginPath();
      for (var ii = 0; ii < series.t.length; ++ii) {
        var x = X(series.t[ii]), y = Y(seriesValue(ii, kk));
        if (ii === 0) g.moveTo(x, y); else g.lineTo(x, y);
      }
      g.stroke();
      g.fillStyle = g.strokeStyle; g.textAlign = "left"; g.textBaseline = "middle";
      g.fillText("compartment " + (kk + 1), w - right + 12, top + 10 + 18 * kk);
    }
    g.fillStyle = "#555";
    g.fillText(quantity.options[quantity.selectedIndex].text + ", from " + series.source, w - right + 12,
      top + 16 + 18 * K, right - 14);
    var tc = X(meta.times[frame]);
    g.strokeStyle = "#000"; g.lineWidth = 1.5; g.setLineDash([4, 3]);
    g.beginPath(); g.moveTo(tc, top); g.lineTo(tc, h - bottom); g.stroke(); g.setLineDash([]);
  }
  plot.addEventListener("click", function (ev) {  // seek to the frame nearest the clicked time
    var r = plot.getBoundingClientRect(), left = PLOT_LEFT, right = PLOT_RIGHT;
    var t0 = series.t[0], t1 = series.t[series.t.length - 1];
    var t = t0 + (ev.clientX - r.left - left) / (r.width - left - right) * (t1 - t0);
    var best = 0;
    for (var f = 0; f < F; ++f) if (Math.abs(meta.times[f] - t) < Math.abs(meta.times[best] - t)) best = f;
    setFrame(best);
  });
  quantity.addEventListener("change", drawPlot);

  // ---- frames, playback ----
  var frame = 0, playing = false, last = 0;
  var slider = document.getElementById("slider"), play = document.getElementById("play");
  var speed = document.getElementById("speed");
  slider.max = String(F - 1);
  function showCounts(f) {
    var c = meta.frameCounts[f], html = "";
    for (var k = 0; k < K; ++k)
      html += "<span>" + (k + 1) + ": <span class=l>" + c[k] + "</span> + <span class=h>" + c[K + k] +
        "</span> = " + (c[k] + c[K + k]) + "</span>";
    document.getElementById("counts").innerHTML = "<span>light + heavy per compartment</span>" + html;
  }
  function setFrame(f) {
    frame = Math.max(0, Math.min(F - 1, f));
    slider.value = String(frame);
    showPositions(frame);
    showCounts(frame);
    document.getElementById("time").textContent = "t = " + meta.times[frame].toFixed(1) +
      "  (" + (frame + 1) + "/" + F + ")";
    drawPlot();
    dirty = true;
  }
  slider.addEventListener("input", function () { setFrame(parseInt(slider.value, 10)); });
  function setPlaying(p) { playing = p && F > 1; play.textContent = playing ? "Pause" : "Play"; }
  play.addEventListener("click", function () {
    if (!playing && frame === F - 1) setFrame(0);
    setPlaying(!playing);
  });
  function tick(now) {
    if (playing && now - last >= 1000 / parseFloat(speed.value)) {
      last = now;
      if (frame === F - 1) setPlaying(false); else setFrame(frame + 1);
    }
    if (dirty) { renderer.render(scene, camera); dirty = false; }
    requestAnimationFrame(tick);
  }

  // A page address ending in #frame=N opens at frame N (1-based); #play starts playing.
  var start = /frame=(\d+)/.exec(location.hash);
  document.getElementById("title").textContent = "granclock view: " + meta.title + "  (K = " + K +
    (meta.cell.cyclic ? ", ring" : ", line") + ", windows " + meta.cell.window_h + " \u2264 z \u2264 " +
    (meta.cell.window_h + meta.cell.window_H) + ")";
  document.getElementById("footer").textContent = meta.info +
    " three.js r" + THREE.REVISION + " (Debian libjs-three) is inlined: the page fetches nothing.";
  setFrame(start ? parseInt(start[1], 10) - 1 : 0);
  setPlaying(/play/.test(location.hash));
  renderer.render(scene, camera);
  dirty = false;
  document.body.dataset.viewerReady = "frames=" + F + " spheres=" + N;
  requestAnimationFrame(tick);
})();
</script>
</body>
</html>
)VIEWER";

}  // namespace

std::string_view viewer_template() {
  return kTemplate;
}

}  // namespace granclock::render
