// The runs list (/runs): the table is rendered by the server; this refreshes
// it every few seconds while runs are active, with the same filters.
'use strict';
(function () {
  const active = () => document.querySelector('#runs .state.RUNNING, #runs .state.QUEUED') !== null;
  async function refresh() {
    if (document.hidden || !active()) return;
    try {
      const res = await fetch(location.href, { credentials: 'same-origin' });
      if (!res.ok) return;
      const doc = new DOMParser().parseFromString(await res.text(), 'text/html');
      const fresh = doc.querySelector('#runs tbody');
      if (fresh) document.querySelector('#runs tbody').replaceWith(fresh);
    } catch (e) { /* the server may be restarting; try again next time */ }
  }
  setInterval(refresh, 3000);
})();
