import { expect } from 'vitest';
import { InvalidInputError } from '../../src/engine/index';

/**
 * Asserts that `fn` throws an InvalidInputError whose `field` is exactly `field` and whose
 * message names it (the contract of every refusal in the engine), and returns the error.
 */
export function expectInvalidInput(fn: () => unknown, field: string): InvalidInputError {
  let error: unknown;
  let returned: unknown;
  try {
    returned = fn();
  } catch (e) {
    error = e;
  }
  if (error === undefined) {
    expect.fail(`expected InvalidInputError on field '${field}', but the call returned ${String(returned)}`);
  }
  expect(error, `expected InvalidInputError on field '${field}', got ${String(error)}`).toBeInstanceOf(InvalidInputError);
  const invalid = error as InvalidInputError;
  expect(invalid.field).toBe(field);
  expect(invalid.message).toContain(field);
  return invalid;
}
