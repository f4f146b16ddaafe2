"""The tool's folder in the user's cache, and small JSON files kept there between runs.

What is kept there only saves time: every entry is keyed on what it was made from (the
package's version and the source it depends on), a file that cannot be read or is not what
it should be is ignored as if it were not there, and one that cannot be written is only not
kept. Files are written to a temporary name and renamed into place, so that processes
running at once (a batch's workers, two runs) never read a half-written file; the last
writer wins, which at worst loses entries that the next run makes again.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any


def folder() -> Path:
    """The tool's folder in the user's cache (``$XDG_CACHE_HOME/actions-cli``, by default
    ``~/.cache/actions-cli``): what is kept there only saves time and may be deleted."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "actions-cli"


def digest(*parts: str | bytes, length: int = 16) -> str:
    """A hex digest of ``parts`` (SHA-256, each part length-prefixed, so that no two lists
    collide), its first ``length`` digits (64 for all of it)."""
    h = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        h.update(f"{len(data)}:".encode())
        h.update(data)
    return h.hexdigest()[:length]


def read_json(name: str) -> Any:
    """The JSON value of the cache file ``name``, or None if it is missing or unreadable."""
    try:
        return json.loads((folder() / name).read_bytes())
    except (OSError, RuntimeError, ValueError):  # RuntimeError: no home folder to be found
        return None


def write_json(name: str, value: Any) -> None:
    """Write the cache file ``name`` atomically (:func:`write_file`); a value that is not JSON
    is not kept."""
    try:
        data = json.dumps(value, allow_nan=False, separators=(",", ":")).encode("utf-8")
    except (ValueError, TypeError):
        return
    write_file(name, data)


def write_file(name: str, data: bytes) -> bool:
    """Write ``data`` to the cache file ``name`` (a path under :func:`folder`, whose folders
    are made) atomically: a temporary file, then a rename. A failure is ignored (the cache
    only saves time): False."""
    try:
        target = folder() / name
        target.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except (OSError, RuntimeError):  # RuntimeError: no home folder to be found
        return False
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, target)
        return True
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        return False
