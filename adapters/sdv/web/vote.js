// The voting page (interfaces/web-api.md, "The voting page"): a click on the picture is a vote;
// every votel is a coloured square, redrawn as "votels" messages arrive; the consensus regions
// are outlined and the majority region marked from "consensus" and "closed".
'use strict';
(() => {
  const s = rapteam.svg;
  const board = document.getElementById('board');
  const scale = 2;  // screen pixels per voting unit (a 320 x 240 image is drawn 640 x 480)
  let info = null;
  let remaining = 0;
  let remainingAt = performance.now();
  let open = false;
  let nextId = 1;
  const votels = new Map();  // voter -> {x, y, rect}
  window.rapteamVotes = {sent: {}, seen: {}};  // id -> Date.now(), voter -> Date.now(): for tests

  function colour(voter) {
    let hsh = 0;
    for (const ch of voter) hsh = (hsh * 31 + ch.charCodeAt(0)) >>> 0;
    return 'hsl(' + (hsh % 360) + ', 70%, 45%)';
  }

  function placeVotel(v) {
    let entry = votels.get(v.voter);
    if (!entry) {
      const rect = s('rect', {class: 'votel', width: 8, height: 8, fill: colour(v.voter),
        stroke: '#000', 'stroke-width': 0.5}, document.getElementById('votels'));
      rect.dataset.voter = v.voter;
      entry = {rect};
      votels.set(v.voter, entry);
    }
    entry.rect.setAttribute('x', v.x * scale - 4);
    entry.rect.setAttribute('y', v.y * scale - 4);
    window.rapteamVotes.seen[v.voter] = Date.now();
  }

  function drawRegions(m) {
    const g = document.getElementById('regions');
    rapteam.clear(g);
    const cw = info.width / m.cols * scale;
    const ch = info.height / m.rows * scale;
    for (const r of m.regions) {
      let d = '';
      for (const [row, c0, c1] of r.runs) {
        d += 'M' + (c0 * cw) + ' ' + (row * ch) + 'h' + ((c1 - c0 + 1) * cw) + 'v' + ch + 'h' +
            (-(c1 - c0 + 1) * cw) + 'z';
      }
      const major = m.majority === r.label;
      const path = s('path', {d, class: major ? 'region majority' : 'region',
        fill: major ? 'rgba(255, 200, 0, 0.35)' : 'rgba(0, 120, 255, 0.18)',
        stroke: major ? '#d08000' : '#0060c0', 'stroke-width': major ? 2 : 1}, g);
      if (major) path.id = 'majority';
    }
    document.getElementById('summary').textContent = m.regions.length + ' consensus region' +
        (m.regions.length === 1 ? '' : 's') + (m.majority ? ', majority region ' + m.majority : '') +
        ', collaboration ' + Number(m.collaboration).toFixed(2);
  }

  function drawRanking(ranking) {
    const body = document.querySelector('#ranking tbody');
    rapteam.clear(body);
    ranking.forEach((r, i) => {
      const tr = rapteam.html('tr', {}, null, body);
      for (const c of [String(i + 1), r.voter, r.low_pass.toFixed(3), r.moving_average.toFixed(3),
        String(r.images)]) rapteam.html('td', {}, c, tr);
    });
  }

  function drawPlot(history, ranking) {
    const plot = document.getElementById('plot');
    rapteam.clear(plot);
    const w = 360, h = 180, pad = 24;
    s('rect', {x: pad, y: 4, width: w - pad - 4, height: h - pad - 4, fill: '#fff', stroke: '#999'}, plot);
    if (!history.length) return;
    let max = 1e-9;
    for (const p of history) for (const v of Object.values(p.scores)) max = Math.max(max, v);
    const n = Math.max(history.length, 2);
    const x = (i) => pad + (w - pad - 8) * (history.length === 1 ? 0.5 : i / (n - 1));
    const y = (v) => h - pad - (h - pad - 10) * v / max;
    for (const r of ranking.slice(0, 5)) {
      const pts = history.map((p, i) => x(i) + ',' + y(p.scores[r.voter] || 0)).join(' ');
      s('polyline', {points: pts, fill: 'none', stroke: colour(r.voter), 'stroke-width': 2, class: 'score-line'}, plot);
      history.forEach((p, i) => s('circle', {cx: x(i), cy: y(p.scores[r.voter] || 0), r: 2.5, fill: colour(r.voter)}, plot));
    }
    const t = s('text', {x: pad, y: h - 6, 'font-size': 11}, plot);
    t.textContent = 'periods 1-' + history.length + ', top voters; max score ' + max.toFixed(3);
  }

  const api = rapteam.connect((m, a) => {
    if (m.type === 'welcome') {
      info = m;
      document.getElementById('question').textContent = m.question;
      document.getElementById('voter').value = m.voter;
      board.setAttribute('width', m.width * scale);
      board.setAttribute('height', m.height * scale);
      const pic = document.getElementById('picture');
      pic.setAttribute('width', m.width * scale);
      pic.setAttribute('height', m.height * scale);
      rapteam.clear(document.getElementById('votels'));
      votels.clear();
      for (const v of m.votels) placeVotel(v);
      drawRanking(m.ranking);
      drawPlot(m.history, m.ranking);
    }
    if (m.type === 'joined') document.getElementById('voter').value = m.voter;
    if (m.type === 'welcome' || m.type === 'tick' || m.type === 'period') {
      document.getElementById('period').textContent = m.period + ' of ' + m.periods;
      remaining = m.remaining;
      remainingAt = performance.now();
      open = m.open;
    }
    if (m.type === 'period') {
      // A crowd RAP's proxy asks a new question each period (the role it was given).
      if (m.question) document.getElementById('question').textContent = m.question;
      rapteam.clear(document.getElementById('votels'));
      rapteam.clear(document.getElementById('regions'));
      votels.clear();
    }
    if (m.type === 'votels') for (const v of m.votels) placeVotel(v);
    if (m.type === 'consensus' && info) drawRegions(m);
    if (m.type === 'closed' && info) {
      drawRegions(m);
      drawRanking(m.ranking);
      drawPlot(m.history, m.ranking);
    }
  });

  window.rapteamApi = api;  // for tests and the browser's console
  document.getElementById('join').onclick =
      () => api.send({type: 'join', voter: document.getElementById('voter').value});

  board.addEventListener('click', (e) => {
    if (!info) return;
    const box = board.getBoundingClientRect();
    const x = (e.clientX - box.left) / scale;
    const y = (e.clientY - box.top) / scale;
    const id = nextId++;
    window.rapteamVotes.sent[id] = Date.now();
    api.send({type: 'vote', x, y, id});
  });

  setInterval(() => {
    const left = Math.max(0, remaining - (performance.now() - remainingAt) / 1000);
    document.getElementById('countdown').textContent =
        open ? left.toFixed(1) + ' s left to vote' : 'voting is closed';
  }, 100);
})();
