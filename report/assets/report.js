(function () {
  'use strict';
  var holder = document.getElementById('plan-view');
  var dataEl = document.getElementById('playback-data');
  var data = dataEl ? JSON.parse(dataEl.textContent) : { events: [] };
  var scrubber = document.getElementById('scrubber'), timeOut = document.getElementById('time');
  var svg = null, full = null, fullText = '', view = null;
  var ev = null, layer = null, ox = 0, oy = 0, scale = 1, top = 0, vehicles = [];
  var t = 0, rate = 1, playing = false, last = null;

  function applyView() { svg.setAttribute('viewBox', view.join(' ')); }
  function zoom(factor, cx, cy) {
    var w = view[2] * factor, h = view[3] * factor;
    if (w > full[2] * 4 || w < full[2] / 50) return;
    view = [cx - (cx - view[0]) * factor, cy - (cy - view[1]) * factor, w, h];
    applyView();
  }
  function centre() { return [view[0] + view[2] / 2, view[1] + view[3] / 2]; }
  // A screen point in the drawing's coordinates (the letterboxing of preserveAspectRatio included).
  function toSvg(evt) {
    var p = svg.createSVGPoint();
    p.x = evt.clientX;
    p.y = evt.clientY;
    p = p.matrixTransform(svg.getScreenCTM().inverse());
    return [p.x, p.y];
  }
  document.getElementById('zoom-in').addEventListener('click', function () { var c = centre(); zoom(1 / 1.5, c[0], c[1]); });
  document.getElementById('zoom-out').addEventListener('click', function () { var c = centre(); zoom(1.5, c[0], c[1]); });
  document.getElementById('zoom-reset').addEventListener('click', function () {
    view = full.slice();
    svg.setAttribute('viewBox', fullText);
  });
  holder.addEventListener('wheel', function (evt) {
    evt.preventDefault();
    var p = toSvg(evt);
    zoom(evt.deltaY < 0 ? 1 / 1.2 : 1.2, p[0], p[1]);
  }, { passive: false });
  var drag = null;
  holder.addEventListener('pointerdown', function (evt) { drag = toSvg(evt); holder.setPointerCapture(evt.pointerId); });
  holder.addEventListener('pointermove', function (evt) {
    if (!drag) return;
    var p = toSvg(evt);
    view[0] -= p[0] - drag[0];
    view[1] -= p[1] - drag[1];
    applyView();
  });
  holder.addEventListener('pointerup', function () { drag = null; });

  // The sample interval [i, i+1] holding t, and the fraction of the way through it.
  function locate(ts, time) {
    if (time <= ts[0]) return [0, 0];
    var n = ts.length;
    if (time >= ts[n - 1]) return [n - 1, 0];
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= time) lo = mid; else hi = mid; }
    return [lo, (time - ts[lo]) / (ts[hi] - ts[lo])];
  }
  function lerp(a, i, f) { return f === 0 ? a[i] : a[i] + (a[i + 1] - a[i]) * f; }
  // The vehicles at time t. At t = 0 the moving outlines are hidden: they would lie on the outlines
  // at impact and the impact point.
  function draw() {
    vehicles.forEach(function (v) {
      var d = v.data, at = locate(d.t_s, t), i = at[0], f = at[1];
      var x = lerp(d.x_W_m, i, f), y = lerp(d.y_W_m, i, f), psi = lerp(d.heading_rad, i, f);
      var c = Math.cos(psi), s = Math.sin(psi);
      var pts = d.outline_B_m.map(function (p) {
        var X = c * p[0] - s * p[1] + x, Y = s * p[0] + c * p[1] + y;
        return ((X - ox) * scale).toFixed(2) + ',' + (top + (Y - oy) * scale).toFixed(2);
      });
      v.shape.setAttribute('points', pts.join(' '));
      v.shape.setAttribute('visibility', t > 0 ? 'visible' : 'hidden');
      var vx = lerp(d.vx_W_mps, i, f), vy = lerp(d.vy_W_mps, i, f);
      if (v.speed) v.speed.textContent = (Math.hypot(vx, vy) * data.speed_display_per_mps).toFixed(1);
      if (v.yaw) v.yaw.textContent = (lerp(d.yaw_rate_radps, i, f) * data.yaw_rate_display_per_radps).toFixed(1);
      if (v.state) v.state.textContent = t >= d.t_s[d.t_s.length - 1] ? '(' + d.status + ')' : '';
    });
    if (timeOut) timeOut.textContent = t.toFixed(2);
    if (scrubber) scrubber.value = t;
  }
  // Shows one event's plan view and binds the playback to its paths.
  function select(id) {
    holder.querySelectorAll('.plan-event').forEach(function (p) { p.hidden = p.dataset.event !== id; });
    svg = holder.querySelector('.plan-event[data-event="' + id + '"] svg');
    fullText = svg.getAttribute('viewBox');
    full = fullText.split(/\s+/).map(Number);
    view = full.slice();
    playing = false;
    t = 0;
    ev = data.events.filter(function (e) { return e.id === id; })[0] || null;
    layer = svg.querySelector('g.playback');
    vehicles = [];
    if (!ev || !layer) return;
    ox = Number(layer.dataset.originXM); oy = Number(layer.dataset.originYM);
    scale = Number(layer.dataset.pxPerM); top = Number(layer.dataset.topPx);
    vehicles = ev.vehicles.map(function (v) {
      var r = document.querySelector('.readout[data-id="' + v.id + '"]');
      return {
        data: v,
        shape: layer.querySelector('.playback-vehicle[data-id="' + v.id + '"]'),
        speed: r && r.querySelector('.speed-value'),
        yaw: r && r.querySelector('.yaw-value'),
        state: r && r.querySelector('.state')
      };
    });
    if (scrubber) scrubber.max = ev.t_end_s;
    draw();
  }
  function frame(now) {
    if (!playing) return;
    if (last !== null) t = Math.min(ev.t_end_s, t + (now - last) / 1000 * rate);
    last = now;
    draw();
    if (t >= ev.t_end_s) { playing = false; return; }
    requestAnimationFrame(frame);
  }
  if (scrubber) {
    document.getElementById('play').addEventListener('click', function () {
      if (playing || !ev || vehicles.length === 0) return;
      if (t >= ev.t_end_s) t = 0;
      playing = true;
      last = null;
      requestAnimationFrame(frame);
    });
    document.getElementById('pause').addEventListener('click', function () { playing = false; });
    scrubber.addEventListener('input', function () { playing = false; t = Number(scrubber.value); draw(); });
    document.querySelectorAll('.speed').forEach(function (b) {
      b.addEventListener('click', function () {
        rate = Number(b.dataset.rate);
        document.querySelectorAll('.speed').forEach(function (o) { o.setAttribute('aria-pressed', o === b ? 'true' : 'false'); });
      });
    });
  }
  document.querySelectorAll('input[name="event"]').forEach(function (r) {
    r.addEventListener('change', function () { if (r.checked) select(r.value); });
  });
  var checked = document.querySelector('input[name="event"]:checked');
  select(checked ? checked.value : holder.querySelector('.plan-event').dataset.event);
})();
