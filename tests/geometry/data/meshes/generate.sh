#!/bin/sh
# Regenerates the test meshes (ASCII STL, millimetres) from their OpenSCAD sources.
# OpenSCAD (Debian package openscad) is needed only here, not to build or run the tests.
set -e
cd "$(dirname "$0")"
for source in *.scad; do
  openscad --export-format asciistl -o "${source%.scad}.stl" "$source"
done
