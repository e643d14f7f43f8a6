// The study page's plot: a metric of the study table against the swept
// value (a linear axis when every value is a number, categories otherwise).
'use strict';
(function () {
  const data = JSON.parse(document.getElementById('study-data').textContent);
  const select = document.getElementById('plot-metric');
  const names = Object.keys(data.metrics);
  for (const name of names) select.add(new Option(name, name));
  const numeric = data.labels.length > 0 && data.labels.every((v) => v !== '' && isFinite(Number(v)));
  const points = (name) => data.labels
    .map((label, i) => ({ x: numeric ? Number(label) : label, y: data.metrics[name][i] }))
    .filter((p) => p.y !== null)
    .sort((a, b) => (numeric ? a.x - b.x : 0));
  if (typeof Chart === 'undefined' || names.length === 0) {
    document.getElementById('study-plot').replaceWith(
      Object.assign(document.createElement('p'), { className: 'muted', textContent:
        names.length === 0 ? 'no metric to plot yet (the runs have no summary)' : 'Chart.js is not installed' }));
    return;
  }
  const chart = new Chart(document.getElementById('study-plot'), {
    type: 'line',
    data: { datasets: [{ label: names[0], data: points(names[0]), borderColor: '#2f7fd1', backgroundColor: '#2f7fd1',
      pointRadius: 4, tension: 0 }] },
    options: {
      animation: false, maintainAspectRatio: false,
      scales: {
        x: numeric ? { type: 'linear', title: { display: true, text: data.field_path || 'model' } }
          : { type: 'category', labels: data.labels, title: { display: true, text: data.field_path || 'model' } },
        y: { title: { display: true, text: names[0] },
          ticks: { callback: (v) => String(Number(Number(v).toPrecision(6))) } },
      },
    },
  });
  select.addEventListener('change', () => {
    chart.data.datasets[0].label = select.value;
    chart.data.datasets[0].data = points(select.value);
    chart.options.scales.y.title.text = select.value;
    chart.update();
  });
  window.seaprop = { studyPlot: chart };
})();
