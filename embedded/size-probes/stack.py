#!/usr/bin/env python3
"""Worst-case stack use of every exported spharm_* function in a linked Cortex-M ELF.

usage: stack.py ELF HEADER [-v] [--frames] [--without=NAME] [--prefix=PREFIX]

Frame sizes come from the `.stack_sizes` section that rustc emits with nightly's
`-Z emit-stack-sizes` (kept in the ELF by ../common/mps2-an386.ld). Functions without an
entry there (compiler_builtins, prebuilt without the flag) are sized by summing the
instructions that lower sp (push, stmdb sp!, vpush, sub sp, str [sp, #-n]!); where both
exist the two agree, which the last line reports.

The call graph comes from the disassembly: `bl`/`blx` to a symbol is a call (own frame +
callee), a branch to another function a tail call (max(own frame, callee)). A call through
a register may reach any function whose address the export's call tree materializes
(movw/movt pairs, literal pools) or that .rodata holds (vtables); the worst of those is
taken. Exports that take a C callback (a function-pointer parameter in HEADER) are marked
`+callback`: the callback's own stack comes on top.

Prints one line per export: name, bytes, `+callback` or `-`, the deepest chain. Exits
non-zero on recursion (no finite bound). `--without=NAME` leaves out every function whose
demangled name contains NAME (to see what one routine costs). `--prefix=PREFIX` reports the
functions whose names start with PREFIX instead of spharm_ (the Rust size probes, probe_).
`--frames` writes each function's own frame after its name in the chain (`name:bytes`).
"""
import re
import subprocess
import sys

elf, header = sys.argv[1], sys.argv[2]
verbose = "-v" in sys.argv
frames = "--frames" in sys.argv
without = [a.split("=", 1)[1] for a in sys.argv if a.startswith("--without=")]
prefix = ([a.split("=", 1)[1] for a in sys.argv if a.startswith("--prefix=")] or ["spharm_"])[-1]
P = "arm-none-eabi-"


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


# Function symbols: start address (Thumb bit cleared) -> name.
funcs = {}
for line in run(P + "nm", "--defined-only", elf).splitlines():
    parts = line.split()
    if len(parts) == 3 and parts[1] in "TtWw":
        funcs.setdefault(int(parts[0], 16) & ~1, parts[2])


def uleb(data, i):
    v, shift = 0, 0
    while True:
        b = data[i]
        i += 1
        v |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return v, i


def section(name):
    tmp = elf + name + ".bin"
    try:
        subprocess.run([P + "objcopy", "--dump-section", name + "=" + tmp, elf],
                       check=True, capture_output=True)
    except subprocess.CalledProcessError:
        return b""
    with open(tmp, "rb") as f:
        return f.read()


# .stack_sizes: (u32 address, ULEB128 size) pairs.
own = {}
data, i = section(".stack_sizes"), 0
while i + 4 <= len(data):
    addr = int.from_bytes(data[i:i + 4], "little") & ~1
    size, i = uleb(data, i + 4)
    if addr in funcs:
        own[funcs[addr]] = size


def thumb_target(v):
    return funcs.get(v & ~1) if v & 1 else None


# Function pointers in .rodata (vtables, tables of callbacks).
rodata = section(".rodata")
rodata_refs = {thumb_target(int.from_bytes(rodata[j:j + 4], "little"))
               for j in range(0, len(rodata) - 3, 4)} - {None}

