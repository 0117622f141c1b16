"""The client's checks of a report's values (dtec.client): each names the
field it refused, before anything is sent."""
from __future__ import annotations

import math
from typing import Any

import numpy as np


def _int_rows(x: Any, rows: int, field: str, tiles: int) -> np.ndarray:
    a = np.asarray(x)
    if a.dtype.kind not in "iu" or a.shape != (rows, 3):
        raise ValueError(f"{field}: expected integer tile counts of shape ({rows}, 3), "
                         f"got dtype {a.dtype} shape {a.shape}")
    bad = np.flatnonzero((a < 0).any(axis=1) | (a.sum(axis=1) != tiles))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{field}[{i}]: expected three counts >= 0 summing to N = {tiles}, "
                         f"got {a[i].tolist()}")
    return a


def _number(v: Any, field: str, high: float = math.inf, positive: bool = False,
            inf_ok: bool = False) -> float:
    """A float >= 0 (> 0 if positive), <= high, finite unless inf_ok."""
    x = float(v)
    if math.isnan(x) or x < 0 or (positive and x == 0) or x > high or \
            (not inf_ok and math.isinf(x)):
        want = f"in [0, {high:g}]" if high < math.inf else \
            f"{'> 0' if positive else '>= 0'}{' (or inf)' if inf_ok else ', finite'}"
        raise ValueError(f"{field}: expected a number {want}, got {v!r}")
    return x
