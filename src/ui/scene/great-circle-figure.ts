/**
 * The great circle of S³ through two keys p and q, drawn flat in their plane: p at the right, q at
 * its 4D angle Ω counter-clockwise, −q and −p across. The two arcs from p that reach q's
 * orientation are drawn, the arc to q counter-clockwise and the arc to −q clockwise (together half
 * the circle), each coloured by whether it turns less or more than 180° in 3D, the followed one
 * thicker, with the interpolated point on it. A true picture of the circle the S³ view shows bent.
 */
import { h, svg } from '../shell/dom';
import { t } from '../shell/strings';

export interface GreatCircleState {
  /** The 4D angle from p to q, in [0, π]. */
  readonly omega: number;
  /** Which arc is followed: to q (counter-clockwise) or to −q (clockwise). */
  readonly followed: 'q' | 'minus-q';
  /** How far along the followed arc the interpolated point is, in [0, 1]. */
  readonly t: number;
}

export class GreatCircleFigure {
  readonly element: HTMLElement;
  private readonly figure: SVGSVGElement;
  private readonly caption: HTMLElement;

  constructor() {
    this.figure = svg('svg', {
      viewBox: '-1.5 -1.4 3 2.8',
      class: 'great-circle-figure',
      role: 'img',
    });
    this.caption = h('figcaption', { className: 'readout-caption' });
    this.element = h('figure', { className: 'great-circle' }, this.figure, this.caption);
  }

  show({ omega, followed, t: progress }: GreatCircleState): void {
    const at = (a: number, r = 1) => [r * Math.cos(a), -r * Math.sin(a)] as const;
    /** The arc of radius 1 from angle `from` to `to` (either way round, less than a half turn). */
    const arc = (from: number, to: number) => {
      const [x0, y0] = at(from);
      const [x1, y1] = at(to);
      // SVG's sweep flag 0 draws counter-clockwise on screen (y down), which is increasing angle.
      return `M ${x0} ${y0} A 1 1 0 0 ${to > from ? 0 : 1} ${x1} ${y1}`;
    };
    const toQ = { from: 0, to: omega };
    const toMinusQ = { from: 0, to: omega - Math.PI };
    const shortIsToQ = omega <= Math.PI / 2;
    const path = (which: 'q' | 'minus-q') => {
      const range = which === 'q' ? toQ : toMinusQ;
      const short = (which === 'q') === shortIsToQ;
      return svg('path', {
        d: arc(range.from, range.to),
        class: `figure-arc ${short ? 's3-short-arc' : 's3-long-arc'}${followed === which ? ' followed' : ''}`,
      });
    };
    const point = (a: number, name: string, className: string) => {
      const [x, y] = at(a);
      const [lx, ly] = at(a, 1.25);
      return [
        svg('circle', { cx: x, cy: y, r: 0.065, class: className }),
        svg('text', { x: lx, y: ly + 0.07, class: 'figure-label', 'text-anchor': 'middle' }, name),
      ];
    };
    const end = followed === 'q' ? toQ.to : toMinusQ.to;
    const [mx, my] = at(progress * end);
    this.figure.replaceChildren(
      svg('circle', { cx: 0, cy: 0, r: 1, class: 'figure-circle' }),
      path('q'),
      path('minus-q'),
      ...point(Math.PI, '−p', 'figure-minus'),
      ...point(0, 'p', 'figure-p'),
      ...point(omega, 'q', 'figure-q'),
      ...point(omega + Math.PI, '−q', 'figure-minus'),
      svg('circle', { cx: mx, cy: my, r: 0.075, class: 's3-figure-walker' }),
    );
    this.figure.setAttribute(
      'aria-label',
      t({
        pt: 'O grande círculo de S³ pelo plano de p e q, plano: de p saem o arco até q e o arco até −q, juntos meia volta; o seguido é o mais grosso.',
        en: 'The great circle of S³ in the plane of p and q, flat: from p leave the arc to q and the arc to −q, together half the circle; the one followed is thicker.',
      }),
    );
    this.caption.textContent = t({
      pt: 'O mesmo círculo, plano: verde o arco que gira menos de 180°, vermelho o que gira mais; o ponto dourado é a interpolação.',
      en: 'The same circle, flat: green the arc that turns less than 180°, red the one that turns more; the golden dot is the interpolation.',
    });
  }
}