# Disassembly: frames, edges, address-taken functions.
head = re.compile(r"^([0-9a-f]+) <(.+)>:$")
insn = re.compile(r"^\s*[0-9a-f]+:\s+(\S+)\s*(.*)$")
target = re.compile(r"<([^>+]+)(\+0x[0-9a-f]+)?>")
cond = r"(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)?"
calls, tails, indirect, pushed, refs = {}, {}, {}, {}, {}
cur, movw = None, {}
for line in run(P + "objdump", "-d", "--no-show-raw-insn", elf).splitlines():
    m = head.match(line)
    if m:
        cur, movw = m.group(2), {}
        calls[cur], tails[cur], refs[cur] = set(), set(), set()
        indirect[cur], pushed[cur] = False, 0
        continue
    m = insn.match(line)
    if not m or cur is None:
        continue
    op, args = m.group(1), m.group(2).split("@")[0].strip()
    base = op.split(".")[0]
    if base in ("push", "vpush") or (base in ("stmdb", "stmfd", "vstmdb")
                                      and args.startswith("sp!")):
        for r in re.search(r"\{(.*)\}", args).group(1).split(","):
            r = r.strip()
            width = 8 if r.startswith("d") else 4
            if "-" in r:
                lo, hi = r.split("-")
                pushed[cur] += (int(hi[1:]) - int(lo[1:]) + 1) * width
            else:
                pushed[cur] += width
    elif base in ("sub", "subw") and re.match(r"sp, (sp, )?#\d+$", args):
        pushed[cur] += int(re.search(r"#(\d+)", args).group(1))
    elif base in ("str", "vstr") and re.search(r"\[sp, #-(\d+)\]!", args):
        pushed[cur] += int(re.search(r"\[sp, #-(\d+)\]!", args).group(1))
    elif op == ".word":
        f = thumb_target(int(args.split()[0], 16))
        if f:
            refs[cur].add(f)
    elif base == "movw":
        mm = re.match(r"(\w+), #(\d+)", args)
        if mm:
            movw[mm.group(1)] = int(mm.group(2))
    elif base == "movt":
        mm = re.match(r"(\w+), #(\d+)", args)
        if mm and mm.group(1) in movw:
            f = thumb_target(movw[mm.group(1)] | int(mm.group(2)) << 16)
            if f:
                refs[cur].add(f)
    t = target.search(args)
    if base in ("bl", "blx") and t:
        calls[cur].add(t.group(1))
    elif re.match(r"(blx|bx)" + cond + "$", base) and args != "lr" \
            and re.match(r"(r\d+|ip|sl|fp)$", args):
        indirect[cur] = True
    elif re.match(r"(b|cbz|cbnz)" + cond + "$", base) and t and t.group(1) != cur:
        tails[cur].add(t.group(1))


def frame(f):
    return own.get(f, pushed.get(f, 0))


def reachable(f, cands):
    seen, todo = set(), [f]
    while todo:
        g = todo.pop()
        if g in seen:
            continue
        seen.add(g)
        todo += list(calls.get(g, ())) + list(tails.get(g, ()))
        if indirect.get(g):
            todo += list(cands)
    return seen


def analyse(export):
    # Candidates of indirect calls: grow with what the reachable code references.
    cands = set(rodata_refs)
    while True:
        r = reachable(export, cands)
        new = cands | {x for g in r for x in refs.get(g, ())}
        if new == cands:
            break
        cands = new
    memo = {}

    def worst(f, path):
        if f in memo:
            return memo[f]
        if f in path:
            raise SystemExit("recursion: " + " -> ".join(path + (f,)))
        mine = frame(f)
        best = (mine, [f])
        for c in (calls.get(f, set()) | (cands if indirect.get(f) else set())) - dropped:
            s, chain = worst(c, path + (f,))
            if mine + s > best[0]:
                best = (mine + s, [f] + chain)
        for c in tails.get(f, set()) - dropped:
            s, chain = worst(c, path + (f,))
            if s > best[0]:
                best = (s, [f] + chain)
        memo[f] = best
        return best

    return worst(export, ())


names = sorted(set(funcs.values()))
demangled = dict(zip(names, run(P + "c++filt", *names).splitlines()))


def short(name):
    d = re.sub(r"\[[0-9a-f]+\]", "", demangled.get(name, name))
    d = re.sub(r"::h[0-9a-f]{16}$", "", d)
    while re.search(r"<[^<>]*<[^<>]*>[^<>]*>", d):  # keep one level of generics
        d = re.sub(r"<([^<>]*)<[^<>]*>([^<>]*)>", r"<\1\2>", d)
    d = re.sub(r"<[^<>]{24,}>", "<..>", d)
    return d.replace("spharm::", "").replace("compiler_builtins::", "")


dropped = {f for f in names if any(w in demangled.get(f, f) for w in without)}

# Exports with a function-pointer parameter (a C callback).
text = open(header).read()
callbacks = {m.group(1) for m in re.finditer(r"\b(spharm_\w+)\(([^;]*)\);", text)
             if "(*" in m.group(2)}

for f in sorted(g for g in funcs.values() if g.startswith(prefix)):
    s, chain = analyse(f)
    flag = "+callback" if f in callbacks else "-"
    names_in_chain = [short(c) + (f":{frame(c)}" if frames else "") for c in chain]
    print(f"{f}\t{s}\t{flag}\t{' > '.join(names_in_chain)}")

both = [f for f in own if f in pushed]
exact = sum(1 for f in both if pushed[f] == own[f])
print(f"# {len(own)} functions sized by -Z emit-stack-sizes, "
      f"{sum(1 for f in pushed if f not in own)} (compiler_builtins) by the instructions "
      f"that lower sp; both agree on {exact} of the {len(both)} that have both",
      file=sys.stderr)
if verbose:
    for f in both:
        if pushed[f] != own[f]:
            print("differs", short(f), own[f], pushed[f], file=sys.stderr)
