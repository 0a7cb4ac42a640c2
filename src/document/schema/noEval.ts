import { z } from 'zod';

/**
 * Projects are checked without compiling code. zod's fast path for objects builds its checks
 * with `new Function`; a page whose Content-Security-Policy has no 'unsafe-eval' (the widget's
 * host pages) refuses that, and even zod's own try of it, made as each object schema is
 * created, is reported to the page as a violation. So it is off before the first schema is
 * made: every schema module imports common.ts, which imports this first. Checking takes about
 * twice as long (1.7 ms instead of 0.8 for a 60 kB project), once when a project is opened.
 */
z.config({ jitless: true });
