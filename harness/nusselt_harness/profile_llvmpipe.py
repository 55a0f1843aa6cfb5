"""Where the hemisphere kernel's time goes on llvmpipe: perf samples over a dump of its JIT code.

llvmpipe (Mesa 22.3) runs eight invocations in the lanes of one AVX2 register and turns every
storage-buffer or shared-memory access at a non-constant address, and every atomic, into a loop
over the lanes (each lane's turn extracts its address and rebuilds the result through the stack).
This runs `nusselt irradiance` on the valley, samples it with perf while the kernel runs, copies
the code llvmpipe compiled out of the process, and counts the samples that fall in those loops
(a lane counter compared with 8 before the exit branch): the share of the kernel's time spent
in table and shared-memory accesses, and the loops that cost most (BENCHMARKS.md, "Table reads
on llvmpipe").

    PYTHONPATH=harness .venv/bin/python -m nusselt_harness.profile_llvmpipe [--shaders DIR]

Needs perf and objdump (Debian: linux-perf, binutils) and the right to read /proc/PID/mem (root).
"""
import argparse
import collections
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .paths import REPO_ROOT

INSTRUCTION = re.compile(r"\s*([0-9a-f]+):\t(?:[0-9a-f]{2} )+\s*\t(.*)")


def jit_code(pid: int) -> tuple[int, bytes]:
    """The largest anonymous executable mapping of process `pid` (llvmpipe's JIT code)."""
    best = None
    with open(f"/proc/{pid}/maps") as maps:
        for line in maps:
            fields = line.split()
            if "x" in fields[1] and len(fields) < 6:
                start, end = (int(x, 16) for x in fields[0].split("-"))
                if best is None or end - start > best[1] - best[0]:
                    best = (start, end)
    if best is None:
        raise RuntimeError(f"process {pid} has no anonymous executable mapping: is the kernel running?")
    with open(f"/proc/{pid}/mem", "rb") as mem:
        mem.seek(best[0])
        return best[0], mem.read(best[1] - best[0])


def lane_loops(start: int, code: bytes, work: str) -> tuple[list[int], dict[int, str], list[tuple[int, int]]]:
    """The code's instructions (addresses in order, their text) and its lane loops as (first, end)."""
    path = os.path.join(work, "jit.bin")
    with open(path, "wb") as f:
        f.write(code)
    listing = subprocess.run(["objdump", "-D", "-b", "binary", "-m", "i386:x86-64", f"--adjust-vma={start:#x}", path],
                             capture_output=True, text=True, check=True).stdout
    order, text = [], {}
    for line in listing.splitlines():
        m = INSTRUCTION.match(line)
        if m:
            address = int(m.group(1), 16)
            order.append(address)
            text[address] = m.group(2)
    loops = []
    for i, address in enumerate(order[:-1]):
        if not (re.match(r"cmp\s+\$0x8,", text[address]) and text[order[i + 1]].startswith("jae")):
            continue
        exit_to = int(text[order[i + 1]].split()[1], 16)
        for j in range(i, max(-1, i - 300), -1):  # back to the counter's reset
            if re.match(r"movl\s+\$0x0,0x[0-9a-f]+\(%r[a-z0-9]+\)", text[order[j]]):
                loops.append((order[j], exit_to))
                break
    return order, text, loops


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", type=Path, default=REPO_ROOT / "build" / "bin" / "nusselt")
    parser.add_argument("--shaders", help="a shader tree to run instead of the built-in one (NUSSELT_SHADERS)")
    parser.add_argument("--seconds", type=float, default=4.0, help="how long perf samples the kernel")
    parser.add_argument("--top", type=int, default=15, help="lane loops to list")
    args = parser.parse_args(argv)
    for tool in ("perf", "objdump"):
        if not shutil.which(tool):
            print(f"profile_llvmpipe: {tool} is not installed (Debian: linux-perf, binutils)", file=sys.stderr)
            return 2
    env = dict(os.environ, **({"NUSSELT_SHADERS": args.shaders} if args.shaders else {}))
    with tempfile.TemporaryDirectory() as work:
        command = [str(args.bin), "irradiance", "valley", "--res", "32", "--out", os.path.join(work, "e.npy")]
        subprocess.run(command + ["--stride", "5000"], env=env, check=True, capture_output=True)  # compiles
        run = subprocess.Popen(command + ["--stride", "20"], env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
        try:
            time.sleep(5.0)  # the scene is flattened and the kernel dispatched
            samples = os.path.join(work, "perf.data")
            subprocess.run(["perf", "record", "-F", "4000", "-p", str(run.pid), "-o", samples, "--",
                            "sleep", str(args.seconds)], check=True, capture_output=True)
            start, code = jit_code(run.pid)
        finally:
            run.kill()
            run.wait()
        ips = subprocess.run(["perf", "script", "-i", samples, "-F", "ip"], capture_output=True, text=True,
                             check=True).stdout.split()
        order, text, loops = lane_loops(start, code, work)
    hits = collections.Counter(int(ip, 16) for ip in ips)
    total = sum(hits.values())
    in_code = sum(c for a, c in hits.items() if start <= a < start + len(code))
    cost = sorted(((sum(c for a, c in hits.items() if lo <= a < hi), lo) for lo, hi in loops), reverse=True)
    in_loops = sum(c for c, _ in cost)
    print(f"{total} samples, {100 * in_code / max(total, 1):.1f} % in the kernel's JIT code "
          f"({len(order)} instructions at {start:#x})")
    print(f"{len(loops)} lane loops hold {100 * in_loops / max(in_code, 1):.1f} % of the kernel's samples")
    for c, lo in cost[:args.top]:
        print(f"  {100 * c / max(in_code, 1):5.2f} %  loop at {lo:#x}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
