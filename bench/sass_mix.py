#!/usr/bin/env python3
"""Where a kernel's issue slots go, from Nsight Compute's per-instruction counters.

Input: the CSV of `ncu --import REPORT --page source --csv --print-source sass` for a report taken with
`--section SourceCounters` (bench/run_gpu.sh, part 'sass'). Every SASS instruction has its executed warp
instructions and thread instructions; the instructions of one basic block run equally often, so runs of
consecutive instructions with the same warp count are taken as the blocks. Printed: the totals (warp and
thread instructions, lanes per warp instruction, fp32 flops with an FFMA as two, flops per thread
instruction, the fp32 share of the issue slots), the opcode classes, and the hottest blocks with how often
a warp ran them, their lanes and their flops: what bounds the fraction of the fp32 rate a sweep can reach.
Standard library only: `python3 bench/sass_mix.py FILE.csv [--blocks N]`.
"""
import argparse
import collections
import csv
import re
import sys

FP32 = {"FADD": 1, "FMUL": 1, "FFMA": 2}

# One SASS instruction: executed warp instructions, thread instructions, and thread instructions whose
# predicate was on (the ones that did their flops).
Instr = collections.namedtuple("Instr", "address source op warp thread pred")


def column(header, *names):
    for name in names:
        for k, h in enumerate(header):
            if h.strip().lower() == name.lower():
                return k
    return None


def number(text):
    text = text.strip().replace(",", "")
    try:
        return float(text)
    except ValueError:
        return 0.0


def opcode(source):
    """The opcode of a SASS line, without its predicate and modifiers (FFMA.FTZ -> FFMA)."""
    words = source.strip().split()
    if words and words[0].startswith("@"):
        words = words[1:]
    return words[0].split(".")[0] if words else ""


def opclass(op):
    if op in FP32:
        return "fp32 add/mul/fma"
    if op == "MUFU":
        return "MUFU (rcp, sqrt)"
    if op in ("FSETP", "FMNMX", "FSEL", "FSET", "I2FP", "F2I", "FRND", "F2F"):
        return "fp32 compare/select/convert"
    if op.startswith("LD") or op.startswith("ST") or op in ("ATOM", "ATOMS", "RED"):
        return "memory (global, shared, constant)"
    if op.startswith("U") or op in ("S2UR", "R2UR"):
        return "uniform datapath"
    if op in ("BRA", "BSSY", "BSYNC", "EXIT", "RET", "CALL", "WARPSYNC", "BREAK", "BMOV", "NOP", "YIELD"):
        return "control"
    if op in ("MOV", "SHFL", "PRMT", "SEL", "HFMA2", "CS2R", "S2R"):
        return "moves"
    return "integer, address, predicate"


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    for k, row in enumerate(rows):  # ncu may print lines before the table
        if column(row, "Source") is not None and column(row, "Instructions Executed") is not None:
            header, body = row, rows[k + 1:]
            break
    else:
        sys.exit(f"{path}: no 'Source' and 'Instructions Executed' columns (ncu --page source --csv)")
    ia, isrc = column(header, "Address"), column(header, "Source")
    iw = column(header, "Instructions Executed")
    it = column(header, "Thread Instructions Executed")
    ip = column(header, "Predicated-On Thread Instructions Executed")
    ip = it if ip is None else ip
    out = []
    for row in body:
        if len(row) <= max(isrc, iw):
            continue
        src = row[isrc].strip()
        if not re.match(r"@?!?[A-Z]", src):
            continue
        out.append(Instr(row[ia] if ia is not None else "", src, opcode(src), number(row[iw]),
                         number(row[it]) if it is not None else 0.0, number(row[ip]) if ip is not None else 0.0))
    return out


def flops(ins):
    return sum(FP32.get(x.op, 0) * x.pred for x in ins)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--blocks", type=int, default=12)
    a = ap.parse_args()
    ins = read(a.csv)
    warp = sum(x.warp for x in ins)
    thread = sum(x.thread for x in ins)
    if warp == 0:
        sys.exit(f"{a.csv}: no executed instructions")
    total_flops = flops(ins)
    fp_warp = sum(x.warp for x in ins if x.op in FP32)
    print(f"{len(ins)} SASS instructions; executed {warp:.4g} warp instructions, {thread:.4g} thread instructions "
          f"({thread / warp:.1f} lanes per warp instruction)")
    print(f"fp32 flops (FFMA = 2) {total_flops:.4g}: {total_flops / thread:.3f} per thread instruction, "
          f"{total_flops / (64 * warp):.1%} of what the same issue slots could do as full-warp FFMAs")
    print(f"fp32 add/mul/fma take {fp_warp / warp:.1%} of the issued warp instructions")
    classes = {}
    for x in ins:
        c = classes.setdefault(opclass(x.op), [0.0, 0.0])
        c[0] += x.warp
        c[1] += x.thread
    print("\nclass                                warp instr   share  lanes")
    for name, (w, t) in sorted(classes.items(), key=lambda kv: -kv[1][0]):
        print(f"{name:36s} {w:11.4g} {w / warp:6.1%} {t / w if w else 0:6.1f}")
    blocks, start = [], 0
    for k in range(1, len(ins) + 1):
        if k == len(ins) or ins[k].warp != ins[start].warp:
            blocks.append(ins[start:k])
            start = k
    print(f"\nhottest blocks (runs of instructions executed equally often), of {warp:.4g} warp instructions:")
    print("address   instr  runs(warp)  warp instr  share  lanes  flops/run  opcodes")
    for b in sorted(blocks, key=lambda b: -sum(x.warp for x in b))[: a.blocks]:
        w = sum(x.warp for x in b)
        t = sum(x.thread for x in b)
        runs = b[0].warp
        fl = flops(b) / runs if runs else 0.0
        ops = collections.Counter(x.op for x in b)
        mix = " ".join(f"{o}{'x' + str(n) if n > 1 else ''}" for o, n in sorted(ops.items(), key=lambda kv: -kv[1]))
        print(f"{b[0].address:>8s} {len(b):6d} {runs:11.4g} {w:11.4g} {w / warp:6.1%} {t / w if w else 0:6.1f} "
              f"{fl:10.1f}  {mix[:90]}")


if __name__ == "__main__":
    main()
