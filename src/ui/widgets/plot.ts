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
