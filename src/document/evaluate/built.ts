import { InvalidInputError } from '../../engine/index';

/** An engine object built from the document, or the engine's typed reason it cannot be. */
export type Built<T> = { ok: true; value: T } | { ok: false; error: InvalidInputError };

/** Runs `build`, turning the engine's refusal into a value; any other error is a bug and is thrown. */
export function attempt<T>(build: () => T): Built<T> {
  try {
    return { ok: true, value: build() };
  } catch (error) {
    if (error instanceof InvalidInputError) return { ok: false, error };
    throw error;
  }
}
