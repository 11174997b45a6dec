/**
 * The plot itself, drawn by uPlot; loaded with uPlot when a page first makes a plot (see plot.ts),
 * so a page carries neither before its demo runs.
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { h } from '../shell/dom';
import { formatNumber, formatScientific, superscript } from '../format/format';
import { getLanguage, onPreferencesChange } from '../shell/preferences';
import { t } from '../shell/strings';
import type { Plot, PlotOptions } from './plot';

export function createChart(options: PlotOptions): Plot {
  const figure = h('figure', { className: 'plot' });
  const caption = h('figcaption', {});
  const summary = h('p', { className: 'visually-hidden' });
  const host = h('div', { className: 'plot-canvas', role: 'img' });
  figure.append(host, caption, summary);
  let data: uPlot.AlignedData = [[], ...options.series.map(() => [])];
  const marks = options.marks ?? [];

  const build = () =>
    new uPlot(
      {
        width: Math.max(240, host.clientWidth || 320),
        height: options.height ?? 180,
        legend: { show: true },
        cursor: { drag: { x: false, y: false } },
        scales: { x: { time: false }, ...(options.yLog ? { y: { distr: 3, log: 10 } } : {}) },
        // Ticks in the reader's notation (pt-BR writes 10.000 and 0,5, not 10,000 and 0.5).
        axes: [
          { label: t(options.x), values: linearTicks },
          { label: t(options.y), values: options.yLog ? powersOfTen : linearTicks },
        ],
        series: [
          { label: t(options.x) },
          ...options.series.map((s) => ({ label: t(s.label), stroke: s.color, width: 2 })),
        ],
        hooks: {
          draw: [
            (u: uPlot) => {
              const context = u.ctx;
              context.save();
              context.strokeStyle = 'rgba(120, 120, 120, 0.6)';
              context.setLineDash([4, 4]);
              for (const mark of marks) {
                const x = u.valToPos(mark, 'x', true);
                context.beginPath();
                context.moveTo(x, u.bbox.top);
                context.lineTo(x, u.bbox.top + u.bbox.height);
                context.stroke();
              }
              context.restore();
            },
          ],
        },
      },
      data,
      host,
    );
  let chart = build();

  const number = (v: number) => (options.yLog ? formatScientific(v) : formatNumber(v, 2));
  const describe = () => {
    caption.textContent = t(options.title);
    host.setAttribute('aria-label', t(options.title));
    const x = data[0] as number[];
    const parts = options.series.map((s, i) => {
      const ys = (data[i + 1] ?? []) as number[];
      const finite = ys.filter(Number.isFinite);
      if (finite.length === 0) return `${t(s.label)}: —`;
      return t(
        { pt: '{name}: de {min} a {max}', en: '{name}: from {min} to {max}' },
        {
          name: t(s.label),
          min: number(Math.min(...finite)),
          max: number(Math.max(...finite)),
        },
      );
    });
    summary.textContent =
      x.length > 0
        ? `${t(options.x)} ${formatNumber(x[0] as number, 2)}–${formatNumber(x[x.length - 1] as number, 2)}. ${parts.join('; ')}.`
        : '';
  };
  describe();

  const resize = new ResizeObserver(() =>
    chart.setSize({ width: Math.max(240, host.clientWidth), height: options.height ?? 180 }),
  );
  resize.observe(host);
  // uPlot's labels are built in; a new language rebuilds the chart with the same data.
  const unsubscribe = onPreferencesChange(() => {
    chart.destroy();
    chart = build();
    describe();
  });

  return {
    element: figure,
    setData(x, ys) {
      data = [Array.from(x), ...ys.map((y) => Array.from(y))];
      chart.setData(data);
      describe();
    },
    dispose() {
      unsubscribe();
      resize.disconnect();
      chart.destroy();
      figure.remove();
    },
  };
}

/** Tick labels of a linear axis with as many decimals as the tick spacing needs, grouped. */
function linearTicks(
  _u: uPlot,
  splits: number[],
  _axis: number,
  _space: number,
  increment: number,
): string[] {
  let decimals = 0;
  while (
    decimals < 6 &&
    Math.abs(increment * 10 ** decimals - Math.round(increment * 10 ** decimals)) > 1e-6
  )
    decimals++;
  const language = getLanguage();
  return splits.map((v) => (v == null ? '' : formatNumber(v, decimals, language, true)));
}

/** A log axis's labels: "10⁻⁵" at powers of ten (every other one when they crowd), else none. */
function powersOfTen(_u: uPlot, splits: number[]): string[] {
  const decades = splits.filter((v) => v != null && isPowerOfTen(v)).length;
  const every = decades > 6 ? 2 : 1;
  return splits.map((v) => {
    if (v == null || !isPowerOfTen(v)) return '';
    const exponent = Math.round(Math.log10(v));
    return exponent % every === 0 ? `10${superscript(exponent)}` : '';
  });
}

function isPowerOfTen(value: number): boolean {
  return Math.abs(value / 10 ** Math.round(Math.log10(value)) - 1) < 1e-9;
}
