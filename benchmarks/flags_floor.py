"""The floor of any flag generator: today's NS and NSOS SoA kernels against the same kernels with
no random numbers at all, paired (the performance issue's targets against what the rows cost).

    CPU=1 STEPS=1000 python benchmarks/flags_floor.py

Copies src/nsos/kernels to a temporary folder and replaces the bodies of its two draw loops
(``lanes._draws`` for NSOS, ``lanes._row_brakes`` for NS) by a fixed pattern of flags at the same
rates (1/4 braking, 1/4 overtakers: p = q = 0.25), a few vector integer operations per flag and
no stream, then runs benchmarks/ab_kernels.py on today's kernels (A) against that copy (B).  The
copy's times bound from below every kernel whose rows read flags that cost anything to make; its
counters differ from today's (other flags), as ab_kernels.py prints.
"""

import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
KERNELS = os.path.join(HERE, "..", "src", "nsos", "kernels")

PATCHES = (
    ("""        for r in range(D):
            rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
            FLAGS[row + r] = _flags(rnd, pthr, qthr, can)""",
     """        for r in range(D):
            a = (uint64(j) * uint64(7) + r * uint64(13)) & uint64(3)
            b = (uint64(j) * uint64(5) + r * uint64(3) + uint64(1)) & uint64(3)
            FLAGS[row + r] = np.uint8(a == 0) + np.uint8(2) * np.uint8((b == 0) & can)"""),
    ("""    for r in range(R):
        rnd, S0[r], S1[r] = next_draw(S0[r], S1[r])
        FLAGS[r] = (rnd >> uint64(32)) < pthr""",
     """    for r in range(R):
        FLAGS[r] = np.uint8(((S0[r] + r * uint64(13)) & uint64(3)) == 0)
        S0[r] += uint64(1)"""),
)


def main():
    tmp = tempfile.mkdtemp(prefix="nsos_floor_")
    try:
        floor = os.path.join(tmp, "kernels")
        shutil.copytree(KERNELS, floor, ignore=shutil.ignore_patterns("__pycache__"))
        path = os.path.join(floor, "lanes.py")
        src = open(path).read()
        for old, new in PATCHES:
            if old not in src:
                print("lanes.py's draw loops changed: update benchmarks/flags_floor.py's PATCHES", file=sys.stderr)
                return 2
            src = src.replace(old, new)
        open(path, "w").write(src)
        print("A = today's kernels, B = the same with a fixed flag pattern instead of draws (p = q = 0.25 rates)",
              flush=True)
        env = dict(os.environ, NUMBA_CACHE_DIR=os.path.join(tmp, "numba"))
        return subprocess.call([sys.executable, os.path.join(HERE, "ab_kernels.py"), KERNELS, floor], env=env)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
