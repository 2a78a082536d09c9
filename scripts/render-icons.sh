#!/bin/sh
# Renders the hicolor PNGs of the app's icon from resources/icons/wmr-nmpc.svg, the one
# drawing. The PNGs are committed (resources/icons/hicolor/NxN/wmr-nmpc.png), so a build
# needs no SVG renderer; rerun this after changing the SVG. Needs rsvg-convert
# (Debian: librsvg2-bin).
set -eu
cd "$(dirname "$0")/../resources/icons"
command -v rsvg-convert >/dev/null 2>&1 || {
  echo "$0: rsvg-convert not found (apt-get install librsvg2-bin)" >&2; exit 69; }
for size in 16 22 24 32 48 64 128 256; do
  mkdir -p "hicolor/${size}x${size}"
  rsvg-convert -w "$size" -h "$size" wmr-nmpc.svg -o "hicolor/${size}x${size}/wmr-nmpc.png"
done
