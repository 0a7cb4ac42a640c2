/** A grid step of 1, 2 or 5 times a power of ten that is at least `minPx` on screen. */
export function gridStep(pxPerUnit: number, minPx = 40): number {
  const raw = minPx / pxPerUnit;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5, 10]) if (m * power >= raw) return m * power;
  return 10 * power;
}

/** A number for display: up to `digits` decimals, no trailing zeros, no "-0". */
export function formatNumber(value: number, digits = 3): string {
  if (!Number.isFinite(value)) return String(value);
  const fixed = value.toFixed(digits);
  const text = fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
  return text === '-0' ? '0' : text;
}
