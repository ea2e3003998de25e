// Shared by every rapteam page: the token from the URL, the WebSocket (interfaces/web-api.md),
// refusals shown on the page, and small SVG helpers. No library, nothing fetched from outside.
'use strict';
const rapteam = (() => {
  const token = new URLSearchParams(location.search).get('token') || '';
  const SVG = 'http://www.w3.org/2000/svg';

  function status(text, ok) {
    const el = document.getElementById('status');
    if (el) {
      el.textContent = text;
      el.className = ok ? 'ok' : 'bad';
    }
  }

  // A refusal from the server (a bad vote, an unknown task, a brigade that cannot do it): shown
  // on the page until the next one.
  function refuse(text) {
    const el = document.getElementById('refusal');
    if (el) {
      el.textContent = text;
      el.hidden = false;
    }
  }

  function clearRefusal() {
    const el = document.getElementById('refusal');
    if (el) {
      el.hidden = true;
      el.textContent = '';
    }
  }

  // Opens the page's WebSocket; every JSON message goes to onMessage. Reconnects after a drop.
  function connect(onMessage, onOpen) {
    const scheme = location.protocol === 'https:' ? 'wss://' : 'ws://';
    let ws = null;
    const api = {
      send(message) {
        if (ws && ws.readyState === WebSocket.OPEN) {
          ws.send(JSON.stringify(message));
          return true;
        }
        refuse('not connected to rapteam');
        return false;
      },
    };
    function open() {
      ws = new WebSocket(scheme + location.host + '/ws?token=' + encodeURIComponent(token));
      ws.onopen = () => {
        status('connected', true);
        if (onOpen) onOpen(api);
      };
      ws.onmessage = (event) => {
        let message;
        try {
          message = JSON.parse(event.data);
        } catch (e) {
          return;
        }
        if (message.type === 'refused') refuse(message.message);
        if (message.type === 'ok') clearRefusal();
        onMessage(message, api);
      };
      ws.onclose = () => {
        status('disconnected: reconnecting', false);
        setTimeout(open, 1000);
      };
    }
    open();
    return api;
  }

  function el(tag, attrs, parent) {
    const node = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (parent) parent.appendChild(node);
    return node;
  }

  function html(tag, attrs, text, parent) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
    if (text !== undefined && text !== null) node.textContent = text;
    if (parent) parent.appendChild(node);
    return node;
  }

  function clear(node) {
    while (node.firstChild) node.removeChild(node.firstChild);
  }

  return {token, connect, refuse, clearRefusal, svg: el, html, clear};
})();
