"""Slugs: the one rule that turns a name into a file-name or key fragment."""

from __future__ import annotations

import re


def slug(text: str, *, keep: str = "", max_length: int | None = None, default: str = "case") -> str:
    """Lower case, every run of characters other than ASCII letters, digits and ``keep``
    replaced by '-', no leading or trailing '-' (nor a character of ``keep``), cut to
    ``max_length``; ``default`` when nothing is left.
    """
    other = "[^a-z0-9" + re.escape(keep) + "]+"
    s = re.sub(other, "-", text.lower()).strip("-" + keep)
    return (s[:max_length] if max_length else s) or default
