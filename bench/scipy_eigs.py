"""scipy's eigsh(L, k, M=M, sigma) on the L and M that `lunette spectrum --matrices` wrote.

Usage: python scipy_eigs.py PREFIX K  → prints JSON {"seconds": ..., "values": [...]}.
"""
import json
import sys
import time

import numpy as np
import scipy.io
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh

prefix, k = sys.argv[1], int(sys.argv[2])
L = scipy.io.mmread(prefix + ".L.mtx").tocsc()
M = sp.diags(np.loadtxt(prefix + ".M.txt")).tocsc()
start = time.perf_counter()
values, _ = eigsh(L, k=k, M=M, sigma=-0.01, which="LM")
seconds = time.perf_counter() - start
print(json.dumps({"seconds": seconds, "values": sorted(values.tolist())}))
