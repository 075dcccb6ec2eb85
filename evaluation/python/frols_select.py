"""sysidentpy's FROLS error-reduction-ratio selection on a candidate matrix written by the
Rust side: the regressors it picks, in order, and how long a selection takes.

Usage: frols_select.py MATRIX TARGET TERMS REPEATS
MATRIX: little-endian float64, a header of two uint64 (rows, columns) then the matrix
column-major; TARGET: float64 values (rows). Prints JSON {"chosen": [...], "seconds": median}.
"""

import json
import sys
import time

import numpy as np
from sysidentpy.model_structure_selection import FROLS


def read_matrix(path):
    raw = np.fromfile(path, dtype="<u8", count=2)
    rows, cols = int(raw[0]), int(raw[1])
    data = np.fromfile(path, dtype="<f8", offset=16)
    return data.reshape((cols, rows)).T.copy()


def main():
    psi = read_matrix(sys.argv[1])
    y = np.fromfile(sys.argv[2], dtype="<f8").reshape(-1, 1)
    terms = int(sys.argv[3])
    repeats = int(sys.argv[4])
    frols = FROLS(order_selection=False, n_terms=terms, ylag=1, xlag=1, err_tol=None)
    # The candidate matrix is given as is: no lagged rows to skip.
    frols.max_lag = 0
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        _, piv, _ = frols.error_reduction_ratio(psi, y, terms)
        times.append(time.perf_counter() - start)
    times.sort()
    print(json.dumps({"chosen": [int(i) for i in piv[:terms]], "seconds": times[len(times) // 2]}))


if __name__ == "__main__":
    main()
