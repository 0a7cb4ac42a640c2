/**
 * What kind of refusal an InvalidInputError is, so a UI can word it from data instead of
 * matching message text. 'invalid' is any refusal without a more particular code.
 */
export type InvalidInputCode =
  | 'invalid'
  | 'not-finite'          // details: { value }
  | 'out-of-range'        // details: { min, max, value }
  | 'not-integer'         // details: { value }
  | 'too-few-points'      // details: { needed, got }
  | 'point-count'         // details: { rule: '3n+1', got }
  | 'coincident-points'   // details: { index, previous }
  | 'zero-length'
  | 'zero-speed';

export type InvalidInputDetails = Readonly<Record<string, number | string>>;

/**
 * The one error the engine throws for bad input. `field` names what is wrong, in the
 * caller's terms (`points[3]`, `tension`, `pairs[2].t`), so a UI can point at it; `code`
 * and `details` say what kind of refusal it is, so it can say so in its own words.
 */
export class InvalidInputError extends Error {
  readonly field: string;
  readonly code: InvalidInputCode;
  readonly details: InvalidInputDetails;

  constructor(field: string, message: string, code: InvalidInputCode = 'invalid', details: InvalidInputDetails = {}) {
    super(`${field}: ${message}`);
    this.name = 'InvalidInputError';
    this.field = field;
    this.code = code;
    this.details = details;
  }
}
