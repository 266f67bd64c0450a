"""Write heundisk/equations/_riemann.py from the sympy derivation (run after changing it).

tests/test_riemann_module.py checks (slow) that the file is current.
"""

import sys
import time

from heundisk.equations.transforms import write_riemann

t0 = time.perf_counter()
path = write_riemann()
print(f"wrote {path} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
