#!/bin/sh
# Phase 1, test 1: the generator commands of this test.
GEN=../../build/generator
"$GEN" sphere 1 10 8 sphere.3d
