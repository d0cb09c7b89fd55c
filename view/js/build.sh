#!/usr/bin/env bash
# Bundles three.js (the npm registry's release, pinned in package.json and package-lock.json) into
# one classic script, ../src/three.bundle.js, which every 3-D page inlines: a clean clone builds
# pages without npm. Run once after changing the versions or entry.js; the bundle is checked in
# with three.js's licence (../src/three.LICENSE).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
version=$(node -p 'JSON.parse(require("fs").readFileSync("node_modules/three/package.json")).version')
./node_modules/.bin/esbuild entry.js --bundle --minify --format=iife --global-name=THREE \
  --legal-comments=none --target=es2020 \
  --banner:js="/* three.js $version, MIT licence (three.LICENSE), bundled by view/js/build.sh */" \
  --outfile=../src/three.bundle.js
cp node_modules/three/LICENSE ../src/three.LICENSE
