#!/usr/bin/env python3
"""Worst-case stack depth of a call chain, from GCC's -fcallgraph-info=su.

Reads every .ci file under the build directories given, joins the call
graphs, and prints the deepest path from ROOT (a substring of a demangled
function name) with each frame's static size. Indirect calls (virtual
functions) resolve to the implementations named with --indirect. Calls to
functions without a frame size (libgcc, libc) are listed, and cost the
allowance given with --external each.

Usage: stack_depth.py ROOT --indirect NAME... [--external BYTES] DIR...
Exit status: 0; 1 on recursion, an unresolved name or a dynamic frame.
"""
import argparse
import pathlib
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
SIZE = re.compile(r'\\n(\d+) bytes \((static|dynamic[^)]*)\)')


def load(dirs):
    names, sizes, calls = {}, {}, {}
    for d in dirs:
        for ci in pathlib.Path(d).rglob('*.ci'):
            if not ci.with_suffix('.obj').exists():
                continue  # left behind by a source that is gone
            for line in ci.read_text().splitlines():
                m = NODE.match(line)
                if m:
                    title, label = m.groups()
                    names.setdefault(title, label.split('\\n')[0])
                    s = SIZE.search(label)
                    if s:
                        if s.group(2) != 'static':
                            sys.exit(f'{names[title]}: a {s.group(2)} frame has no bound')
                        sizes[title] = int(s.group(1))
                    continue
                m = EDGE.match(line)
                if m:
                    calls.setdefault(m.group(1), set()).add(m.group(2))
    return names, sizes, calls


def find(names, sizes, pattern):
    hits = [t for t, n in names.items() if pattern in n and t in sizes]
    if not hits:
        sys.exit(f'no function with a known frame matches "{pattern}"')
    return hits


def main():
    p = argparse.ArgumentParser()
    p.add_argument('root')
    p.add_argument('dirs', nargs='+')
    p.add_argument('--indirect', action='append', default=[])
    p.add_argument('--external', type=int, default=0)
    a = p.parse_args()
    names, sizes, calls = load(a.dirs)
    indirect = [t for pat in a.indirect for t in find(names, sizes, pat)]
    externals = set()
    memo = {}

    def depth(t, stack):
        if t in stack:
            sys.exit('recursion: ' + ' -> '.join(names.get(s, s) for s in stack + [t]))
        if t in memo:
            return memo[t]
        if t == '__indirect_call':
            targets = indirect
        else:
            targets = sorted(calls.get(t, ()))
        if t != '__indirect_call' and t not in sizes:
            externals.add(names.get(t, t))
            memo[t] = (a.external, [t])
            return memo[t]
        best = (0, [])
        for c in targets:
            d, path = depth(c, stack + [t])
            if d > best[0]:
                best = (d, path)
        own = sizes.get(t, 0)
        memo[t] = (own + best[0], [t] + best[1])
        return memo[t]

    roots = find(names, sizes, a.root)
    total, path = max(depth(r, []) for r in roots)
    print(f'worst-case stack from {names[path[0]]}: {total} bytes')
    for t in path:
        size = sizes.get(t, a.external if t != '__indirect_call' else 0)
        print(f'  {size:5d}  {names.get(t, t)}')
    if externals:
        print(f'  (library functions, {a.external} bytes allowed each: ' +
              ', '.join(sorted(externals)) + ')')


if __name__ == '__main__':
    main()
