"""Write heundisk/equations/_numeric.py from the sympy derivation (run after changing it).

The file is generated verbatim (excluded from ruff) so that tests/test_numeric_module.py can check
that it is current by regenerating it and comparing the text.
"""

import sys
import time

from heundisk.equations.codegen import write_numeric

t0 = time.perf_counter()
path = write_numeric()
print(f"wrote {path} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
