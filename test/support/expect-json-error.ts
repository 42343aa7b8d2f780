import { expect } from 'vitest';
import type { HermiteJSONRangeError, HermiteJSONSyntaxError, HermiteJSONTypeError } from '../../src/io/json-read.ts';

/** The error classes of the strict JSON reader. */
export type JSONErrorClass = typeof HermiteJSONTypeError | typeof HermiteJSONRangeError | typeof HermiteJSONSyntaxError;

/** Runs `f` and checks the error's class, its `path` and (when given) its message; returns the error. */
export function expectJSONError(f: () => unknown, type: JSONErrorClass, path: string, message?: RegExp): Error {
  let error: unknown;
  try {
    f();
  } catch (e) {
    error = e;
  }
  expect(error, 'expected a throw').toBeInstanceOf(type);
  expect((error as { path: string }).path).toBe(path);
  if (message) expect((error as Error).message).toMatch(message);
  return error as Error;
}
