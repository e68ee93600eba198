// efsim view: draws one or two planner traces embedded in this page (no
// network, no library). The data (tools/debug/view_data.cpp writes it):
//   {version: 1, runs: [run, run?], first_diff?: step}
//   run = {label, source, meta {world, env, seed, policy, model, outcome, total_time, dt},
//          geo {lanes [{w, c [x, y, ...]}], stop [ax, ay, bx, by], junction [x, y, yaw, l, w],
//               occ [[role, x, y, yaw, l, w]], route [x, y, ...], ego [l, w], samples [x, y, ...]},
//          n, t [s], ego [x, y, yaw, speed per step], pos [index into posnames], posnames,
//          applied / planned (one char per step: s stop, e edge, g go), released ('0'/'1' per step),
//          dec [rival id | -1 no DC | -2 stop-sign rule], vis, eye [x, y per step], sight ['01..' per step],
//          rivals [[id, x, y, yaw, speed, perceived, ...] per step], rinfo {id: [l, w, behavior]},
//          explain [text of `efsim explain --t` per step],
//          dcs {id: {steps [i], perc '01..', obs [[value per obsfactors] | null], marg {factor: [[permille...]]},
//                    vals [stop, edge, go per present step], want 'seg..'}},
//          factors {factor: [value names]}, obsfactors [names], explain_rival {id: text},
//          marks {release, hold [first, last] | null, line, end}}
'use strict';
(function () {
  const t0 = performance.now();
  const DATA = JSON.parse(document.getElementById('efsim-data').textContent);
  // Okabe–Ito.
  const C = { black: '#000000', orange: '#E69F00', sky: '#56B4E9', green: '#009E73', yellow: '#F0E442',
              blue: '#0072B2', vermillion: '#D55E00', purple: '#CC79A7', grey: '#999999' };
  const ACTION = { s: ['stop', C.vermillion], e: ['edge', C.orange], g: ['go', C.green] };
  const VALUE_COLOURS = [C.blue, C.orange, C.green, C.purple, C.sky, C.vermillion, C.yellow];
  const SPEEDS = [0.25, 0.5, 1, 2, 4];
  const runs = DATA.runs;
  const nmax = Math.max(...runs.map(r => r.n));
  const dt = runs[0].meta.dt;
  const $ = id => document.getElementById(id);

  const state = { step: 0, playing: false, speed: 1, active: 0, rival: null, last: 0, acc: 0 };

  // --- scenes -------------------------------------------------------------
  const scenes = runs.map((run, k) => {
    const div = document.createElement('div');
    div.className = 'scene' + (k === 0 ? ' active' : '');
    const canvas = document.createElement('canvas');
    const label = document.createElement('div');
    label.className = 'label';
    const m = run.meta;
    label.textContent = (run.label ? run.label + ': ' : '') + `${m.env} seed ${m.seed}, ${m.policy}` +
      (m.model ? ` (${m.model})` : ' (prior)') + ` → ${m.outcome} after ${m.total_time.toFixed(2)} s`;
    label.title = label.textContent;
    div.append(canvas, label);
    $('scenes').append(div);
    const j = run.geo.junction;
    const sc = { run, k, div, canvas, view: { cx: j[0], cy: j[1], scale: 0 } };
    attachPanZoom(sc);
    return sc;
  });

  function fit(sc) {
    const r = sc.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    sc.canvas.width = Math.max(1, Math.round(r.width * dpr));
    sc.canvas.height = Math.max(1, Math.round(r.height * dpr));
    if (!sc.view.scale) {
      // 100 m across the smaller side: the junction and the approaches.
      sc.view.scale = Math.min(r.width, r.height) / 100;
    }
  }
  function toScreen(sc, x, y) {  // world (m, y north) -> CSS px in the canvas
    const r = sc.canvas.getBoundingClientRect();
    return [r.width / 2 + (x - sc.view.cx) * sc.view.scale, r.height / 2 - (y - sc.view.cy) * sc.view.scale];
  }
  function toWorld(sc, px, py) {
    const r = sc.canvas.getBoundingClientRect();
    return [sc.view.cx + (px - r.width / 2) / sc.view.scale, sc.view.cy - (py - r.height / 2) / sc.view.scale];
  }
  function corners(x, y, yaw, l, w) {
    const c = Math.cos(yaw), s = Math.sin(yaw), hl = l / 2, hw = w / 2;
    return [[x + c * hl - s * hw, y + s * hl + c * hw], [x - c * hl - s * hw, y - s * hl + c * hw],
            [x - c * hl + s * hw, y - s * hl - c * hw], [x + c * hl + s * hw, y + s * hl - c * hw]];
  }
  function insideBox(px, py, x, y, yaw, l, w, margin) {
    const dx = px - x, dy = py - y, c = Math.cos(yaw), s = Math.sin(yaw);
    const u = dx * c + dy * s, v = -dx * s + dy * c;
    return Math.abs(u) <= l / 2 + margin && Math.abs(v) <= w / 2 + margin;
  }
  function poly(ctx, sc, pts, fill, stroke, lw) {
    ctx.beginPath();
    pts.forEach((p, i) => { const q = toScreen(sc, p[0], p[1]); if (i) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]); });
    ctx.closePath();
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = lw || 1; ctx.stroke(); }
  }
  // The region an occluder hides from the eye: the box plus the quad from its
  // two angularly extreme corners away from the eye (the box is convex).
  function shadow(ex, ey, cs) {
    const base = Math.atan2(cs[0][1] + cs[2][1] - 2 * ey, cs[0][0] + cs[2][0] - 2 * ex);
    let lo = null, hi = null, alo = 1e9, ahi = -1e9;
    for (const c of cs) {
      let a = Math.atan2(c[1] - ey, c[0] - ex) - base;
      while (a > Math.PI) a -= 2 * Math.PI;
      while (a < -Math.PI) a += 2 * Math.PI;
      if (a < alo) { alo = a; lo = c; }
      if (a > ahi) { ahi = a; hi = c; }
    }
    const far = 400;
    const ext = c => { const dx = c[0] - ex, dy = c[1] - ey, d = Math.hypot(dx, dy) || 1;
                       return [c[0] + dx / d * far, c[1] + dy / d * far]; };
    return [lo, hi, ext(hi), ext(lo)];
  }
  function stepOf(run) { return Math.min(state.step, run.n - 1); }

  function drawScene(sc) {
    const { run, canvas } = sc;
    const ctx = canvas.getContext('2d');
    const dpr = canvas.width / canvas.getBoundingClientRect().width || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const g = run.geo, i = stepOf(run), s = sc.view.scale;
    // Roads: lane corridors.
    ctx.lineCap = 'butt';
    for (const lane of g.lanes) {
      ctx.beginPath();
      for (let p = 0; p < lane.c.length; p += 2) {
        const q = toScreen(sc, lane.c[p], lane.c[p + 1]);
        if (p) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]);
      }
      ctx.strokeStyle = '#d9d9d9'; ctx.lineWidth = lane.w * s; ctx.stroke();
      ctx.strokeStyle = '#ffffff'; ctx.lineWidth = 1; ctx.setLineDash([6, 6]); ctx.stroke(); ctx.setLineDash([]);
    }
    const j = g.junction;
    poly(ctx, sc, corners(j[0], j[1], j[2], j[3], j[4]), 'rgba(0,0,0,0.04)', '#777', 1);
    // Ego route.
    ctx.beginPath();
    for (let p = 0; p < g.route.length; p += 2) {
      const q = toScreen(sc, g.route[p], g.route[p + 1]);
      if (p) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]);
    }
    ctx.strokeStyle = 'rgba(0,114,178,0.35)'; ctx.lineWidth = 2; ctx.setLineDash([2, 4]); ctx.stroke(); ctx.setLineDash([]);
    // Stop line.
    const a = toScreen(sc, g.stop[0], g.stop[1]), b = toScreen(sc, g.stop[2], g.stop[3]);
    ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
    ctx.strokeStyle = C.black; ctx.lineWidth = Math.max(2, 0.4 * s); ctx.stroke();
    // Hidden region, then occluders.
    const ex = run.eye[2 * i], ey = run.eye[2 * i + 1];
    for (const o of g.occ) poly(ctx, sc, shadow(ex, ey, corners(o[1], o[2], o[3], o[4], o[5])), 'rgba(60,60,60,0.18)');
    for (const o of g.occ)
      poly(ctx, sc, corners(o[1], o[2], o[3], o[4], o[5]), o[0] === 'building' ? '#8c8c8c' : '#b3b3b3', '#555', 1);
    // Sight rays to the samples: green reaches, vermillion is hidden.
    const sight = run.sight[i] || '';
    const e = toScreen(sc, ex, ey);
    ctx.lineWidth = 0.7;
    for (let k = 0; k < g.samples.length / 2; ++k) {
      const q = toScreen(sc, g.samples[2 * k], g.samples[2 * k + 1]);
      const seen = sight[k] === '1';
      ctx.strokeStyle = seen ? 'rgba(0,158,115,0.35)' : 'rgba(213,94,0,0.25)';
      ctx.beginPath(); ctx.moveTo(e[0], e[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
      ctx.fillStyle = seen ? C.green : C.vermillion;
      ctx.fillRect(q[0] - 1.5, q[1] - 1.5, 3, 3);
    }
    // Rivals: sky blue when perceived, hollow grey when not; the selected one
    // reddish purple, the deciding DC's rival ringed in black.
    const rs = run.rivals[i], deciding = run.dec[i];
    for (let p = 0; p < rs.length; p += 6) {
      const id = rs[p], info = run.rinfo[id];
      const cs = corners(rs[p + 1], rs[p + 2], rs[p + 3], info[0], info[1]);
      const sel = state.rival === id && state.active === sc.k;
      poly(ctx, sc, cs, rs[p + 5] ? (sel ? C.purple : C.sky) : (sel ? 'rgba(204,121,167,0.4)' : 'rgba(255,255,255,0.8)'),
           rs[p + 5] ? C.blue : C.grey, rs[p + 5] ? 1.2 : 1);
      if (id === deciding) poly(ctx, sc, corners(rs[p + 1], rs[p + 2], rs[p + 3], info[0] + 1.2, info[1] + 1.2), null, C.black, 2.5);
      const q = toScreen(sc, rs[p + 1], rs[p + 2]);
      ctx.fillStyle = C.black; ctx.font = '11px monospace';
      ctx.fillText(String(id), q[0] + 6, q[1] - 6);
    }
    // The ego: blue, with its heading.
    const ox = run.ego[4 * i], oy = run.ego[4 * i + 1], oyaw = run.ego[4 * i + 2];
    poly(ctx, sc, corners(ox, oy, oyaw, g.ego[0], g.ego[1]), C.blue, C.black, 1.5);
    const nose = toScreen(sc, ox + Math.cos(oyaw) * g.ego[0] / 2, oy + Math.sin(oyaw) * g.ego[0] / 2);
    ctx.fillStyle = C.yellow; ctx.beginPath(); ctx.arc(nose[0], nose[1], 3, 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = C.black; ctx.beginPath(); ctx.arc(e[0], e[1], 2.5, 0, 2 * Math.PI); ctx.fill();
    // Action badge.
    const act = ACTION[run.applied[i]];
    ctx.fillStyle = act[1]; ctx.fillRect(6, 24, 64, 18);
    ctx.fillStyle = '#fff'; ctx.font = 'bold 12px sans-serif'; ctx.fillText(act[0].toUpperCase(), 12, 38);
    ctx.fillStyle = C.black; ctx.font = '11px sans-serif';
    ctx.fillText(`visibility ${run.vis[i].toFixed(2)}  ego ${run.posnames[run.pos[i]]}, ${run.ego[4 * i + 3].toFixed(2)} m/s` +
                 (i === run.n - 1 ? `  [${run.meta.outcome}]` : ''), 76, 37);
  }

  function attachPanZoom(sc) {
    const c = sc.canvas;
    let drag = null;
    c.addEventListener('wheel', ev => {
      ev.preventDefault();
      const r = c.getBoundingClientRect();
      const [wx, wy] = toWorld(sc, ev.clientX - r.left, ev.clientY - r.top);
      const f = Math.exp(-ev.deltaY * 0.0015);
      sc.view.scale = Math.min(200, Math.max(0.5, sc.view.scale * f));
      const [nx, ny] = toWorld(sc, ev.clientX - r.left, ev.clientY - r.top);
      sc.view.cx += wx - nx; sc.view.cy += wy - ny;
      draw();
    }, { passive: false });
    c.addEventListener('mousedown', ev => { drag = { x: ev.clientX, y: ev.clientY, moved: false }; });
    window.addEventListener('mousemove', ev => {
      if (!drag) return;
      const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
      if (!drag.moved) return;
      sc.view.cx -= dx / sc.view.scale; sc.view.cy += dy / sc.view.scale;
      drag.x = ev.clientX; drag.y = ev.clientY;
      c.style.cursor = 'grabbing';
      draw();
    });
    window.addEventListener('mouseup', ev => {
      if (!drag) return;
      const moved = drag.moved;
      drag = null;
      c.style.cursor = '';
      if (moved || ev.target !== c) return;
      const r = c.getBoundingClientRect();
      const [wx, wy] = toWorld(sc, ev.clientX - r.left, ev.clientY - r.top);
      setActive(sc.k);
      select(pickRival(sc, wx, wy));
    });
    c.addEventListener('dblclick', () => {
      const j = sc.run.geo.junction;
      sc.view.cx = j[0]; sc.view.cy = j[1]; sc.view.scale = 0; fit(sc); draw();
    });
  }
  // The rival under a point (1 m of slack; the nearest centre wins), or null.
  function pickRival(sc, wx, wy) {
    const run = sc.run, rs = run.rivals[stepOf(run)];
    let best = null, bd = 1e9;
    for (let p = 0; p < rs.length; p += 6) {
      const info = run.rinfo[rs[p]];
      if (!insideBox(wx, wy, rs[p + 1], rs[p + 2], rs[p + 3], info[0], info[1], 1.0)) continue;
      const d = Math.hypot(wx - rs[p + 1], wy - rs[p + 2]);
      if (d < bd) { bd = d; best = rs[p]; }
    }
    return best;
  }

  // --- timeline -------------------------------------------------------------
  const strips = runs.map((run, k) => {
    if (runs.length > 1) {
      const l = document.createElement('div');
      l.className = 'striplabel';
      l.textContent = run.label || `run ${k + 1}`;
      $('strips').append(l);
    }
    const c = document.createElement('canvas');
    c.className = 'strip';
    c.title = 'applied action per step; lighter: the stop-sign rule decides; black bar: the hold at the line; R release, L line crossed, ' +
              '◆ the end (collision / goal / deadlock / timeout)' + (runs.length > 1 ? '; dashed: first differing action' : '');
    c.addEventListener('click', ev => {
      const r = c.getBoundingClientRect();
      seek(Math.floor((ev.clientX - r.left) / r.width * nmax));
    });
    $('strips').append(c);
    return { run, c };
  });
  function drawStrip({ run, c }) {
    const r = c.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
    if (c.width !== Math.round(r.width * dpr)) { c.width = Math.round(r.width * dpr); c.height = Math.round(r.height * dpr); }
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, r.width, r.height);
    const w = r.width / nmax, h = r.height;
    for (let i = 0; i < run.n; ++i) {
      ctx.fillStyle = ACTION[run.applied[i]][1];
      ctx.fillRect(i * w, 6, Math.ceil(w), h - 12);
      if (run.dec[i] === -2) { ctx.fillStyle = 'rgba(255,255,255,0.45)'; ctx.fillRect(i * w, 6, Math.ceil(w), (h - 12) / 2); }
    }
    ctx.font = 'bold 10px sans-serif'; ctx.fillStyle = C.black;
    const mark = (i, txt, col) => {
      if (i < 0) return;
      ctx.fillStyle = col; ctx.fillRect(i * w, 0, 2, h);
      ctx.fillStyle = C.black; ctx.fillText(txt, i * w + 3, 9);
    };
    if (run.marks.hold) {  // the stand-still at the stop line: a black bar under the strip
      const [a, z] = run.marks.hold;
      ctx.fillStyle = C.black; ctx.fillRect(a * w, h - 5, (z - a + 1) * w, 4);
    }
    mark(run.marks.release, 'R', C.black);
    mark(run.marks.line, 'L', C.black);
    const endcol = run.marks.end === 'collision' ? C.vermillion : run.marks.end === 'goal' ? C.green : C.grey;
    ctx.fillStyle = endcol;
    const ex = Math.min((run.n - 0.5) * w, r.width - 8);
    ctx.beginPath(); ctx.moveTo(ex, h / 2 - 7); ctx.lineTo(ex + 7, h / 2); ctx.lineTo(ex, h / 2 + 7); ctx.lineTo(ex - 7, h / 2); ctx.fill();
    ctx.strokeStyle = C.black; ctx.lineWidth = 1; ctx.stroke();
    if (DATA.first_diff !== undefined && DATA.first_diff >= 0) {
      ctx.strokeStyle = C.purple; ctx.lineWidth = 2; ctx.setLineDash([3, 2]);
      ctx.beginPath(); ctx.moveTo(DATA.first_diff * w + 1, 0); ctx.lineTo(DATA.first_diff * w + 1, h); ctx.stroke(); ctx.setLineDash([]);
      ctx.fillStyle = C.purple; ctx.fillText('≠', DATA.first_diff * w - 9, 9);
    }
    ctx.strokeStyle = C.black; ctx.lineWidth = 2;
    ctx.strokeRect(state.step * w, 1, Math.max(2, w), h - 2);
  }
  $('legend').innerHTML = Object.values(ACTION).map(([n, col]) => `<span><i style="background:${col}"></i>${n}</span>`).join('') +
    `<span><i style="background:${C.sky}"></i>rival seen</span><span><i style="border:1px solid ${C.grey}"></i>unseen</span>` +
    `<span><i style="border:2px solid #000"></i>deciding DC</span><span><i style="background:rgba(60,60,60,.3)"></i>hidden from the ego</span>`;

  // --- the planner's mind ------------------------------------------------------
  function setActive(k) {
    if (k === state.active) return;
    state.active = k;
    scenes.forEach(sc => sc.div.classList.toggle('active', sc.k === k));
    const radio = document.querySelector(`#runpick input[value="${k}"]`);
    if (radio) radio.checked = true;
    buildDcList();
    panel();
  }
  if (runs.length > 1) {
    $('runpick').innerHTML = 'side panel for: ' + runs.map((r, k) =>
      `<label><input type="radio" name="run" value="${k}"${k ? '' : ' checked'}> ${r.label || 'run ' + (k + 1)}</label>`).join('');
    $('runpick').addEventListener('change', ev => { setActive(Number(ev.target.value)); state.rival = null; select(null); });
    const d = DATA.first_diff;
    $('runpick').insertAdjacentHTML('beforeend', d >= 0
      ? ` · first differing action: step ${d}, t = ${(d * dt).toFixed(2)} s <button id="gotodiff">go there</button>`
      : ' · the two runs apply the same action at every step');
    if (d >= 0) $('gotodiff').addEventListener('click', () => seek(d));
  }
  function activeRun() { return runs[state.active]; }
  function buildDcList() {
    const run = activeRun();
    const ids = Object.keys(run.dcs).map(Number).sort((a, b) => a - b);
    $('dclist').innerHTML = ids.length ? ids.map(id => `<button class="dc" data-rival="${id}">DC ${id}</button>`).join('')
                                       : '<i>no DC in this episode</i>';
  }
  $('dclist').addEventListener('click', ev => {
    const b = ev.target.closest('button.dc');
    if (b) select(Number(b.dataset.rival));
  });
  function select(id) {
    state.rival = id;
    draw();
  }
  function dcIndex(dc, i) {  // position of step i in dc.steps, or -1 (steps are sorted)
    let lo = 0, hi = dc.steps.length - 1;
    while (lo <= hi) { const m = (lo + hi) >> 1; if (dc.steps[m] === i) return m; if (dc.steps[m] < i) lo = m + 1; else hi = m - 1; }
    return -1;
  }
  let panelKey = null;
  const plotCache = new Map();  // (run, DC, factor) -> the stacked marginals, drawn once
  const esc = s => String(s).replace(/[&<>]/g, c => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]);
  function panel() {
    const run = activeRun(), i = stepOf(run);
    $('explain-t').textContent = `${run.t[i].toFixed(2)}` + (runs.length > 1 ? ` (${run.label || 'run ' + (state.active + 1)})` : '');
    $('explain').textContent = run.explain[i];
    for (const b of document.querySelectorAll('#dclist button.dc')) {
      const id = Number(b.dataset.rival), dc = run.dcs[id];
      b.classList.toggle('absent', dcIndex(dc, i) < 0);
      b.classList.toggle('deciding', run.dec[i] === id);
      b.classList.toggle('selected', state.rival === id);
    }
    const id = state.rival;
    if (id === null || id === undefined) {
      panelKey = null;
      $('dcview').innerHTML = '';
      $('explain-rival-id').textContent = '(no rival selected)';
      $('explain-rival').textContent = '';
      return;
    }
    const dc = run.dcs[id];
    const key = `${state.active}:${id}`;
    if (panelKey !== key) {  // the long table only when the selection changes: playing stays cheap
      panelKey = key;
      $('explain-rival-id').textContent = String(id);
      $('explain-rival').textContent = dc ? run.explain_rival[id] : `rival ${id} never had a DC in this episode`;
    }
    let html = `<h2>Rival ${id}` + (run.rinfo[id] ? `, behavior ${esc(run.rinfo[id][2])}` : '') +
               (run.dec[i] === id ? ' — its DC decides this step' : '') + '</h2>';
    // Truth now.
    const rs = run.rivals[i];
    let truth = null;
    for (let p = 0; p < rs.length; p += 6) if (rs[p] === id) truth = rs.slice(p, p + 6);
    const k = dc ? dcIndex(dc, i) : -1;
    html += '<table class="kv"><tr><th></th><th>observed by the DC</th><th>truth now</th></tr>';
    const obs = k >= 0 ? dc.obs[k] : null;
    html += `<tr><td>seen</td><td>${k < 0 ? 'no DC at this step' : dc.perc[k] === '1' ? 'yes' : 'no (prediction only)'}</td>` +
            `<td>${truth ? (truth[5] ? 'perceived' : 'not perceived') : 'not on the road'}</td></tr>`;
    run.obsfactors.forEach((f, q) => {
      let tv = '';
      if (truth && f === 'rival_aggressiveness') tv = `${truth[4].toFixed(2)} m/s, ${esc(run.rinfo[id][2])} driver`;
      if (truth && f === 'rival_pos') tv = `x ${truth[1].toFixed(1)}, y ${truth[2].toFixed(1)} m`;
      html += `<tr><td>${esc(f)}</td><td>${obs ? esc(obs[q]) : '–'}</td><td>${tv}</td></tr>`;
    });
    html += '</table>';
    if (k >= 0) {
      html += '<table class="kv"><tr><th>action</th><th>b·α</th></tr>';
      ['s', 'e', 'g'].forEach((a, q) => {
        html += `<tr class="${dc.want[k] === a ? 'want' : ''}"><td><i style="display:inline-block;width:9px;height:9px;background:${ACTION[a][1]}"></i> ${ACTION[a][0]}</td>` +
                `<td>${dc.vals[3 * k + q].toFixed(2)}</td></tr>`;
      });
      html += `</table><div>wants <b>${ACTION[dc.want[k]][0]}</b>; the ego applied <b>${ACTION[run.applied[i]][0]}</b>` +
              (run.dec[i] === id ? ' because of this DC' : run.dec[i] === -2 ? ' (stop-sign rule)' : run.dec[i] >= 0 ? ` (decided by DC ${run.dec[i]})` : '') + '</div>';
    }
    if (dc) {
      html += '<h2>Belief marginals over the episode</h2>';
      for (const f of Object.keys(dc.marg)) {
        const names = run.factors[f];
        const cur = k >= 0 ? dc.marg[f][k] : null;
        html += `<div class="plotlabel">${esc(f)}` + names.map((v, q) =>
          `<i style="background:${VALUE_COLOURS[q % VALUE_COLOURS.length]}"></i>${esc(v)}${cur ? ' ' + (cur[q] / 1000).toFixed(2) : ''}`).join('') +
          `</div><canvas class="plot" data-factor="${esc(f)}" width="530" height="38"></canvas>`;
      }
    }
    $('dcview').innerHTML = html;
    if (dc) for (const c of $('dcview').querySelectorAll('canvas.plot')) drawMarginal(c, run, id, dc, c.dataset.factor, i);
  }
  // Stacked marginals of one factor along the episode; blank where the DC
  // did not exist (drawn once per DC and factor); a black cursor at the current step.
  function drawMarginal(c, run, id, dc, f, i) {
    const W = c.width, H = c.height, w = W / nmax;
    const key = `${runs.indexOf(run)}:${id}:${f}`;
    let img = plotCache.get(key);
    if (!img) {
      img = document.createElement('canvas');
      img.width = W; img.height = H;
      const g = img.getContext('2d');
      g.fillStyle = '#f0f0f0'; g.fillRect(0, 0, W, H);
      dc.steps.forEach((st, k) => {
        const ps = dc.marg[f][k];
        let y = H;
        ps.forEach((pm, q) => {
          const p = pm / 1000;
          g.fillStyle = VALUE_COLOURS[q % VALUE_COLOURS.length];
          g.fillRect(st * w, y - p * H, Math.ceil(w), p * H + 0.5);
          y -= p * H;
        });
      });
      plotCache.set(key, img);
    }
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    ctx.fillStyle = C.black; ctx.fillRect(i * w, 0, Math.max(1.5, w), H);
  }

  // --- time ---------------------------------------------------------------------
  const scrub = $('scrub');
  scrub.max = String(nmax - 1);
  scrub.addEventListener('input', () => seek(Number(scrub.value)));
  function seek(i) {
    state.step = Math.max(0, Math.min(nmax - 1, i | 0));
    state.acc = 0;
    draw();
  }
  function setPlaying(on) {
    state.playing = on;
    if (on && state.step >= nmax - 1) state.step = 0;
    $('play').textContent = on ? '❚❚ pause' : '▶︎ play';
    state.last = performance.now();
    if (on) requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!state.playing) return;
    state.acc += (now - state.last) / 1000 * state.speed;
    state.last = now;
    const adv = Math.floor(state.acc / dt);
    if (adv > 0) {
      state.acc -= adv * dt;
      state.step = Math.min(nmax - 1, state.step + adv);
      draw();
      if (state.step >= nmax - 1) { setPlaying(false); return; }
    }
    requestAnimationFrame(tick);
  }
  function setSpeed(v) { state.speed = v; $('speed').value = String(v); }
  $('play').addEventListener('click', () => setPlaying(!state.playing));
  $('back').addEventListener('click', () => seek(state.step - 1));
  $('fwd').addEventListener('click', () => seek(state.step + 1));
  $('speed').addEventListener('change', () => setSpeed(Number($('speed').value)));
  document.addEventListener('keydown', ev => {
    if (ev.target && ev.target.tagName === 'SELECT') return;
    const big = ev.shiftKey ? Math.round(1 / dt) : 1;
    switch (ev.key) {
      case ' ': setPlaying(!state.playing); break;
      case 'ArrowLeft': seek(state.step - big); break;
      case 'ArrowRight': seek(state.step + big); break;
      case 'Home': seek(0); break;
      case 'End': seek(nmax - 1); break;
      case '+': case '=': setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(state.speed) + 1)]); break;
      case '-': case '_': setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(state.speed) - 1)]); break;
      case 'Escape': select(null); break;
      default: return;
    }
    ev.preventDefault();
  });

  function draw() {
    scrub.value = String(state.step);
    const run = activeRun(), i = stepOf(run);
    $('clock').textContent = `t = ${(state.step * dt).toFixed(2)} s · step ${state.step} / ${nmax - 1}` +
                             ` · ${ACTION[run.applied[i]][0]}`;
    scenes.forEach(drawScene);
    strips.forEach(drawStrip);
    panel();
  }
  function layout() { scenes.forEach(fit); draw(); }
  window.addEventListener('resize', layout);

  const m0 = runs[0].meta;
  document.title = `efsim view: ${m0.env} seed ${m0.seed}` + (runs.length > 1 ? ` (${runs.map(r => r.label).join(' vs ')})` : '');
  $('title').textContent = document.title;
  buildDcList();
  layout();

  // For tests and the console: the state, seeking, and where a rival is on screen.
  window.efsimView = {
    state, runs, seek, select,
    seekTime: t => seek(Math.round(t / dt)),
    rivalClientPoint(id, k = 0) {
      const sc = scenes[k], run = sc.run, rs = run.rivals[stepOf(run)];
      for (let p = 0; p < rs.length; p += 6) {
        if (rs[p] !== id) continue;
        const q = toScreen(sc, rs[p + 1], rs[p + 2]), r = sc.canvas.getBoundingClientRect();
        return [r.left + q[0], r.top + q[1]];
      }
      return null;
    },
    loadMs: performance.now(),
    initMs: performance.now() - t0,
  };
  document.body.dataset.ready = '1';
})();
