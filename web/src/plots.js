// The plots under the scene (uPlot), one per entry of data.plots, sharing the frames' times;
// a line marks the timeline's time, a click on a plot moves the timeline there, hovering shows
// the values in the legend.

import {decodeFloat32} from './frames.js';

const kColours = ['#1565c0', '#d32f2f', '#2e7d32', '#f9a825', '#6a1b9a', '#00838f'];

function toSeries(values) {
  // uPlot draws null as a gap; the export writes NaN where a value is undefined.
  return Array.from(values, (v) => (Number.isFinite(v) ? v : null));
}

export function buildPlots(uPlot, data, frames, container, seek) {
  const x = Array.from(frames.times);
  const plots = [];
  const summary = [];
  for (const spec of data.plots) {
    const box = document.createElement('div');
    box.className = 'plot';
    container.appendChild(box);
    const series = [{label: 't (s)'}];
    const columns = [x];
    const finite = [];
    spec.series.forEach((s, i) => {
      const values = decodeFloat32(s.values);
      if (values.length !== x.length) {
        throw new Error(`data.js: plot "${spec.title}" series "${s.label}" has ${values.length} ` +
                        `values, expected ${x.length}`);
      }
      columns.push(toSeries(values));
      finite.push(values.reduce((n, v) => n + (Number.isFinite(v) ? 1 : 0), 0));
      series.push({
        label: s.label,
        stroke: kColours[i % kColours.length],
        width: 1.5,
        paths: s.stepped ? uPlot.paths.stepped({align: 1}) : undefined,
        value: (u, v) => (v === null || v === undefined ? '—' : v.toFixed(3)),
      });
    });
    const u = new uPlot({
      title: spec.unit ? `${spec.title} (${spec.unit})` : spec.title,
      width: Math.max(300, box.clientWidth),
      height: 170,
      series,
      scales: {x: {time: false}},
      axes: [{}, {size: 60}],
      cursor: {drag: {x: false, y: false}},
    }, columns, box);
    const marker = document.createElement('div');
    marker.className = 'cursor-line';
    u.over.appendChild(marker);
    u.over.addEventListener('click', () => {
      if (u.cursor.left >= 0) seek(u.posToVal(u.cursor.left, 'x'));
    });
    plots.push({u, marker, box});
    summary.push({title: spec.title, series: spec.series.map((s, i) => ({label: s.label,
                                                                         finite: finite[i]}))});
  }
  return {
    summary,
    setCursor(t) {
      for (const p of plots) p.marker.style.left = `${p.u.valToPos(t, 'x')}px`;
    },
    resize() {
      for (const p of plots) p.u.setSize({width: Math.max(300, p.box.clientWidth), height: 170});
    },
  };
}
