#!/usr/bin/env python3
"""Checks of a JSON file for the cli tests: each EXPR is a Python expression over `m`, the parsed file.
Usage: json_check.py FILE EXPR...   e.g. json_check.py metrics.json 'm["odom_jumps"] == 1'
Exits 1 naming the file, and the expression and the file's text when one is false, or when the file
is missing, not valid JSON, or lacks a key an expression reads.
"""
import json
import sys


def main(path, exprs):
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        sys.exit(f"FAIL: {path}: cannot read: {e.strerror}")
    try:
        m = json.loads(text)
    except ValueError as e:
        sys.exit(f"FAIL: {path}: not valid JSON: {e}")
    for expr in exprs:
        try:
            ok = eval(expr, {}, {"m": m})
        except (KeyError, IndexError, TypeError) as e:
            sys.exit(f"FAIL: {path}: {expr}: {type(e).__name__} {e}\n{text}")
        if not ok:
            sys.exit(f"FAIL: {path}: not true: {expr}\n{text}")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
