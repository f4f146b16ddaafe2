"""Figures kept between runs: a figure drawn before, from the same data by the same code in
the same drawing environment, is read back from the user cache instead of drawn again.

Drawing is most of the time of a report (about a tenth of a second a figure), and a batch
run again after one case changed draws every other case's figures as before. A figure
function decorated with :func:`kept` is keyed on:

* its data, every value exactly (floats by their bits, arrays by dtype, shape and bytes,
  dataclasses field by field): data holding anything else (a callable, a pydantic model)
  is drawn every time and never kept;
* the code: every file of the package, its modules and its data (a figure depends on its
  module, the house style and layout, and the methods of its data), so an edited or
  upgraded tool draws again;
* the drawing environment: the Python, numpy and matplotlib versions and the matplotlib
  configuration that can change a figure (the ``matplotlibrc`` files matplotlib reads, its
  font list, and any of its settings changed in the process, as a notebook may).

A figure whose drawing raised a warning (which goes on the sheet) is not kept, so a later
run draws it again and warns again. Each entry carries a SHA-256 checksum of its text: an
entry that does not match is ignored. ``ACTIONS_CLI_FIGURE_CACHE=off`` turns the cache off
(every figure is drawn, nothing is kept). The files live in ``figures/`` of the tool's
cache folder (:func:`actions_cli.cache.folder`), are written atomically and are pruned,
oldest first, past :data:`LIMIT_BYTES`.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import hashlib
import os
import struct
import sys
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

from actions_cli import cache
from actions_cli.errors import QUIET_WARNINGS

FORMAT = "actions-cli figure 1"
"""The first line of an entry, before its checksum: entries of another format are ignored."""

LIMIT_BYTES = 256 * 2**20
"""Size of the figure cache past which the entries used longest ago are removed."""

SWITCH = "ACTIONS_CLI_FIGURE_CACHE"
"""The environment variable that turns the cache off (``off``, ``0``, ``no`` or ``false``)."""


class _NotKeyable(Exception):
    """The data of a figure holds a value that cannot be keyed exactly."""


def enabled() -> bool:
    """Whether figures are read from and kept in the cache (:data:`SWITCH`)."""
    return os.environ.get(SWITCH, "").strip().lower() not in {"off", "0", "no", "false"}


def encode(value: Any, out: list[bytes]) -> None:
    """Append an exact, unambiguous byte form of ``value`` to ``out`` (each part tagged and
    length-prefixed), or raise :class:`_NotKeyable`."""
    if value is None or isinstance(value, bool):
        out.append(b"N" if value is None else b"T" if value else b"F")
    elif type(value).__module__ == "numpy":  # arrays and numpy scalars, with their dtype
        _array(value, out)
    elif isinstance(value, enum.Enum):
        _type(value, out)
        encode(value.value, out)
    elif isinstance(value, float):
        out.append(b"f" + struct.pack("<d", value))
    elif isinstance(value, int):
        text = str(int(value)).encode()
        out.append(b"i%d:" % len(text) + text)
    elif isinstance(value, str):
        text = value.encode("utf-8", "surrogatepass")
        out.append(b"s%d:" % len(text) + text)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        _type(value, out)
        fields = dataclasses.fields(value)
        out.append(b"D%d:" % len(fields))
        for field in fields:
            encode(field.name, out)
            encode(getattr(value, field.name), out)
    elif isinstance(value, (tuple, list)):
        _type(value, out)
        out.append(b"L%d:" % len(value))
        for item in value:
            encode(item, out)
    elif isinstance(value, dict):
        items = []
        for k, v in value.items():
            part: list[bytes] = []
            encode(k, part)
            encode(v, part)
            items.append(b"".join(part))
        out.append(b"M%d:" % len(items) + b"".join(sorted(items)))
    else:
        raise _NotKeyable(type(value).__qualname__)


def _type(value: Any, out: list[bytes]) -> None:
    name = f"{type(value).__module__}.{type(value).__qualname__}".encode()
    out.append(b"t%d:" % len(name) + name)


def _array(value: Any, out: list[bytes]) -> None:
    import numpy as np

    array = np.asarray(value)
    if array.dtype.hasobject:
        raise _NotKeyable("an array of objects")
    data = np.ascontiguousarray(array).tobytes()
    head = f"{array.dtype.str}{array.shape}".encode()
    out.append(b"a%d:" % len(head) + head + b"%d:" % len(data) + data)


def _package_root() -> Path:
    return Path(__file__).resolve().parents[1]


@functools.lru_cache(maxsize=1)
def _code() -> str:
    """A digest of every file of the package, its modules and its data (read once a process)."""
    root = _package_root()
    parts: list[str | bytes] = []
    for path in sorted(p for p in root.rglob("*") if "__pycache__" not in p.parts and p.is_file()):
        try:
            data = path.read_bytes()
        except OSError:
            data = b"?"
        parts += [path.relative_to(root).as_posix(), data]
    return cache.digest(*parts, length=64)


def _file_digest(path: Path) -> str:
    """A configuration file's part of the key: a digest of its text, or "-" where there is none
    (not its path, so that runs from different folders without one share their figures)."""
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return "-"


def _font_list_digest(path: Path) -> str:
    """A digest of the fonts a matplotlib font list names, in a sorted order: two processes that
    made the list at once write the same fonts in different orders (and the last one's file is
    kept), and must key their figures alike."""
    import json

    try:
        fonts = json.loads(path.read_bytes())
    except (OSError, ValueError):
        return "-"
    if isinstance(fonts, dict):
        for name in ("afmlist", "ttflist"):
            if isinstance(fonts.get(name), list):
                fonts[name] = sorted(json.dumps(f, sort_keys=True) for f in fonts[name])
    return hashlib.sha256(json.dumps(fonts, sort_keys=True).encode()).hexdigest()


def _package_file(package: str, name: str) -> bytes:
    """The bytes of a file next to an installed package's ``__init__`` (found, not imported)."""
    from importlib.util import find_spec

    spec = find_spec(package)
    if spec is None or not spec.origin:
        return b"-"
    try:
        return (Path(spec.origin).parent / name).read_bytes()
    except OSError:
        return b"-"


