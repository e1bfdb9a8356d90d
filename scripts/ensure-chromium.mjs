#!/usr/bin/env node
// Makes sure Debian's Chromium is installed for the browser tests. As root (as CI runs) it
// installs the `chromium` package with apt-get when it is missing; otherwise it says how.
// It never downloads a browser from anywhere but Debian's package archive.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';

const path = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
if (existsSync(path)) process.exit(0);

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (!isRoot) {
  console.error(
    `Chromium is not at ${path}. Install Debian's package: sudo apt-get install -y chromium`,
  );
  process.exit(1);
}
console.log("Installing Debian's chromium package for the browser tests…");
execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
  stdio: 'inherit',
});
if (!existsSync(path)) {
  console.error(`apt-get finished but ${path} is still missing.`);
  process.exit(1);
}
