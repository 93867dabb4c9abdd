#!/usr/bin/env python3
"""Flash and RAM of a linked image by origin, from its GNU ld map file.

Follows the memory map's output sections and sums the input sections the
link placed in each by the archive or object they came from: the core
(libkingpin_firmware.a), the board, the C and compiler libraries, and the
program. Flash is what .text, .init_array and .ARM.exidx hold plus the load
image of .data; RAM is .data and .bss (the stack region is its own output
section and not counted). Alignment padding (*fill*) counts as "padding".
Merged string sections (.rodata.str*) are listed at their size before
merging and overlap what follows: bytes are counted once, by address. The
per-origin sums must add up to the output sections' sizes, or the script
fails: a map it misreads cannot pass for a measurement.

Usage: footprint.py IMAGE.map
Prints one line per origin: "origin flash_bytes ram_bytes".
"""
import re
import sys

FLASH = {'.text', '.init_array', '.ARM.exidx'}
BOTH = {'.data'}
RAM = {'.bss'}
OUTPUT = re.compile(r'^(\.[\w.]+)\s+0x[0-9a-f]+\s+(0x[0-9a-f]+)')
OUTPUT_NAME_ONLY = re.compile(r'^(\.[\w.]+)\s*$')
INPUT = re.compile(r'^ (\S+)\s+(0x[0-9a-f]+)\s+(0x[0-9a-f]+)\s+(\S.*)$')
INPUT_NAME_ONLY = re.compile(r'^ (\S+)\s*$')
CONTINUED = re.compile(r'^\s+(0x[0-9a-f]+)\s+(0x[0-9a-f]+)\s+(\S.*)$')
FILL = re.compile(r'^ \*fill\*\s+(0x[0-9a-f]+)\s+(0x[0-9a-f]+)')


def origin(path):
    if 'libkingpin_firmware.a' in path:
        return 'core'
    if 'kingpin_board_mps2_an385' in path:
        return 'board'
    if re.search(r'lib(c|c_nano|g|g_nano|rdimon|rdimon_nano|gcc|stdc\+\+|stdc\+\+_nano|'
                 r'supc\+\+|supc\+\+_nano|m)\.a|crt', path):
        return 'libraries'
    return 'program'


def main():
    totals = {}
    expected = {}  # output section -> size
    placed = {}    # output section -> bytes attributed
    section = None
    covered = 0  # end address of the bytes counted so far in this section
    pending_input = False
    in_map = False
    lines = open(sys.argv[1]).read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith('Linker script and memory map'):
            in_map = True
            continue
        if not in_map:
            continue
        m = OUTPUT.match(line)
        if m:
            section = m.group(1)
            expected[section] = int(m.group(2), 16)
            covered = 0
            continue
        m = OUTPUT_NAME_ONLY.match(line)
        if m and i + 1 < len(lines) and re.match(r'^\s+0x', lines[i + 1]):
            section = m.group(1)
            expected[section] = int(lines[i + 1].split()[1], 16)
            covered = 0
            continue
        if section not in FLASH | BOTH | RAM:
            continue
        addr = size = path = None
        m = FILL.match(line)
        if m:
            addr, size = int(m.group(1), 16), int(m.group(2), 16)
        elif pending_input and CONTINUED.match(line):
            g = CONTINUED.match(line).groups()
            addr, size, path = int(g[0], 16), int(g[1], 16), g[2]
        else:
            m = INPUT.match(line)
            if m:
                addr, size, path = int(m.group(2), 16), int(m.group(3), 16), m.group(4)
        pending_input = bool(INPUT_NAME_ONLY.match(line)) and not line.startswith(' *')
        if size is None or size == 0:
            continue
        end = addr + size
        size = max(0, end - max(addr, covered))  # the bytes not counted yet
        covered = max(covered, end)
        o = origin(path) if path else 'padding'
        flash, ram = totals.get(o, (0, 0))
        if section in FLASH | BOTH:
            flash += size
        if section in BOTH | RAM:
            ram += size
        totals[o] = (flash, ram)
        placed[section] = placed.get(section, 0) + size
    for s in FLASH | BOTH | RAM:
        if placed.get(s, 0) != expected.get(s, 0):
            sys.exit(f'footprint.py: {s} is {expected.get(s, 0)} bytes but its input sections '
                     f'add up to {placed.get(s, 0)}: the map was misread')
    for o in ('core', 'board', 'libraries', 'program', 'padding'):
        flash, ram = totals.get(o, (0, 0))
        print(o, flash, ram)


if __name__ == '__main__':
    main()
