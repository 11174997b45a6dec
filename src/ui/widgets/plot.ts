/**
 * A small line plot for the later slides (angular speed over time, error over steps), drawn by
 * uPlot: a well-kept, ~50 KB charting library that draws on a canvas and stays fast while data
 * changes every frame. It is loaded on the pages that plot something, not before.
 *
 * The canvas is described for screen readers by a text summary (series, ranges) that follows the
 * data, since a chart alone says nothing to them.
 */
import type { Bilingual } from '../shell/strings';

export interface PlotSeries {
  readonly label: Bilingual;
  /** CSS colour of the line. */
  readonly color: string;
}

export interface PlotOptions {
  readonly title: Bilingual;
  readonly x: Bilingual;
  readonly y: Bilingual;
  readonly series: readonly PlotSeries[];
  readonly height?: number;
  /** Vertical lines at these x values (e.g. the key times of a spline). */
  readonly marks?: readonly number[];
  /**
   * A logarithmic y axis (for errors spanning many orders of magnitude), labelled 10⁻⁶, 10⁻⁵, …;
   * y values must be positive.
   */
  readonly yLog?: boolean;
}

export interface Plot {
  readonly element: HTMLElement;
  /** x values, then one array of y values per series (same length as x). */
  setData(x: readonly number[], ys: readonly (readonly number[])[]): void;
  dispose(): void;
}

/** Creates the plot once uPlot and the drawing code have loaded (one separate chunk). */
export async function createPlot(options: PlotOptions): Promise<Plot> {
  const { createChart } = await import('./plot-chart');
  return createChart(options);
}

/** What a plot draws: x values, then one array of y values per series. */
export interface PlotData {
  readonly x: readonly number[];
  readonly ys: readonly (readonly number[])[];
}

/** A plot that follows a demo (see `plotFor`). */
export interface DemoPlot {
  /** Draws `data()`; first makes the plot again if `options()` changed (a unit in a label, marks). */
  show(): void;
}

/**
 * A plot in `host`, owned by the demo: made at the first `show` (uPlot loads then), made again when
 * its options change, the newest one asked for winning; the one it replaces is freed, and the last
 * one when the demo is.
 */
export function plotFor(
  demo: { own(thing: () => void): unknown },
  host: HTMLElement,
  options: () => PlotOptions,
  data: () => PlotData,
): DemoPlot {
  let plot: Plot | null = null;
  let shown = '';
  let builds = 0;
  let gone = false;
  demo.own(() => {
    gone = true;
    plot?.dispose();
  });
  const draw = () => {
    const { x, ys } = data();
    plot?.setData(x, ys);
  };
  return {
    show() {
      const next = options();
      const signature = JSON.stringify(next);
      if (signature === shown) return draw();
      shown = signature;
      const build = ++builds;
      void createPlot(next).then((made) => {
        if (gone || build !== builds) return made.dispose();
        plot?.dispose();
        plot = made;
        host.replaceChildren(made.element);
        draw();
      });
    },
  };
}
