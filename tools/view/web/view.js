// The page of atc_view: draws the frames the viewer sends over /ws
// (schema version 1, tools/view/README.md) on a canvas, with pan and zoom,
// and in a replay the controls (play, pause, speed, seek). It reports what
// it drew through window.atcView.report() and the body's data attributes,
// which the browser tests read.
'use strict';
(function () {
  const SCHEMA = 1;
  const TRAIL_STEPS = 10;        // history trail, in radar sweeps
  const LOSS_SHOWN_STEPS = 15;   // a loss stays marked this many steps after it happened
  const HISTORY_MAX = 20000;     // frames remembered for report()
  const params = new URLSearchParams(location.search);
  const canvas = document.getElementById('radar');
  const ctx = canvas.getContext('2d');
  const $ = (id) => document.getElementById(id);

  let hello = null;
  let frame = null;
  let replayState = null;
  let fields = {};
  const trails = new Map();  // aircraft id -> [[x, y], ...]
  let trailKey = '';
  const view = { cx: 0, cy: 0, scale: 2, fitted: false };
  // What the tests read: every frame drawn, the losses marked.
  const report = { connected: false, mode: '', frames: 0, sim: -1, step: -1, drawn: 0, in_air: 0, los_marked: [],
                   los_seen: [], history: {}, mismatches: 0, closed: '' };
  const losSeen = new Set();
  let socket = null;
  let retryMs = 500;
  let initialSeekDone = false;
  let snapshot = null;

  function send(msg) {
    if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(Object.assign({ v: SCHEMA, type: 'control' }, msg)));
  }

  function connect() {
    socket = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws');
    socket.onopen = () => { report.connected = true; retryMs = 500; $('status').textContent = ''; };
    socket.onmessage = (ev) => {
      let m;
      try { m = JSON.parse(ev.data); } catch (e) { return; }
      if (m.v !== SCHEMA) { $('status').textContent = 'viewer speaks schema ' + m.v + ', page ' + SCHEMA; return; }
      if (m.type === 'hello') onHello(m);
      else if (m.type === 'frame') onFrame(m);
      else if (m.type === 'replay_state') onReplayState(m);
    };
    socket.onclose = (ev) => {
      report.connected = false;
      report.closed = ev.code + (ev.reason ? ' ' + ev.reason : '');
      $('status').textContent = 'disconnected' + (ev.reason ? ' (' + ev.reason + ')' : '') + ', retrying';
      setTimeout(connect, retryMs);
      retryMs = Math.min(retryMs * 2, 5000);
    };
  }

  function onHello(m) {
    hello = m;
    report.mode = m.mode;
    fields = {};
    m.aircraft_fields.forEach((f, i) => { fields[f] = i; });
    $('mode').textContent = m.mode;
    $('policy').textContent = m.run.policy || '?';
    $('qos').textContent = m.run.qos || '?';
    $('time-mode').textContent = m.run.time_mode || m.run.source || '';
    document.title = 'ATC-DODA ' + m.mode + ' · ' + m.sector.name;
    $('replay').hidden = m.mode !== 'replay';
    if (m.mode === 'replay') setupReplay(m);
    if (!view.fitted) fit();
    draw();
  }

  function setupReplay(m) {
    const choice = $('sim-choice');
    choice.innerHTML = '';
    m.replay.forEach((s) => {
      const o = document.createElement('option');
      o.value = s.sim; o.textContent = s.sim + ' (' + s.loss_steps.length + ' LoS)';
      choice.appendChild(o);
    });
    if (!initialSeekDone && (params.has('step') || params.has('sim'))) {
      initialSeekDone = true;
      const sim = parseInt(params.get('sim') || '0', 10);
      const step = parseInt(params.get('step') || '0', 10);
      if (params.get('pause') !== '0') send({ action: 'pause' });
      send({ action: 'seek', sim: sim, step: step });
    }
  }

  function simIndex(sim) { return hello ? hello.replay.find((s) => s.sim === sim) : null; }

  function onReplayState(m) {
    replayState = m;
    $('play').textContent = m.playing ? 'pause' : 'play';
    $('speed').value = String(m.speed);
    $('sim-choice').value = String(m.sim);
    const s = simIndex(m.sim);
    if (!s) return;
    const t = $('timeline');
    t.min = s.first_step; t.max = s.last_step; t.value = m.step;
    $('step-label').textContent = 'step ' + m.step + ' / ' + s.last_step;
    const marks = $('marks');
    if (marks.dataset.sim !== String(m.sim)) {
      marks.dataset.sim = String(m.sim);
      marks.innerHTML = '';
      const span = Math.max(1, s.last_step - s.first_step);
      s.loss_steps.forEach((step) => {
        const e = document.createElement('span');
        e.style.left = (100 * (step - s.first_step) / span) + '%';
        marks.appendChild(e);
      });
    }
  }

  function onFrame(m) {
    const key = m.sim + ':' + (replayState ? 'r' : 'l');
    // A new simulation, or a jump in a replay: the trails start again.
    if (key !== trailKey || (frame && (m.step < frame.step || m.step > frame.step + 1))) trails.clear();
    trailKey = key;
    frame = m;
    for (const a of m.aircraft) {
      const id = a[fields.id];
      const t = trails.get(id) || [];
      t.push([a[fields.x_nm], a[fields.y_nm]]);
      if (t.length > TRAIL_STEPS) t.shift();
      trails.set(id, t);
    }
    const ids = new Set(m.aircraft.map((a) => a[fields.id]));
    for (const id of trails.keys()) if (!ids.has(id)) trails.delete(id);
    draw();
  }

  // World (nm, north up) to screen pixels.
  function sx(x) { return canvas.width / 2 + (x - view.cx) * view.scale; }
  function sy(y) { return canvas.height / 2 - (y - view.cy) * view.scale; }

  function fit() {
    if (!hello) return;
    resize();
    let xs = [], ys = [];
    for (const r of hello.sector.routes) { xs.push(r.start_nm[0], r.exit_nm[0]); ys.push(r.start_nm[1], r.exit_nm[1]); }
    if (!xs.length) return;
    const minx = Math.min(...xs), maxx = Math.max(...xs), miny = Math.min(...ys), maxy = Math.max(...ys);
    view.cx = (minx + maxx) / 2; view.cy = (miny + maxy) / 2;
    view.scale = 0.9 * Math.min(canvas.width / Math.max(1, maxx - minx + 20), canvas.height / Math.max(1, maxy - miny + 20));
    view.fitted = true;
  }

  function resize() {
    const r = canvas.getBoundingClientRect();
    const w = Math.max(100, Math.round(r.width)), h = Math.max(100, Math.round(r.height));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
  }

  const ADVISORY_COLOUR = { 'slow': '#ffa64d', 'hold': '#9fe0b0', 'speed up': '#5ec8ff', '': '#cccccc' };

  function draw() {
    resize();
    ctx.fillStyle = '#0b1a14';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    if (!hello) return;
    drawSector();
    let drawn = 0;
    const marked = [];
    if (frame) {
      drawTrails();
      drawConflicts();
      marked.push(...drawLosses());
      for (const a of frame.aircraft) { drawAircraft(a); drawn++; }
      updateCounts();
      drawInfoBox();
      recordFrame(drawn, marked);
    }
  }

  function drawSector() {
    ctx.lineWidth = 1;
    ctx.font = '11px sans-serif';
    for (const r of hello.sector.routes) {
      ctx.strokeStyle = '#2f5e48';
      ctx.setLineDash([]);
      ctx.beginPath(); ctx.moveTo(sx(r.start_nm[0]), sy(r.start_nm[1])); ctx.lineTo(sx(r.exit_nm[0]), sy(r.exit_nm[1])); ctx.stroke();
      // The exit: an aircraft this close to it has left the sector.
      ctx.strokeStyle = '#4f8f70';
      ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.arc(sx(r.exit_nm[0]), sy(r.exit_nm[1]), hello.sector.exit_nm * view.scale, 0, 2 * Math.PI); ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = '#6fae8e';
      ctx.fillText(r.name, sx(r.start_nm[0]) + 4, sy(r.start_nm[1]) - 4);
    }
  }

  function drawTrails() {
    ctx.fillStyle = '#4f8f70';
    for (const t of trails.values()) {
      for (let i = 0; i + 1 < t.length; i++) { ctx.fillRect(sx(t[i][0]) - 1, sy(t[i][1]) - 1, 2, 2); }
    }
  }

  function position(id) {
    const a = frame.aircraft.find((x) => x[fields.id] === id);
    return a ? [a[fields.x_nm], a[fields.y_nm]] : null;
  }

  function drawConflicts() {
    ctx.strokeStyle = '#ffe066';
    ctx.setLineDash([5, 4]);
    ctx.lineWidth = 1;
    for (const [a, b] of frame.conflicts) {
      const pa = position(a), pb = position(b);
      if (!pa || !pb) continue;
      ctx.beginPath(); ctx.moveTo(sx(pa[0]), sy(pa[1])); ctx.lineTo(sx(pb[0]), sy(pb[1])); ctx.stroke();
    }
    ctx.setLineDash([]);
  }

  // Every loss of the last few steps: the LoS radius (3 nm) around each of
  // the pair, the other inside it, and the pair's line.
  function drawLosses() {
    const marked = [];
    const r = hello.sector.los_nm * view.scale;
    ctx.lineWidth = 2;
    for (const l of frame.losses) {
      const [step, a, b, xa, ya, xb, yb] = l;
      if (step > frame.step || step < frame.step - LOSS_SHOWN_STEPS) continue;
      const fresh = step >= frame.step - 1;
      ctx.strokeStyle = fresh ? '#ff4d4d' : 'rgba(255, 77, 77, 0.45)';
      for (const [x, y] of [[xa, ya], [xb, yb]]) { ctx.beginPath(); ctx.arc(sx(x), sy(y), Math.max(r, 5), 0, 2 * Math.PI); ctx.stroke(); }
      ctx.beginPath(); ctx.moveTo(sx(xa), sy(ya)); ctx.lineTo(sx(xb), sy(yb)); ctx.stroke();
      ctx.fillStyle = '#ff6b6b';
      ctx.font = 'bold 11px sans-serif';
      ctx.fillText('LoS ' + a + '-' + b, sx((xa + xb) / 2) + 8, sy((ya + yb) / 2) + 14);
      marked.push(a + '-' + b + '@' + step);
    }
    ctx.lineWidth = 1;
    return marked;
  }

  function drawAircraft(a) {
    const x = sx(a[fields.x_nm]), y = sy(a[fields.y_nm]);
    const h = a[fields.heading_deg] * Math.PI / 180;
    const adv = a[fields.advisory];
    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(h);
    ctx.fillStyle = ADVISORY_COLOUR[adv] || '#cccccc';
    ctx.beginPath(); ctx.moveTo(0, -7); ctx.lineTo(5, 5); ctx.lineTo(-5, 5); ctx.closePath(); ctx.fill();
    ctx.restore();
    ctx.fillStyle = '#e6f5ec';
    ctx.font = '11px sans-serif';
    ctx.fillText(String(a[fields.id]), x + 8, y - 2);
    ctx.fillStyle = '#9fc7b0';
    ctx.fillText(Math.round(a[fields.cas_kts]) + ' kt ' + adv, x + 8, y + 10);
  }

  // The counts in the picture too, so that a saved picture says what it shows.
  function drawInfoBox() {
    const lines = [
      hello.sector.name + ' · ' + hello.mode + ' · sim ' + frame.sim + ' · step ' + frame.step + ' · ' + clockText(frame.t_s),
      'in the air ' + frame.counts.in_air + ' · exits ' + frame.counts.exits + ' · LoS ' + frame.counts.los +
        ' · score ' + frame.counts.score,
      [hello.run.policy, hello.run.qos, hello.run.time_mode].filter((x) => x).join(' · '),
    ];
    ctx.font = '12px sans-serif';
    const w = Math.max(...lines.map((l) => ctx.measureText(l).width)) + 16;
    ctx.fillStyle = 'rgba(16, 38, 29, 0.85)';
    ctx.fillRect(8, 8, w, 16 * lines.length + 8);
    ctx.fillStyle = '#e6f5ec';
    lines.forEach((l, i) => ctx.fillText(l, 16, 24 + 16 * i));
  }

  function clockText(t) {
    const s = Math.floor(t), h = Math.floor(s / 3600), m = Math.floor(s / 60) % 60;
    return (h ? h + ':' : '') + String(m).padStart(2, '0') + ':' + String(s % 60).padStart(2, '0');
  }

  function updateCounts() {
    $('sim').textContent = frame.sim;
    $('clock').textContent = clockText(frame.t_s) + ' (step ' + frame.step + (frame.phase !== 'step' ? ', ' + frame.phase : '') + ')';
    $('in-air').textContent = frame.counts.in_air;
    $('exits').textContent = frame.counts.exits;
    $('los').textContent = frame.counts.los;
    $('score').textContent = frame.counts.score;
  }

  function recordFrame(drawn, marked) {
    report.frames++;
    report.sim = frame.sim;
    report.step = frame.step;
    report.drawn = drawn;
    report.in_air = frame.counts.in_air;
    report.los_marked = marked;
    if (drawn !== frame.aircraft.length) report.mismatches++;
    const key = frame.sim + ':' + frame.step;
    if (Object.keys(report.history).length < HISTORY_MAX || key in report.history) report.history[key] = drawn;
    for (const m of marked) {
      const k = frame.sim + ':' + m;
      if (!losSeen.has(k)) { losSeen.add(k); report.los_seen.push(k); }
    }
    // ?snapshot=N: keep the picture of the first frame with at least N
    // aircraft and a loss being marked (a live frame lasts milliseconds in
    // lockstep: too short for a screenshot taken from outside).
    const want = parseInt(params.get('snapshot') || '0', 10);
    if (want > 0 && !snapshot && drawn >= want && marked.some((m) => Number(m.split('@')[1]) >= frame.step - 1)) {
      snapshot = canvas.toDataURL('image/png');
    }
    const d = document.body.dataset;
    d.frames = report.frames; d.sim = frame.sim; d.step = frame.step; d.drawn = drawn;
    d.inAir = frame.counts.in_air; d.losMarked = marked.join(' ');
  }

  // Pan and zoom.
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = [e.clientX, e.clientY]; canvas.style.cursor = 'grabbing'; });
  window.addEventListener('mouseup', () => { drag = null; canvas.style.cursor = 'grab'; });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    view.cx -= (e.clientX - drag[0]) / view.scale; view.cy += (e.clientY - drag[1]) / view.scale;
    drag = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    const mx = e.clientX - r.left, my = e.clientY - r.top;
    const wx = view.cx + (mx - canvas.width / 2) / view.scale, wy = view.cy - (my - canvas.height / 2) / view.scale;
    view.scale = Math.min(200, Math.max(0.05, view.scale * (e.deltaY < 0 ? 1.2 : 1 / 1.2)));
    view.cx = wx - (mx - canvas.width / 2) / view.scale; view.cy = wy + (my - canvas.height / 2) / view.scale;
    draw();
  }, { passive: false });
  canvas.addEventListener('dblclick', () => { fit(); draw(); });
  window.addEventListener('resize', () => draw());

  // Replay controls.
  $('play').addEventListener('click', () => send({ action: replayState && replayState.playing ? 'pause' : 'play' }));
  $('speed').addEventListener('change', (e) => send({ action: 'speed', value: Number(e.target.value) }));
  $('sim-choice').addEventListener('change', (e) => send({ action: 'seek', sim: Number(e.target.value), step: 0 }));
  $('timeline').addEventListener('input', (e) => {
    if (replayState) send({ action: 'seek', sim: replayState.sim, step: Number(e.target.value) });
  });
  function jumpLoss(dir) {
    if (!replayState) return;
    const s = simIndex(replayState.sim);
    if (!s) return;
    const steps = s.loss_steps.filter((x) => (dir > 0 ? x > replayState.step : x < replayState.step));
    if (!steps.length) return;
    send({ action: 'pause' });
    send({ action: 'seek', sim: replayState.sim, step: dir > 0 ? Math.min(...steps) : Math.max(...steps) });
  }
  $('next-los').addEventListener('click', () => jumpLoss(1));
  $('prev-los').addEventListener('click', () => jumpLoss(-1));

  window.atcView = { report: () => JSON.parse(JSON.stringify(report)), snapshot: () => snapshot };
  connect();
})();
