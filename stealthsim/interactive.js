/* stealthsim interactive viewer: the level at step t, its enemies and every run, on one canvas.
   Reads the JSON in #ss-data (see stealthsim/interactive.py for the encoding). No libraries. */
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("ss-data").textContent);
  var W = D.width, H = D.height, T = D.horizon, P = D.period, WH = W * H;
  var C = D.colors;

  function bytes(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) a[i] = s.charCodeAt(i);
    return a;
  }
  function bit(a, i) { return (a[i >> 3] >> (7 - (i & 7))) & 1; }
  function int16(b64) {
    var b = bytes(b64), out = new Int16Array(b.length >> 1);
    for (var i = 0; i < out.length; i++) out[i] = ((b[2 * i] | (b[2 * i + 1] << 8)) << 16) >> 16;
    return out;
  }
  // the one time rule (World.time_index): steps past the horizon repeat the last P steps
  function timeIndex(t) { return t < T ? t : T - P + ((t - T) % P); }

  var walls = bytes(D.walls), goal = bytes(D.goal), fov = bytes(D.fov);
  var E = D.enemies, nE = E.kind.length, poses = int16(E.poses);
  var S = D.scale;
  var seenCount = new Int32Array(WH);
  for (var r = 0; r < T; r++) {
    for (var c = 0; c < WH; c++) seenCount[c] += bit(fov, r * WH + c);
  }

  var canvas = document.getElementById("ss-canvas"), ctx = canvas.getContext("2d");
  var cs = Math.max(4, Math.min(32, Math.floor(Math.min(1040 / W, 680 / H))));
  var dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(W * cs * dpr);
  canvas.height = Math.round(H * cs * dpr);
  canvas.style.width = W * cs + "px";
  canvas.style.height = H * cs + "px";
  canvas.setAttribute("data-cell", String(cs));
  canvas.setAttribute("data-dpr", String(dpr));
  // world (x, y), y up -> canvas pixels, y down
  function px(x) { return x * cs; }
  function py(y) { return (H - y) * cs; }

  // the level, drawn once
  var base = document.createElement("canvas");
  base.width = canvas.width; base.height = canvas.height;
  (function drawLevel() {
    var g = base.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = C.floor; g.fillRect(0, 0, W * cs, H * cs);
    for (var y = 0; y < H; y++) {
      for (var x = 0; x < W; x++) {
        var i = y * W + x;
        if (bit(goal, i)) {
          g.globalAlpha = 0.35; g.fillStyle = C.goal;
          g.fillRect(px(x), py(y + 1), cs, cs); g.globalAlpha = 1;
        }
      }
    }
    if (cs >= 8) {
      g.strokeStyle = C.grid; g.globalAlpha = 0.5; g.lineWidth = 0.5; g.beginPath();
      for (var gx = 1; gx < W; gx++) { g.moveTo(px(gx), 0); g.lineTo(px(gx), H * cs); }
      for (var gy = 1; gy < H; gy++) { g.moveTo(0, py(gy)); g.lineTo(W * cs, py(gy)); }
      g.stroke(); g.globalAlpha = 1;
    }
    g.fillStyle = C.wall;
    for (var y2 = 0; y2 < H; y2++) {
      for (var x2 = 0; x2 < W; x2++) {
        if (bit(walls, y2 * W + x2)) g.fillRect(px(x2), py(y2 + 1), cs, cs);
      }
    }
    // start: a triangle pointing along its heading
    var sx = px(D.start[0] + 0.5), sy = py(D.start[1] + 0.5), a = -D.start[2] * Math.PI / 2;
    var r = cs * 0.42;
    g.fillStyle = C.start; g.strokeStyle = "white"; g.lineWidth = 1; g.beginPath();
    g.moveTo(sx + r * Math.cos(a), sy + r * Math.sin(a));
    g.lineTo(sx + r * Math.cos(a + 2.4), sy + r * Math.sin(a + 2.4));
    g.lineTo(sx + r * Math.cos(a - 2.4), sy + r * Math.sin(a - 2.4));
    g.closePath(); g.fill(); g.stroke();
    star(g, px(D.goal_xy[0]), py(D.goal_xy[1]), Math.max(5, cs * 0.5), C.goal);
  })();

  function star(g, x, y, r, color) {
    g.beginPath();
    for (var k = 0; k < 10; k++) {
      var rr = k % 2 ? r * 0.45 : r, a = -Math.PI / 2 + k * Math.PI / 5;
      g.lineTo(x + rr * Math.cos(a), y + rr * Math.sin(a));
    }
    g.closePath(); g.fillStyle = color; g.fill();
    g.strokeStyle = "#111"; g.lineWidth = 0.7; g.stroke();
  }

  // controls
  var slider = document.getElementById("ss-slider"), out = document.getElementById("ss-time");
  var play = document.getElementById("ss-play"), speed = document.getElementById("ss-speed");
  var tip = document.getElementById("ss-tip");
  slider.max = String(D.steps - 1);
  var shown = {}, onMap = {}, t = 0, timer = null, hover = null;

  var box = document.getElementById("ss-methods");
  D.methods.forEach(function (m) {
    shown[m.name] = true;
    var wins = m.runs.filter(function (r) { return r.success; }).length;
    var label = document.createElement("label");
    var input = document.createElement("input");
    input.type = "checkbox"; input.checked = true; input.setAttribute("data-method", m.name);
    input.addEventListener("change", function () { shown[m.name] = input.checked; draw(); });
    var sw = document.createElement("span");
    sw.className = "ss-swatch"; sw.style.borderTopColor = m.color;
    if (m.dash.length) sw.style.borderTopStyle = "dashed";
    var now = document.createElement("span");
    now.className = "ss-now"; now.setAttribute("data-method", m.name);
    label.appendChild(input); label.appendChild(sw);
    label.appendChild(document.createTextNode(
      m.name + " (" + m.runs.length + " run" + (m.runs.length === 1 ? "" : "s") + ", " +
      wins + " reached the goal"));
    label.appendChild(now); label.appendChild(document.createTextNode(")"));
    box.appendChild(label);
    onMap[m.name] = now;
  });

  function at(run, step) {  // index into run.xy at world step, or -1 before the run starts
    if (step < run.t0) return -1;
    return Math.min(step - run.t0, run.xy.length / 2 - 1);
  }

  function drawEnemies(row) {
    for (var e = 0; e < nE; e++) {
      var k = (row * nE + e) * 3;
      var x = poses[k] / S.pose, y = poses[k + 1] / S.pose, h = poses[k + 2] / S.heading;
      var K = D.kinds[E.kind[e]], color = K.color, rr = E.range[e] * cs, f = E.fov[e];
      var cx = px(x), cy = py(y);
      ctx.beginPath();
      if (f >= 360) {
        ctx.arc(cx, cy, rr, 0, 2 * Math.PI);
      } else {
        ctx.moveTo(cx, cy);
        ctx.arc(cx, cy, rr, -(h + f / 2) * Math.PI / 180, -(h - f / 2) * Math.PI / 180);
        ctx.closePath();
      }
      ctx.globalAlpha = 0.10; ctx.fillStyle = color; ctx.fill();
      ctx.globalAlpha = 0.6; ctx.strokeStyle = color; ctx.lineWidth = 1; ctx.stroke();
      ctx.globalAlpha = 1;
      var m = Math.max(3, cs * 0.32);
      ctx.fillStyle = color; ctx.strokeStyle = "white"; ctx.lineWidth = 1.2; ctx.beginPath();
      if (K.marker === "s") ctx.rect(cx - m, cy - m, 2 * m, 2 * m);  // a square
      else if (K.marker === "o") ctx.arc(cx, cy, m, 0, 2 * Math.PI);  // a dot
      else throw new Error("enemy kind " + E.kind[e] + ": no shape for marker " + K.marker);
      ctx.fill(); ctx.stroke();
    }
  }

  function endMark(x, y, reason, color) {
    var m = Math.max(3, cs * 0.3);
    if (reason === "goal") {  // arrived: the method's dot in a goal-green ring
      ctx.beginPath(); ctx.arc(x, y, m, 0, 2 * Math.PI); ctx.fillStyle = color; ctx.fill();
      ctx.strokeStyle = C.goal; ctx.lineWidth = 2.5; ctx.stroke();
      return;
    }
    ctx.strokeStyle = reason === "caught" ? C.caught : "#555"; ctx.lineWidth = 2.2;
    ctx.beginPath();
    ctx.moveTo(x - m, y - m); ctx.lineTo(x + m, y + m);
    ctx.moveTo(x + m, y - m); ctx.lineTo(x - m, y + m);
    ctx.stroke();
  }

  function drawRuns(step) {
    var drawn = [], R = S.run;
    D.methods.forEach(function (m) {
      // runs enter at their own step (QCON at its entry phases): say how many are on the map
      var entered = m.runs.filter(function (run) { return step >= run.t0; }).length;
      onMap[m.name].textContent = entered < m.runs.length ? "; " + entered + " entered by t" : "";
      if (!shown[m.name]) return;
      m.runs.forEach(function (run, ri) {
        var i = at(run, step);
        if (i < 0) return;
        ctx.strokeStyle = m.color; ctx.globalAlpha = 0.75; ctx.lineWidth = Math.max(1.5, cs / 8);
        ctx.setLineDash(m.dash.map(function (d) { return d * ctx.lineWidth; }));
        ctx.lineJoin = "round"; ctx.beginPath();
        for (var j = 0; j <= i; j++) {
          var qx = px((run.xy[2 * j] + 0.5) / R), qy = py((run.xy[2 * j + 1] + 0.5) / R);
          if (j === 0) ctx.moveTo(qx, qy); else ctx.lineTo(qx, qy);
        }
        ctx.stroke(); ctx.setLineDash([]); ctx.globalAlpha = 1;
        var x10 = run.xy[2 * i], y10 = run.xy[2 * i + 1];
        var x = px((x10 + 0.5) / R), y = py((y10 + 0.5) / R);
        var ended = step >= run.t0 + run.xy.length / 2 - 1;
        if (ended) endMark(x, y, run.reason, m.color);
        else {
          ctx.beginPath(); ctx.arc(x, y, Math.max(3, cs * 0.28), 0, 2 * Math.PI);
          ctx.fillStyle = m.color; ctx.fill();
          ctx.strokeStyle = "white"; ctx.lineWidth = 1.2; ctx.stroke();
        }
        drawn.push({method: m.name, run: ri, x10: x10, y10: y10,
                    cell: [Math.floor(x10 / R), Math.floor(y10 / R)], ended: ended});
      });
    });
    return drawn;
  }

  function draw() {
    var row = timeIndex(t);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(base, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = C.seen; ctx.globalAlpha = 0.55;
    for (var c = 0; c < WH; c++) {
      if (bit(fov, row * WH + c)) ctx.fillRect(px(c % W), py(Math.floor(c / W) + 1), cs, cs);
    }
    ctx.globalAlpha = 1;
    drawEnemies(row);
    var drawn = drawRuns(t);
    out.textContent = "t = " + t + (t >= T ? " (enemies as at step " + row + ")" : "") +
      " of " + (D.steps - 1);
    var b = document.body;
    b.setAttribute("data-t", String(t));
    b.setAttribute("data-row", String(row));
    b.setAttribute("data-positions", JSON.stringify(drawn));
    if (hover) {
      ctx.strokeStyle = "#111"; ctx.lineWidth = 1.5;
      ctx.strokeRect(px(hover[0]) + 0.75, py(hover[1] + 1) + 0.75, cs - 1.5, cs - 1.5);
      showTip(hover);
    }
  }

  function setT(value, fromHash) {
    var v = Math.max(0, Math.min(D.steps - 1, Math.round(Number(value) || 0)));
    t = v; slider.value = String(v); draw();
    if (!fromHash) {
      try { history.replaceState(null, "", "#t=" + v); } catch (err) { /* file:// in some */ }
    }
  }

  function fromHash() {
    var m = /(?:^#|&)t=(\d+)/.exec(location.hash);
    if (m) setT(parseInt(m[1], 10), true);
  }

  function stop() { if (timer) { clearInterval(timer); timer = null; } play.innerHTML = "&#9654;"; }
  function start() {
    stop();
    if (t >= D.steps - 1) setT(0);
    timer = setInterval(function () {
      if (t >= D.steps - 1) { stop(); return; }
      setT(t + 1);
    }, 1000 / Number(speed.value));
    play.innerHTML = "&#10074;&#10074;";
  }

  function showTip(cell) {
    var x = cell[0], y = cell[1], i = y * W + x, row = timeIndex(t);
    var text;
    if (bit(walls, i)) text = "cell (" + x + ", " + y + "): wall";
    else {
      var k = 100 * seenCount[i] / T;
      text = "cell (" + x + ", " + y + "): seen " + (k > 0 && k < 1 ? k.toFixed(1) : Math.round(k)) +
        " % of the time (" + seenCount[i] + " of " + T + " steps)" +
        (bit(fov, row * WH + i) ? "; seen now" : "");
    }
    tip.textContent = text; tip.hidden = false;
    tip.setAttribute("data-cell", x + "," + y);
    var left = px(x + 1) + 6;
    if (left + tip.offsetWidth > W * cs) left = Math.max(0, px(x) - 6 - tip.offsetWidth);
    tip.style.left = left + "px";
    tip.style.top = Math.max(0, py(y + 1) - 28) + "px";
  }

  slider.addEventListener("input", function () { stop(); setT(slider.value); });
  play.addEventListener("click", function () { if (timer) stop(); else start(); });
  speed.addEventListener("change", function () { if (timer) start(); });
  window.addEventListener("hashchange", fromHash);
  canvas.addEventListener("mousemove", function (ev) {
    var rect = canvas.getBoundingClientRect();
    var x = Math.floor((ev.clientX - rect.left) / rect.width * W);
    var y = H - 1 - Math.floor((ev.clientY - rect.top) / rect.height * H);
    if (x < 0 || y < 0 || x >= W || y >= H) return;
    if (!hover || hover[0] !== x || hover[1] !== y) { hover = [x, y]; draw(); }
  });
  canvas.addEventListener("mouseleave", function () { hover = null; tip.hidden = true; draw(); });
  document.addEventListener("keydown", function (ev) {
    var tag = ev.target && ev.target.tagName;
    if (tag === "INPUT" || tag === "SELECT" || tag === "BUTTON") return;  // they handle keys
    if (ev.key === "ArrowRight") { stop(); setT(t + 1); ev.preventDefault(); }
    else if (ev.key === "ArrowLeft") { stop(); setT(t - 1); ev.preventDefault(); }
    else if (ev.key === " ") {
      if (timer) stop(); else start();
      ev.preventDefault();
    }
  });
  setT(0, true);
  fromHash();
  document.body.setAttribute("data-viewer", "ready");
})();
