// The team view: a proxy's plans with their members and roles' holders, its allocation tasks,
// counters, last messages and blackboard, redrawn on every "team" message (read-only). Where a
// server shows several proxies (`rapteam proxy --web-port`), `?proxy=ID` picks one and a
// "proxies" message lists them as links.
'use strict';
(() => {
  const h = rapteam.html;
  const shown = new URLSearchParams(location.search).get('proxy');
  function fill(id, rows) {
    const body = document.querySelector('#' + id + ' tbody');
    rapteam.clear(body);
    for (const cells of rows) {
      const tr = h('tr', {}, null, body);
      for (const c of cells) h('td', {}, c, tr);
    }
  }
  rapteam.connect((m) => {
    if (m.type === 'proxies') {
      const nav = document.getElementById('proxies');
      rapteam.clear(nav);
      for (const id of m.proxies) {
        const link = h('a', {href: 'team.html?proxy=' + encodeURIComponent(id) + '&token=' +
            encodeURIComponent(rapteam.token)}, id, nav);
        link.dataset.proxy = id;
        if (id === m.shown) link.className = 'shown';
      }
      nav.hidden = m.proxies.length < 2;
    }
    if (m.type !== 'team') return;
    document.getElementById('proxy').textContent = m.proxy;
    document.getElementById('time').textContent = 't = ' + m.time.toFixed(0) + ' s';
    fill('plans', m.plans.map((p) => [p.id, p.state, p.members.join(', '),
      p.roles.map((r) => r.label + ': ' + r.status + (r.holder ? ' (' + r.holder + ')' : '')).join('; ')]));
    const planRows = document.querySelectorAll('#plans tbody tr');
    m.plans.forEach((p, i) => {
      planRows[i].dataset.plan = p.id;
      planRows[i].dataset.holders = p.roles.map((r) => r.holder).filter((x) => x).join(',');
    });
    fill('tasks', m.tasks.map((t) => [t.role, String(t.level), t.stage, t.asked.join(', ')]));
    fill('counters', Object.entries(m.counters).map(([k, v]) => [k, String(v)]));
    fill('beliefs', m.beliefs.map((b) => [b.class + ' ' + b.id,
      Object.entries(b.fields).map(([k, v]) => k + '=' + v).join(' ')]));
    document.getElementById('messages').textContent = m.messages.join('\n');
  }, (api) => api.send(shown ? {type: 'hello', page: 'team', proxy: shown}
                                : {type: 'hello', page: 'team'}));
})();
