#!/usr/bin/env node
// The `hermite` command (package.json `bin`): batch work on curves without writing code. See `hermite --help`.
import { main } from './main.mjs';

process.exitCode = await main(process.argv.slice(2), {
  stdin: process.stdin,
  stdout: process.stdout,
  stderr: process.stderr,
});