def _font_lists(folder: Path) -> list[Path]:
    try:
        return sorted(folder.glob("fontlist-*.json"))
    except OSError:
        return []


@functools.lru_cache(maxsize=1)
def _environment() -> str:
    """What besides the code and the data can change a drawn figure: the Python, numpy and
    matplotlib versions, the ``matplotlibrc`` files matplotlib reads (in its own order: the
    working folder, ``$MATPLOTLIBRC``, the configuration folder, its defaults) and the font
    list it chooses fonts from."""
    home = Path(os.path.expanduser("~"))  # "~" itself where there is no home: no error
    config = Path(
        os.environ.get("MPLCONFIGDIR") or Path(os.environ.get("XDG_CONFIG_HOME") or home / ".config") / "matplotlib"
    )
    fonts = Path(
        os.environ.get("MPLCONFIGDIR") or Path(os.environ.get("XDG_CACHE_HOME") or home / ".cache") / "matplotlib"
    )
    try:
        here = Path.cwd()
    except OSError:  # the working folder was removed: matplotlib reads no matplotlibrc there either
        here = Path("-")
    rc = [here / "matplotlibrc", config / "matplotlibrc"]
    if os.environ.get("MATPLOTLIBRC"):
        given = Path(os.environ["MATPLOTLIBRC"])
        rc += [given, given / "matplotlibrc"]
    font_lists = _font_lists(fonts)
    if not font_lists:  # matplotlib's first use here: it makes its font list when loaded, so that
        import matplotlib.font_manager  # noqa: F401  - every run after this one keys as this one

        font_lists = _font_lists(fonts)
    parts = [
        sys.version,
        _package_file("numpy", "version.py").decode("utf-8", "replace"),
        _package_file("matplotlib", "_version.py").decode("utf-8", "replace"),
        hashlib.sha256(_package_file("matplotlib", "mpl-data/matplotlibrc")).hexdigest(),
        *(_file_digest(p) for p in rc),
        *(f"{p.name}:{_font_list_digest(p)}" for p in font_lists),
    ]
    return "\n".join(parts)


