// The report's animation: both arms (forward kinematics of the recorded joint
// angles), the object at z = (x, y, theta), the planned pose z_d as a ghost,
// and the contact forces as arrows. No library, no network.
// With "#selftest" in the URL the page presses play itself, checks that the
// drawing changed, and writes its verdict into #selftest-result.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('run-data').textContent);
  var canvas = document.getElementById('scene');
  var selftest = window.location.hash === '#selftest';
  // the self-test reads the pixels back twice: tell the canvas so
  var ctx = canvas.getContext('2d', selftest ? { willReadFrequently: true } : undefined);
  var playBtn = document.getElementById('play');
  var slider = document.getElementById('slider');
  var timeEl = document.getElementById('time');
  var speedEl = document.getElementById('speed');
  var variantEl = document.getElementById('variant');

  var COLORS = { arm1: '#1f77b4', arm2: '#d62728', normal: '#2ca02c', tangent: '#9467bd', object: '#ff7f0e' };
  var state = { run: null, frame: 0, playing: false, simTime: 0, last: null, draws: 0, signature: '' };
  var view = null;

  function num(v) { return v === null || v === undefined ? NaN : v; }

  // Joint positions of one arm: absolute angles are the running sums of q.
  function joints(base, links, q) {
    var p = [base[0], base[1]], phi = 0, out = [[p[0], p[1]]];
    for (var k = 0; k < links.length; k++) {
      phi += num(q[k]);
      p = [p[0] + links[k] * Math.cos(phi), p[1] + links[k] * Math.sin(phi)];
      out.push(p);
    }
    return out;
  }

  function armAngles(fr, i, arm) {
    return arm === 0 ? [fr.q1[i], fr.q2[i], fr.q3[i]] : [fr.q4[i], fr.q5[i], fr.q6[i]];
  }

  // Corners of the object rectangle (width along u, height along n).
  function corners(g, x, y, th) {
    var c = Math.cos(th), s = Math.sin(th), hw = g.width / 2, hh = g.height / 2;
    return [[-hw, -hh], [hw, -hh], [hw, hh], [-hw, hh]].map(function (p) {
      return [x + p[0] * c - p[1] * s, y + p[0] * s + p[1] * c];
    });
  }

  // World-to-canvas transform fitted to everything the run ever draws.
  function fit(run) {
    var g = run.geometry, fr = run.frames, n = fr.t.length;
    var xs = [], ys = [];
    function add(p) { if (isFinite(p[0]) && isFinite(p[1])) { xs.push(p[0]); ys.push(p[1]); } }
    var step = Math.max(1, Math.floor(n / 200));
    // framed on the workspace: the arms, the plan, and the object while it is
    // held (a dropped object falling away does not set the frame)
    for (var i = 0; i < n; i += step) {
      for (var a = 0; a < 2; a++) joints(g.bases[a], g.links[a], armAngles(fr, i, a)).forEach(add);
      if (!fr.held || fr.held[i] !== 0) corners(g, num(fr.x[i]), num(fr.y[i]), num(fr.theta[i])).forEach(add);
      corners(g, num(fr.x_d[i]), num(fr.y_d[i]), num(fr.theta_d[i])).forEach(add);
    }
    if (xs.length === 0) { xs = [0, 1]; ys = [0, 1]; }
    var x0 = Math.min.apply(null, xs), x1 = Math.max.apply(null, xs);
    var y0 = Math.min.apply(null, ys), y1 = Math.max.apply(null, ys);
    var pad = 0.12 * Math.max(x1 - x0, y1 - y0, 0.1);
    x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
    // drawing band between the caption (top) and the scale note (bottom)
    var top = 30, bottom = canvas.height - 20, h = bottom - top;
    var scale = Math.min(canvas.width / (x1 - x0), h / (y1 - y0));
    var ox = (canvas.width - scale * (x1 - x0)) / 2, oy = (h - scale * (y1 - y0)) / 2;
    // arrows: the report's round scale, shared by the variants of a compare
    return {
      scale: scale, mPerN: run.m_per_n || 0,
      px: function (p) { return [ox + (p[0] - x0) * scale, bottom - oy - (p[1] - y0) * scale]; }
    };
  }

  function polyline(pts, close) {
    ctx.beginPath();
    pts.forEach(function (p, k) { var q = view.px(p); if (k === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
    if (close) ctx.closePath();
  }

  function arrow(from, vec, color) {
    var len = Math.hypot(vec[0], vec[1]);
    if (!isFinite(len) || len * view.scale < 2) return;
    var a = view.px(from), b = view.px([from[0] + vec[0], from[1] + vec[1]]);
    var ang = Math.atan2(b[1] - a[1], b[0] - a[0]), h = Math.min(12, 0.4 * Math.hypot(b[0] - a[0], b[1] - a[1]));
    ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 3;
    ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(b[0], b[1]);
    ctx.lineTo(b[0] - h * Math.cos(ang - 0.4), b[1] - h * Math.sin(ang - 0.4));
    ctx.lineTo(b[0] - h * Math.cos(ang + 0.4), b[1] - h * Math.sin(ang + 0.4));
    ctx.closePath(); ctx.fill();
  }

  function draw() {
    var run = state.run, g = run.geometry, fr = run.frames, i = state.frame;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fcfcfc'; ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.lineCap = 'round'; ctx.lineJoin = 'round';
    // planned path, and the path so far
    var path = [], done = [];
    for (var k = 0; k < fr.t.length; k++) {
      path.push([num(fr.x_d[k]), num(fr.y_d[k])]);
      if (k <= i) done.push([num(fr.x[k]), num(fr.y[k])]);
    }
    ctx.setLineDash([4, 5]); ctx.strokeStyle = '#999'; ctx.lineWidth = 1; polyline(path, false); ctx.stroke();
    ctx.setLineDash([]); ctx.strokeStyle = COLORS.object; ctx.lineWidth = 1.5; polyline(done, false); ctx.stroke();
    // ghost: the desired pose
    var x = num(fr.x[i]), y = num(fr.y[i]), th = num(fr.theta[i]);
    ctx.setLineDash([7, 5]); ctx.strokeStyle = '#777'; ctx.lineWidth = 1.5;
    polyline(corners(g, num(fr.x_d[i]), num(fr.y_d[i]), num(fr.theta_d[i])), true); ctx.stroke();
    ctx.setLineDash([]);
    // the object
    polyline(corners(g, x, y, th), true);
    ctx.fillStyle = 'rgba(255,127,14,0.25)'; ctx.fill();
    ctx.strokeStyle = COLORS.object; ctx.lineWidth = 2.5; ctx.stroke();
    var c = view.px([x, y]);
    ctx.fillStyle = COLORS.object; ctx.beginPath(); ctx.arc(c[0], c[1], 4, 0, 2 * Math.PI); ctx.fill();
    // the arms
    [0, 1].forEach(function (a) {
      var pts = joints(g.bases[a], g.links[a], armAngles(fr, i, a));
      var b = view.px(pts[0]);
      ctx.fillStyle = '#555';
      ctx.beginPath(); ctx.moveTo(b[0], b[1]); ctx.lineTo(b[0] - 12, b[1] + 16); ctx.lineTo(b[0] + 12, b[1] + 16); ctx.closePath(); ctx.fill();
      ctx.strokeStyle = a === 0 ? COLORS.arm1 : COLORS.arm2; ctx.lineWidth = 7;
      polyline(pts, false); ctx.stroke();
      ctx.fillStyle = '#fff'; ctx.lineWidth = 2;
      pts.forEach(function (p) { var q = view.px(p); ctx.beginPath(); ctx.arc(q[0], q[1], 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke(); });
      // the finger pad at the tip (friction plant): along the face, whose
      // direction is the tip's angle less the grasp's tip angle alpha_i
      if (g.pad_half_width) {
        var qa = armAngles(fr, i, a), phi = 0;
        for (var k = 0; k < qa.length; k++) phi += num(qa[k]);
        var tp = phi - g.tip_angles[a], tip = pts[pts.length - 1], hw = g.pad_half_width;
        var nv = [-Math.sin(tp), Math.cos(tp)];
        ctx.strokeStyle = '#333'; ctx.lineWidth = 6; ctx.lineCap = 'butt';
        polyline([[tip[0] - hw * nv[0], tip[1] - hw * nv[1]], [tip[0] + hw * nv[0], tip[1] + hw * nv[1]]], false); ctx.stroke();
        ctx.lineCap = 'round';
      }
    });
    // contact forces on the object: -(-1)^i f_i u and -lambda_i n at r_i = (-1)^i (L/2) u + Y_i n
    var u = [Math.cos(th), Math.sin(th)], n = [-Math.sin(th), Math.cos(th)];
    [[-1, fr.f1[i], fr.lambda1[i], g.offsets[0]], [1, fr.f2[i], fr.lambda2[i], g.offsets[1]]].forEach(function (cf) {
      var side = cf[0], f = num(cf[1]), lam = num(cf[2]), yo = cf[3];
      var p = [x + side * g.width / 2 * u[0] + yo * n[0], y + side * g.width / 2 * u[1] + yo * n[1]];
      var s = view.mPerN;
      arrow(p, [-side * f * s * u[0], -side * f * s * u[1]], COLORS.normal);
      arrow(p, [-lam * s * n[0], -lam * s * n[1]], COLORS.tangent);
    });
    // labels
    ctx.fillStyle = '#222'; ctx.font = '15px sans-serif';
    var t = num(fr.t[i]);
    var ex = (num(fr.x_d[i]) - x) * 1000, ey = (num(fr.y_d[i]) - y) * 1000, et = num(fr.theta_d[i]) - th;
    ctx.fillText(run.label + '   t = ' + t.toFixed(3) + ' s   e = (' + ex.toFixed(2) + ' mm, ' + ey.toFixed(2) + ' mm, ' + et.toFixed(4) + ' rad)   f1 = ' +
      num(fr.f1[i]).toFixed(1) + ' N   f2 = ' + num(fr.f2[i]).toFixed(1) + ' N', 10, 20);
    if (fr.held && fr.held[i] === 0) {
      ctx.fillStyle = '#b3261e'; ctx.font = 'bold 18px sans-serif';
      ctx.fillText('object dropped', 10, 44);
    }
    ctx.fillStyle = '#555'; ctx.font = '12px sans-serif';
    ctx.fillText('arrow of 0.1 m = ' + (view.mPerN > 0 ? String(Math.round(0.1 / view.mPerN * 1e6) / 1e6) : '0') + ' N' + (g.pad_half_width ? '   ·   dark bars: the finger pads' : '') + '   ·   dashed: desired pose z_d and planned path', 10, canvas.height - 8);
    timeEl.textContent = 't = ' + t.toFixed(3) + ' s';
    slider.value = String(i);
    state.draws += 1;
    state.signature = [i, x.toFixed(6), y.toFixed(6), th.toFixed(6)].join(' ');
  }

  // The last frame whose time is at most tt.
  function frameAt(tt) {
    var ts = state.run.frames.t, lo = 0, hi = ts.length - 1;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (ts[mid] <= tt) lo = mid; else hi = mid - 1; }
    return lo;
  }

  function tick(now) {
    if (!state.playing) return;
    if (state.last !== null) state.simTime += (now - state.last) / 1000 * parseFloat(speedEl.value);
    state.last = now;
    var ts = state.run.frames.t, end = ts[ts.length - 1];
    if (state.simTime >= end) { state.simTime = end; state.frame = ts.length - 1; draw(); setPlaying(false); return; }
    state.frame = frameAt(state.simTime);
    draw();
    window.requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    var ts = state.run.frames.t;
    if (on && state.frame >= ts.length - 1) { state.frame = 0; }
    if (on) state.simTime = num(ts[state.frame]);
    state.playing = on; state.last = null;
    playBtn.textContent = on ? 'Pause' : 'Play';
    if (on) window.requestAnimationFrame(tick);
  }

  function select(k) {
    state.run = data.runs[k];
    view = fit(state.run);
    slider.max = String(state.run.frames.t.length - 1);
    state.frame = Math.min(state.frame, state.run.frames.t.length - 1);
    draw();
  }

  playBtn.addEventListener('click', function () { setPlaying(!state.playing); });
  slider.addEventListener('input', function () {
    state.frame = parseInt(slider.value, 10) || 0;
    state.simTime = num(state.run.frames.t[state.frame]);
    state.last = null;
    draw();
  });
  if (variantEl) {
    data.runs.forEach(function (r, k) { var o = document.createElement('option'); o.value = String(k); o.textContent = r.label; variantEl.appendChild(o); });
    variantEl.addEventListener('change', function () { select(parseInt(variantEl.value, 10) || 0); });
  }
  select(0);
  window.dualarmScene = state;

  // Self-test: press play, wait, and check the drawing moved on.
  function pixelSum() {
    var d = ctx.getImageData(0, 0, canvas.width, canvas.height).data, s = 0;
    for (var k = 0; k < d.length; k += 7) s = (s * 31 + d[k]) % 1000000007;
    return s;
  }
  if (selftest) {
    var before = { frame: state.frame, signature: state.signature, pixels: pixelSum(), draws: state.draws };
    playBtn.click();
    window.setTimeout(function () {
      var after = { frame: state.frame, signature: state.signature, pixels: pixelSum(), draws: state.draws };
      var playingBeforePause = state.playing || state.frame === state.run.frames.t.length - 1;
      if (state.playing) playBtn.click();
      var errors = window.__reportErrors || [];
      var ok = after.frame > before.frame && after.signature !== before.signature && after.pixels !== before.pixels && playingBeforePause && !state.playing && errors.length === 0;
      var out = document.getElementById('selftest-result');
      out.hidden = false;
      out.textContent = 'SELFTEST ' + (ok ? 'PASS' : 'FAIL') + ' frame ' + before.frame + ' -> ' + after.frame +
        '; pose ' + JSON.stringify(before.signature) + ' -> ' + JSON.stringify(after.signature) +
        '; pixels ' + before.pixels + ' -> ' + after.pixels + '; draws ' + before.draws + ' -> ' + after.draws +
        '; errors: ' + (errors.length ? errors.join(' | ') : 'none');
    }, 800);
  }
})();
