"""Converts DQ Robotics' MATLAB test data to JSON, once: the file ``DQ_test_06_04_2023.mat`` of
the ``dqrobotics/python-tests`` repository (commit 1d2e788df39b64f0c8ba8b81915d4dc5cd5d418f,
LGPL-3.0-or-later, see LICENSE beside this file), made by its ``DQ_test.m`` with DQ Robotics'
MATLAB implementation: 1000 random dual quaternions ``a`` and ``b`` (coefficients uniform in
[-10, 10]) and the results of its operations on them.

    python convert.py DQ_test_06_04_2023.mat > DQ_test_06_04_2023.json

Each entry keeps the .mat's name; 8 x N arrays become N lists of 8 (``vec8``), ``result_of_Q4``
(4 x 3 x N) and ``result_of_Q8`` (8 x 6 x N) N row-major matrices. Floats are written with
``repr`` (shortest round-trip), so the JSON holds the .mat's doubles exactly.
"""

import json
import sys

import scipy.io

mat = scipy.io.loadmat(sys.argv[1])
out = {
    "origin": "dqrobotics/python-tests DQ_test_06_04_2023.mat (commit 1d2e788df39b64f0c8ba8b81915d4dc5cd5d418f), "
    "made by its DQ_test.m with DQ Robotics' MATLAB implementation; converted by convert.py",
    "license": "LGPL-3.0-or-later (DQ Robotics Developers); the licence text is LICENSE beside this file",
}
for name, value in mat.items():
    if name.startswith("__") or name in ("i", "NUMBER_OF_RANDOM"):
        continue
    if value.ndim == 2:
        out[name] = value.T.tolist()
    else:
        out[name] = [value[:, :, k].tolist() for k in range(value.shape[2])]
json.dump(out, sys.stdout, separators=(",", ":"))
sys.stdout.write("\n")
