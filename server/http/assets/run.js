// The run page (/runs/ID): live charts from the run's Server-Sent Events
// (/api/runs/ID/stream), the summary tables from /api/runs/ID/summary and
// the events. window.seaprop holds what the page received, for the browser
// tests (tests/integration/browser_*) and bench/web_monitor_latency_bench.
'use strict';
(function () {
  const root = document.getElementById('run');
  const runId = root.dataset.runId;
  const CHARTS = { thrust: ['thrust'], torque: ['torque'], 'KT/KQ': ['KT', 'KQ'], speed: ['speed'],
    heave: ['heave'], pitch: ['pitch'] };
  const COLOURS = ['#2f7fd1', '#d1572f', '#2fa35a', '#8a4fd1'];
  const MAX_POINTS = 20000;  // per dataset: the oldest go beyond it
  const page = window.seaprop = {
    runId, nextStep: 0, updates: 0, points: {}, duplicateSteps: 0, gaps: 0, reconnects: 0, errors: 0,
    final: null, summary: null, drawn: [], channels: [], units: {},
  };
  const charts = {};   // chart key -> Chart
  const series = {};   // channel -> dataset data array
  let dirty = false;
  let undrawn = [];    // [first_step, next_step, received ms] of the updates since the last draw
  let source = null;

  // 6 significant digits; exponents for the very small and very large. With
  // a channel's scale (max(|min|, |max|) over the analysis window), a value
  // below 1e-9 of it is round-off and shows as 0, as in the CLI
  // (cli/value_format.h: a constant channel's std of ~1e-14 is not data).
  const kNoiseFraction = 1e-9;
  const fmt = (v, scale) => {
    if (typeof v !== 'number' || !isFinite(v)) return '–';
    if (scale > 0 && Math.abs(v) < kNoiseFraction * scale) return '0';
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-4 || a >= 1e7)) return v.toExponential(5).replace(/\.?0+e/, 'e');
    return String(Number(v.toPrecision(6)));
  };
  const el = (tag, attrs, text) => {
    const e = Object.assign(document.createElement(tag), attrs || {});
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const num = (v) => (typeof v === 'string' ? Number(v) : v);

  function setState(run) {
    if (!page.final || run === page.final) page.run = run;
    const cell = document.getElementById('run-state');
    cell.replaceChildren(el('span', { className: 'state ' + run.state }, run.state));
    const duration = page.duration_s || 0;
    const t = num(run.last_time_s) || 0;
    document.getElementById('run-progress').textContent = 't = ' + fmt(t) + (duration > 0 ? ' / ' + fmt(duration) +
      ' s (' + Math.floor(100 * Math.min(1, run.state === 'SUCCEEDED' ? 1 : t / duration)) + ' %)' : ' s') +
      ', ' + num(run.stored_steps) + ' steps, attempt ' + run.attempt + ' of ' + run.max_attempts +
      (run.error ? ', ' + run.error : '');
    document.getElementById('cancel').hidden = !(run.state === 'QUEUED' || run.state === 'RUNNING');
  }

  function makeCharts() {
    if (typeof Chart === 'undefined') {
      document.querySelector('.charts').replaceWith(el('p', { className: 'error' },
        'Chart.js is not installed (/static/chart.js): apt-get install libjs-chart.js'));
      return;
    }
    for (const canvas of document.querySelectorAll('canvas[data-chart]')) {
      const key = canvas.dataset.chart;
      const channels = CHARTS[key].filter((c) => page.channels.includes(c));
      if (channels.length === 0 || charts[key]) continue;
      const datasets = channels.map((c, i) => {
        series[c] = [];
        return { label: c + (page.units[c] ? ' [' + page.units[c] + ']' : ''), data: series[c],
          borderColor: COLOURS[i], backgroundColor: COLOURS[i], borderWidth: 1.2, pointRadius: 0 };
      });
      charts[key] = new Chart(canvas, {
        type: 'line', data: { datasets },
        options: {
          animation: false, parsing: false, normalized: true, maintainAspectRatio: false, spanGaps: true,
          // The whole simulated time on the x axis: the curve's end is the progress.
          scales: { x: { type: 'linear', min: 0, max: page.duration_s > 0 ? page.duration_s : undefined,
            title: { display: true, text: 't [s]' } },
            y: { ticks: { callback: (v) => fmt(Number(Number(v).toPrecision(3))) } } },
          plugins: { legend: { display: true, labels: { boxWidth: 12 } } },
        },
      });
    }
  }

  function draw() {
    dirty = false;
    if (page.run && !page.final) {
      setState(Object.assign({}, page.run, { last_time_s: page.lastTime, stored_steps: page.nextStep }));
    }
    for (const key in charts) charts[key].update('none');
    const now = Date.now();
    // [first_step, next_step, received ms, drawn ms] (Date.now(): the wall clock)
    for (const [first, next, received] of undrawn) page.drawn.push([first, next, received, now]);
    if (page.drawn.length > 20000) page.drawn.splice(0, page.drawn.length - 20000);
    undrawn = [];
  }

  function onSamples(e) {
    const d = JSON.parse(e.data);
    if (d.first_step < page.nextStep) page.duplicateSteps += Math.min(d.next_step, page.nextStep) - d.first_step;
    if (d.first_step > page.nextStep) page.gaps += 1;
    page.nextStep = Math.max(page.nextStep, d.next_step);
    page.updates += 1;
    if (d.t.length > 0) page.lastTime = d.t[d.t.length - 1];
    page.channels.forEach((c, i) => {
      const data = series[c];
      if (!data) return;
      for (let k = 0; k < d.t.length; k++) data.push({ x: d.t[k], y: d.v[i][k] });
      if (data.length > MAX_POINTS) data.splice(0, data.length - MAX_POINTS);
      page.points[c] = data.length;
    });
    undrawn.push([d.first_step, d.next_step, Date.now()]);
    if (!dirty) {
      dirty = true;
      requestAnimationFrame(draw);
    }
  }

  const seenEvents = new Set();
  function addEvent(ev) {
    const key = ev.kind + '|' + ev.at + '|' + ev.attempt + '|' + ev.message;
    if (seenEvents.has(key)) return;
    seenEvents.add(key);
    const row = el('tr');
    row.append(el('td', {}, (ev.at || '').replace('T', ' ').replace(/\.\d+Z$|Z$/, '')), el('td', {}, ev.kind),
      el('td', {}, String(ev.attempt)), el('td', {}, ev.message || ''));
    document.querySelector('#events tbody').append(row);
  }

  function connect() {
    const from = page.nextStep > 0 ? '?from=' + page.nextStep : '';
    source = new EventSource('/api/runs/' + runId + '/stream' + from);
    const status = document.getElementById('stream-state');
    source.addEventListener('open', () => { status.textContent = 'live'; });
    source.addEventListener('header', (e) => {
      const h = JSON.parse(e.data);
      page.duration_s = h.duration_s;
      page.units = h.units;
      if (h.channels.length > 0) page.channels = h.channels;
      makeCharts();
      setState(h.run);
    });
    source.addEventListener('samples', onSamples);
    source.addEventListener('run_event', (e) => {
      addEvent(JSON.parse(e.data));
      fetch('/api/runs/' + runId).then((r) => r.json()).then(setState).catch(() => {});
    });
    source.addEventListener('final', (e) => {
      source.close();
      page.final = JSON.parse(e.data);
      status.textContent = 'finished';
      setState(page.final);
      loadSummary();
      loadEvents();
    });
    source.addEventListener('error', () => {
      page.errors += 1;
      if (page.final) return;
      status.textContent = 'reconnecting…';
      // EventSource retries by itself (with Last-Event-ID) after a dropped
      // stream; after an HTTP error it gives up, and the page starts again
      // from its next step.
      if (source.readyState === EventSource.CLOSED) {
        page.reconnects += 1;
        setTimeout(connect, 1000);
      } else {
        page.reconnects += 1;
      }
    });
  }

  function table(id, head, rows) {
    const t = el('table', { className: 'grid', id });
    const tr = el('tr');
    for (const h of head) tr.append(el('th', {}, h));
    const thead = el('thead');
    thead.append(tr);
    t.append(thead);
    const body = el('tbody');
    for (const r of rows) {
      const row = el('tr');
      for (const c of r) {
        if (c && typeof c === 'object') {
          const td = el('td', { className: 'num' }, fmt(c.value, c.scale));
          td.dataset.metric = c.metric;
          if (typeof c.value === 'number') td.dataset.value = String(c.value);
          row.append(td);
        } else {
          row.append(el('td', {}, c === undefined ? '' : String(c)));
        }
      }
      body.append(row);
    }
    t.append(body);
    return t;
  }
  const cell = (obj, path, metric, scale) => {
    let v = obj;
    for (const k of path) v = v === undefined || v === null ? undefined : v[k];
    return { value: v, metric, scale };
  };
  const channelScale = (c) => (isFinite(c.min) && isFinite(c.max) ? Math.max(Math.abs(c.min), Math.abs(c.max)) : 0);

  function block(title, content) {
    const div = el('div', { className: 'summary-block' });
    div.append(el('h3', {}, title), content);
    return div;
  }

  function renderSummary(s) {
    const out = [];
    const channels = s.channels || {};
    const harmonic = Object.values(channels).some((c) => c.first_harmonic);
    out.push(block('Channel statistics (analysis window)', table('channel-stats',
      ['channel', 'unit', 'mean', 'std', 'min', 'max', 'p2p'].concat(harmonic ? ['1st harmonic'] : []),
      Object.keys(channels).map((name) => {
        const p = 'channels.' + name + '.';
        const c = channels[name];
        const sc = channelScale(c);
        return [name, c.unit, cell(c, ['mean'], p + 'mean', sc), cell(c, ['std'], p + 'std', sc),
          cell(c, ['min'], p + 'min', sc), cell(c, ['max'], p + 'max', sc), cell(c, ['p2p'], p + 'p2p', sc)]
          .concat(harmonic ? [cell(c, ['first_harmonic', 'amplitude'], p + 'first_harmonic.amplitude', sc)] : []);
      }))));
    const waves = s.propulsive_factors || {};
    const calm = s.propulsive_factors_calm;
    const keys = ['towed_resistance_N', 'thrust_N', 'torque_Nm', 'n_rps', 'KT', 'KQ', 'J_thrust_identity', 't', 'w',
      'eta0', 'etaH', 'etaR', 'etaD'];
    if (waves.error) {
      out.push(block('Propulsive factors', el('p', { className: 'muted' }, waves.error)));
    } else {
      out.push(block('Propulsive factors (thrust identity)', table('propulsive-factors',
        calm ? ['', 'calm', 'waves'] : ['', 'run'],
        keys.filter((k) => k in waves).map((k) => (calm
          ? [k, cell(calm, [k], 'propulsive_factors_calm.' + k), cell(waves, [k], 'propulsive_factors.' + k)]
          : [k, cell(waves, [k], 'propulsive_factors.' + k)])))));
    }
    const m = s.motions || {};
    if (m.table7) {
      out.push(block('Motions (' + (m.mode || '') + ')', table('motions', ['', 'mean', 'std', 'p2p'],
        ['pitch_deg', 'heave_m'].filter((k) => m.table7[k]).map((k) => [k,
          cell(m.table7, [k, 'mean'], 'motions.table7.' + k + '.mean'),
          cell(m.table7, [k, 'std'], 'motions.table7.' + k + '.std'),
          cell(m.table7, [k, 'p2p'], 'motions.table7.' + k + '.p2p')]))));
    }
    if (m.rao) {
      const p = 'motions.rao.';
      out.push(block('RAOs at ωe = ' + fmt(m.rao.omega_e_radps) + ' rad/s', table('raos',
        ['', 'from series: amplitude', 'phase °', 'frequency domain: amplitude', 'phase °'],
        ['heave_over_zeta', 'pitch_over_k_zeta'].filter((k) => m.rao[k]).map((k) => [k,
          cell(m.rao, [k, 'from_series', 'amplitude'], p + k + '.from_series.amplitude'),
          cell(m.rao, [k, 'from_series', 'phase_deg'], p + k + '.from_series.phase_deg'),
          cell(m.rao, [k, 'frequency_domain', 'amplitude'], p + k + '.frequency_domain.amplitude'),
          cell(m.rao, [k, 'frequency_domain', 'phase_deg'], p + k + '.frequency_domain.phase_deg')]))));
    }
    if (Array.isArray(s.events) && s.events.length > 0) {
      out.push(block('Engine events', table('engine-events', ['event', 't [s]', 'step', 'detail'],
        s.events.map((e) => [e.kind, fmt(e.time_s), e.step, e.detail || '']))));
    }
    document.getElementById('summary').replaceWith(el('div', { id: 'summary' }));
    document.getElementById('summary').append(...out);
  }

  async function loadSummary() {
    try {
      const res = await fetch('/api/runs/' + runId + '/summary');
      const body = await res.json();
      if (!res.ok || !body.summary_json) return;
      page.summary = JSON.parse(body.summary_json);
      renderSummary(page.summary);
    } catch (e) { page.summaryError = String(e); }
  }

  async function loadEvents() {
    try {
      const res = await fetch('/api/runs/' + runId + '/events');
      if (res.ok) for (const ev of (await res.json()).events) addEvent(ev);
    } catch (e) { /* shown again with the next event */ }
  }

  document.getElementById('cancel').addEventListener('click', async () => {
    if (!confirm('Cancel run ' + runId + '?')) return;
    const res = await fetch('/api/runs/' + runId + '/cancel', { method: 'POST', headers: { 'X-Seaprop-Request': '1' } });
    if (!res.ok) alert((await res.json()).error);
  });

  loadEvents();
  connect();
})();
