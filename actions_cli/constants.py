"""Physical constants used across the package (one definition each)."""

from __future__ import annotations

STANDARD_GRAVITY = 9.80665
"""Standard gravity g0 in m/s² (3rd CGPM, 1901); the paper rounds it to 9.81."""
