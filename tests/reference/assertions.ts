import { expect } from 'vitest';
import { InvalidInputError } from '../../src/engine/index';

/** Runs `f`, expects an InvalidInputError whose `field` is `field`, and returns it. */
export function expectInvalidInput(f: () => unknown, field: string): InvalidInputError {
  let caught: unknown;
  try {
    f();
  } catch (error) {
    caught = error;
  }
  expect(caught, `expected InvalidInputError on '${field}'`).toBeInstanceOf(InvalidInputError);
  const error = caught as InvalidInputError;
  expect(error.field).toBe(field);
  expect(error.message).toContain(field);
  return error;
}
