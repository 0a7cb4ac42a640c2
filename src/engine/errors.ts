/**
 * The one error the engine throws for bad input. `field` names what is wrong, in the
 * caller's terms (`points[3]`, `tension`, `pairs[2].t`), so a UI can point at it.
 */
export class InvalidInputError extends Error {
  readonly field: string;

  constructor(field: string, message: string) {
    super(`${field}: ${message}`);
    this.name = 'InvalidInputError';
    this.field = field;
  }
}
