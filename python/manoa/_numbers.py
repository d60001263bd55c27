"""Numbers in messages: at most 6 significant digits (``fmt``), and a message's float noise tidied
(``tidy``: ``0.30000000000000004`` → ``0.3``, a 309-digit ``1e308`` → ``1e308``), as the Rust core's
``error::fmt_num`` writes them."""

from __future__ import annotations

import math
import re

__all__ = ["fmt", "tidy"]

# a decimal with 7 or more digits after the point, or an integer longer than any integer type (21+ digits),
# standing alone (not inside a word or a path)
_NOISY = re.compile(r"(?<![\w./\\-])-?(?:\d+\.\d{7,}(?:[eE][+-]?\d+)?|\d{21,})(?!\.?[\w/\\])")


def fmt(v: float) -> str:
    """``v`` with at most 6 significant digits, trailing zeros dropped, plain from 1e-5 up to 1e6 and
    scientific beyond.

    >>> fmt(0.12999999999999942), fmt(19.200000000000003), fmt(1e308), fmt(-2.5e-7), fmt(20.0)
    ('0.13', '19.2', '1e308', '-2.5e-7', '20')
    """
    v = float(v)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if v == 0:
        return "0"
    mantissa, exp = f"{v:.5e}".split("e")
    e = int(exp)
    if -5 <= e < 6:
        s = f"{v:.{max(0, 5 - e)}f}"
        return s.rstrip("0").rstrip(".") if "." in s else s
    return f"{mantissa.rstrip('0').rstrip('.')}e{e}"


def tidy(message: str) -> str:
    """``message`` with every noisy number (7+ decimals, or 21+ digits) rewritten by :func:`fmt`.

    >>> tidy("radius 0.30000000000000004 m, clearance 1" + "0" * 308 + " m, seed 18446744073709551615")
    'radius 0.3 m, clearance 1e308 m, seed 18446744073709551615'
    """
    return _NOISY.sub(lambda m: fmt(float(m.group(0))), message)
