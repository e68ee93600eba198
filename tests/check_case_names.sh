#!/bin/sh
# CTest's doctest discovery splits a test case name at ';': each half then
# runs 0 test cases and "passes". Fails when any TEST_CASE name has one.
found=$(grep -rn 'TEST_CASE("[^"]*;' "$1" --include='*.cpp')
[ -z "$found" ] && exit 0
echo "test case names with ';' (CTest would split them and run nothing):" >&2
echo "$found" >&2
exit 1
