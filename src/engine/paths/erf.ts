/**
 * The error function, for the Gaussian kernel's exact area weights (convolution.ts), to
 * about 1e-16 absolute. Below |x| = 2.5 the series of all positive terms
 *   erf(x) = 2/sqrt(pi) e^(-x^2) sum_n 2^n x^(2n+1) / (1 3 5 ... (2n+1))   (Abramowitz and Stegun 7.1.6),
 * which has no cancellation; above, erf = 1 - erfc with erfc by its continued fraction
 *   erfc(x) = e^(-x^2)/sqrt(pi) / (x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + ...)))))   (A&S 7.1.14),
 * evaluated by the modified Lentz method; it converges fast for x >= 2.5.
 */

const TWO_OVER_SQRT_PI = 1.1283791670955126;
const ONE_OVER_SQRT_PI = 0.5641895835477563;
const SERIES_LIMIT = 2.5;

/** erf(x) = 2/sqrt(pi) integral_0^x e^(-t^2) dt; odd; NaN for NaN. */
export function erf(x: number): number {
  if (x !== x) return NaN;
  const ax = Math.abs(x);
  if (ax < SERIES_LIMIT) return seriesErf(x);
  const r = 1 - continuedErfc(ax);
  return x < 0 ? -r : r;
}

/** erfc(x) = 1 - erf(x), without the cancellation of 1 - erf for large x. */
export function erfc(x: number): number {
  if (x !== x) return NaN;
  if (x >= SERIES_LIMIT) return continuedErfc(x);
  if (x <= -SERIES_LIMIT) return 2 - continuedErfc(-x);
  return 1 - seriesErf(x);
}

function seriesErf(x: number): number {
  const x2 = x * x, twoX2 = 2 * x2;
  let term = x, sum = x;
  for (let n = 1; n < 200; n++) {
    term *= twoX2 / (2 * n + 1);
    sum += term;
    if (Math.abs(term) <= 1e-17 * Math.abs(sum)) break;
  }
  return TWO_OVER_SQRT_PI * Math.exp(-x2) * sum;
}

/** erfc(x) for x >= 2.5 by the continued fraction (underflows to 0 past x = 27). */
function continuedErfc(x: number): number {
  if (x > 27) return 0;
  const tiny = 1e-300;
  let f = x, c = x, d = 0;
  for (let k = 1; k < 500; k++) {
    const a = 0.5 * k;
    d = x + a * d;
    d = d === 0 ? 1 / tiny : 1 / d;
    c = x + a / c;
    if (c === 0) c = tiny;
    const delta = c * d;
    f *= delta;
    if (Math.abs(delta - 1) <= 1e-16) break;
  }
  return (ONE_OVER_SQRT_PI * Math.exp(-x * x)) / f;
}