def _runtime_style() -> str:
    """matplotlib settings changed in this process since it read its configuration (by a
    notebook, say): they can change a figure, so they name it too. None while matplotlib is not
    loaded, nor where nothing changed, so that such runs share their figures."""
    mpl = sys.modules.get("matplotlib")
    if mpl is None or not hasattr(mpl, "rcParamsOrig"):
        return ""
    orig = mpl.rcParamsOrig
    changed = [
        f"{k}={v!r}" for k, v in dict.items(mpl.rcParams) if not (dict.get(orig, k) is v or dict.get(orig, k) == v)
    ]
    return "\n".join(sorted(changed))


def key(draw: Callable[..., str], args: tuple, kwargs: dict) -> str | None:
    """The cache key of ``draw(*args, **kwargs)``, or None where the data cannot be keyed."""
    out: list[bytes] = []
    try:
        encode(list(args), out)
        encode(dict(kwargs), out)
    except _NotKeyable:
        return None
    code = f"{draw.__module__}.{draw.__qualname__}"
    return cache.digest(FORMAT, code, _code(), _environment(), _runtime_style(), b"".join(out), length=64)


FOLDER = "figures"
"""The cache's folder in the tool's cache folder."""


def _folder() -> Path:
    return cache.folder() / FOLDER


def read(name: str) -> str | None:
    """The text kept under ``name``, or None if it is missing, of another format or does not
    match its checksum."""
    path = _folder() / f"{name}.svg"
    try:
        data = path.read_bytes()
    except (OSError, RuntimeError):  # RuntimeError: no home folder to be found
        return None
    head, _, body = data.partition(b"\n")
    if head != f"{FORMAT} {hashlib.sha256(body).hexdigest()}".encode():
        return None
    try:
        os.utime(path)  # used now: pruned last
        return body.decode("utf-8")
    except (OSError, UnicodeDecodeError):
        return None


def write(name: str, text: str) -> None:
    """Keep ``text`` under ``name`` (atomically, :func:`actions_cli.cache.write_file`); a failure
    is ignored."""
    body = text.encode("utf-8")
    data = f"{FORMAT} {hashlib.sha256(body).hexdigest()}\n".encode() + body
    if cache.write_file(f"{FOLDER}/{name}.svg", data) and name.startswith("00"):
        prune(_folder())  # about one write in 256 looks at the cache's size


def prune(folder: Path, limit: int = LIMIT_BYTES) -> None:
    """Remove the entries used longest ago until the folder holds at most ``limit`` bytes."""
    try:
        entries = []
        for entry in os.scandir(folder):
            if entry.name.endswith(".svg"):
                st = entry.stat()
                entries.append((st.st_mtime_ns, st.st_size, entry.path))
    except OSError:
        return
    total = sum(size for _, size, _ in entries)
    for _, size, path in sorted(entries):
        if total <= limit:
            break
        try:
            os.unlink(path)
            total -= size
        except OSError:
            pass


def kept(draw: Callable[..., str]) -> Callable[..., str]:
    """A figure function (data → SVG text) whose figures are kept in the cache (module
    docstring); what it returns is what ``draw`` returns, byte for byte."""

    @functools.wraps(draw)
    def figure(*args: Any, **kwargs: Any) -> str:
        name = key(draw, args, kwargs) if enabled() else None
        if name is not None and (text := read(name)) is not None:
            return text
        caught: list[warnings.WarningMessage] = []
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                text = draw(*args, **kwargs)
        finally:  # on to the caller (the sheet's warnings), as if not caught here, raised or not
            for w in caught:
                warnings.warn_explicit(w.message, w.category, w.filename, w.lineno, source=w.source)
        if name is not None and not any(not issubclass(w.category, QUIET_WARNINGS) for w in caught):
            write(name, text)
        return text

    return figure
