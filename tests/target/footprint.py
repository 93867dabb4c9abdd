#!/usr/bin/env python3
"""Flash and RAM of a linked image by origin, from its GNU ld map file.

Sums every input section the link kept (garbage-collected ones are not in
the memory map) by the archive or object it came from: the core
(libkingpin_firmware.a), the board, the C library and the rest. Flash is
code, read-only data and initialised data's load image; RAM is .data and
.bss (the stack region is reported on its own).

Usage: footprint.py IMAGE.map
Prints one line per origin: "origin flash_bytes ram_bytes".
"""
import re
import sys

SECTION = re.compile(r'^ (\.[\w.$]+|COMMON)\s*(?:(0x[0-9a-f]+)\s+(0x[0-9a-f]+)\s+(\S.*))?$')
PLACED = re.compile(r'^\s+(0x[0-9a-f]+)\s+(0x[0-9a-f]+)\s+(\S.*)$')


def origin(path):
    if 'libkingpin_firmware.a' in path:
        return 'core'
    if 'kingpin_board_mps2_an385' in path:
        return 'board'
    if re.search(r'lib(c|c_nano|g|rdimon|rdimon_nano|gcc|stdc\+\+|supc\+\+|m)\.a|crt', path):
        return 'libraries'
    return 'program'


def main():
    totals = {}
    pending = None
    in_map = False
    for line in open(sys.argv[1]):
        if line.startswith('Linker script and memory map'):
            in_map = True
            continue
        if not in_map:
            continue
        m = SECTION.match(line.rstrip('\n'))
        if m:
            name, addr, size, path = m.groups()
            if addr is None:
                pending = name
                continue
        elif pending:
            p = PLACED.match(line.rstrip('\n'))
            pending_name, pending = pending, None
            if not p:
                continue
            name, (addr, size, path) = pending_name, p.groups()
        else:
            continue
        size = int(size, 16)
        if size == 0 or int(addr, 16) == 0 and not name.startswith('.text'):
            continue  # debugging and discarded sections sit at address 0
        o = origin(path)
        flash, ram = totals.get(o, (0, 0))
        if name.startswith(('.text', '.rodata', '.ARM', '.init_array', '.vectors')):
            flash += size
        elif name.startswith('.data'):
            flash += size
            ram += size
        elif name.startswith(('.bss', 'COMMON')):
            ram += size
        totals[o] = (flash, ram)
    for o in ('core', 'board', 'libraries', 'program'):
        flash, ram = totals.get(o, (0, 0))
        print(o, flash, ram)


if __name__ == '__main__':
    main()
