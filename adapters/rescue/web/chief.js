// The fire chief's console (interfaces/web-api.md, "The fire chief's console"): draws every
// "state" message, and sends assign / hold / drop for a task. The countdown to the moment his
// proxy takes a task back runs on the page between messages, from the team time and --pace.
'use strict';
(() => {
  const h = rapteam.html;
  let last = null;
  let received = 0;  // wall time (ms) the last state arrived
  let open = new Set();  // tasks whose brigade list is open
  document.getElementById('team-link').href = 'team.html?token=' + encodeURIComponent(rapteam.token);

  const api = rapteam.connect((m) => {
    if (m.type === 'state') {
      last = m;
      window.rapteamState = m;  // the last state received: for tests and the browser's console
      received = performance.now();
      draw(m);
    }
  }, (a) => a.send({type: 'hello'}));

  window.rapteamApi = api;  // for tests and the browser's console
  document.getElementById('finish').onclick = () => api.send({type: 'finish'});

  function fmt(x, digits) {
    return x === null || x === undefined ? '?' : Number(x).toFixed(digits);
  }

  // Seconds of team time before his proxy takes the task back, and what that is on the wall
  // clock at this pace (none: the run waits for him, so the team's clock stands still).
  function countdown(task) {
    const left = Math.max(0, task.deadline - last.time);
    if (last.pace === null) return fmt(left, 0) + ' s of team time (the run waits for you)';
    const wall = left / last.step_seconds * last.pace - (performance.now() - received) / 1000;
    return fmt(left, 0) + ' s of team time, about ' + fmt(Math.max(0, wall), 1) + ' s';
  }

  function draw(m) {
    document.getElementById('clock').textContent =
        'step ' + m.step + '/' + m.steps + ', t = ' + fmt(m.time, 0) + ' s';
    document.getElementById('map').innerHTML = m.map;  // SVG drawn by rapteam from the simulator
    const s = m.score;
    document.getElementById('score').textContent = 'destroyed ' + fmt(100 * s.destroyed, 1) +
        ' %, on fire ' + s.on_fire + ', civilians alive ' + s.civilians_alive + '/' + s.civilians +
        ', rescued ' + s.rescued;
    document.getElementById('over').hidden = !m.over;

    const tasks = document.getElementById('tasks');
    rapteam.clear(tasks);
    document.getElementById('no-tasks').hidden = m.tasks.length > 0;
    for (const t of m.tasks) {
      const box = h('div', {class: 'panel task', 'data-task': t.id}, null, tasks);
      const head = h('div', {}, null, box);
      h('b', {class: 'task-id'}, t.id, head);
      h('span', {}, ' priority ' + fmt(t.priority, 2) + (t.answered ? ' (held)' : ''), head);
      const cd = h('div', {class: 'countdown'}, null, box);
      cd.dataset.task = t.id;
      cd.textContent = 'taken back by your proxy in ' + countdown(t);
      const buttons = h('div', {}, null, box);
      const toggle = h('button', {class: 'open'}, open.has(t.id) ? 'close' : 'open', buttons);
      toggle.onclick = () => {
        if (open.has(t.id)) open.delete(t.id); else open.add(t.id);
        draw(last);
      };
      h('button', {class: 'hold'}, 'hold', buttons).onclick =
          () => api.send({type: 'hold', task: t.id});
      h('button', {class: 'drop'}, 'drop', buttons).onclick =
          () => api.send({type: 'drop', task: t.id});
      if (!open.has(t.id)) continue;
      const table = h('table', {class: 'options'}, null, box);
      const hr = h('tr', {}, null, h('thead', {}, null, table));
      for (const c of ['brigade', 'distance', 'water', 'current role', '']) h('th', {}, c, hr);
      const body = h('tbody', {}, null, table);
      for (const o of t.options) {
        const tr = h('tr', {'data-brigade': o.brigade}, null, body);
        h('td', {}, o.brigade + (o.available ? '' : ' (out of action)'), tr);
        h('td', {}, o.distance === null ? '?' : fmt(o.distance, 0) + ' m', tr);
        h('td', {}, o.water === null ? '-' : fmt(o.water, 0), tr);
        h('td', {}, o.roles.length ? o.roles.join(', ') : '-', tr);
        const b = h('button', {class: 'assign'}, 'assign', h('td', {}, null, tr));
        b.onclick = () => api.send({type: 'assign', task: t.id, brigade: o.brigade});
      }
    }

    const notices = document.getElementById('notices');
    rapteam.clear(notices);
    for (const n of m.notices.slice().reverse()) h('li', {}, n, notices);

    const dec = document.querySelector('#decisions tbody');
    rapteam.clear(dec);
    for (const d of m.decisions.slice().reverse()) {
      const tr = h('tr', {'data-task': d.task, 'data-holder': d.holder}, null, dec);
      h('td', {}, d.task, tr);
      h('td', {}, d.brigade, tr);
      h('td', {}, d.holder || '(not yet)', tr);
    }

    const units = document.querySelector('#units tbody');
    rapteam.clear(units);
    for (const u of m.units) {
      const tr = h('tr', {}, null, units);
      h('td', {}, u.id, tr);
      h('td', {}, u.kind, tr);
      h('td', {}, u.activity + (u.broken ? ' (broken)' : ''), tr);
      h('td', {}, u.kind === 'fire brigade' || u.water ? String(u.water) : '', tr);
      h('td', {}, (u.roles || []).join(', '), tr);
    }
  }

  setInterval(() => {
    if (!last) return;
    for (const el of document.querySelectorAll('.countdown')) {
      const t = last.tasks.find((x) => x.id === el.dataset.task);
      if (t) el.textContent = 'taken back by your proxy in ' + countdown(t);
    }
  }, 250);
})();
