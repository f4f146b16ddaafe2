"""Writing a run's report files into the output folder: all of them, or none.

The rules (README, "Output files"):

- The output folder is checked before anything is computed: it must be a folder (or
  creatable) and writable, else "cannot write to DIR: reason" (exit code 2).
- Every file of the run is first written to a temporary name next to its target
  (``.NAME.actions-PID-XXXXXXXX.tmp``); only when every write has succeeded are they renamed
  onto their targets, figures first and sheets last. If any write or rename fails, the
  temporaries are removed, the targets already renamed are put back as they were, and the
  run fails with "cannot write DIR/NAME: reason" (exit code 1).
- Nothing inside the output folder is followed through a symbolic link: a report, a
  figure or a ``NAME_figures`` folder that is a symlink is refused (exit code 2) before
  anything is written.
- Files are created with the permissions the umask allows (as any other program would).
- Temporaries of this pattern left by a killed run (its process no longer exists) are
  removed on the next run into the same folder.
- Once a run has committed, the files it was told are stale (:meth:`Transaction.remove_stale`:
  figures of an earlier run in a ``NAME_figures`` folder this run rewrote) are removed;
  nothing else is ever deleted.
"""

from __future__ import annotations

import errno
import os
import re
import shutil
import signal
import stat
import tempfile
import threading
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

SHEET_SUFFIXES = (".md", ".html", ".pdf")
"""Report files renamed last (after their figures)."""

TEMP_PATTERN = re.compile(r"^\..*\.actions-(?P<pid>\d+)-[a-z0-9_]+\.tmp$")

_REASONS = {
    errno.ENOTDIR: "part of the path is a file, not a folder",
    errno.EISDIR: "a folder of that name is in the way",
    errno.EACCES: "permission denied",
    errno.EPERM: "permission denied",
    errno.EROFS: "read-only file system",
    errno.ENOSPC: "disk full",
    errno.EDQUOT: "disk quota exceeded",
    errno.ENAMETOOLONG: "file name too long",
    errno.EEXIST: "a file of that name is in the way",
}


class OutputError(Exception):
    """The reports cannot be written. ``exit_code`` 2: the output folder is unusable or a
    symlink was refused (nothing written); 1: a write failed during the run (nothing changed)."""

    def __init__(self, message: str, exit_code: int):
        super().__init__(message)
        self.exit_code = exit_code


def reason(exc: OSError) -> str:
    """A short, plain reason for an operating-system error."""
    if exc.errno in _REASONS:
        return _REASONS[exc.errno]
    return (exc.strerror or str(exc)).lower()


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists (conservatively True where it cannot be told)."""
    if os.name != "posix" or pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True
    return True


def _is_link(path: Path) -> bool:
    try:
        return stat.S_ISLNK(os.lstat(path).st_mode)
    except FileNotFoundError:
        return False


def _refuse_link(path: Path) -> None:
    if _is_link(path):
        raise OutputError(
            f"refusing to write through the symbolic link {path} "
            "(the tool never follows links inside the output folder): remove it or choose another -o",
            2,
        )


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def refuse_special(path: Path) -> None:
    """Refuse to replace ``path`` if it exists and is not a regular file (or a symbolic link,
    which :func:`_refuse_link` refuses): renaming onto a FIFO or a device (``/dev/null``) would
    replace the device itself, and a folder cannot be replaced (exit code 2)."""
    try:
        mode = os.lstat(path).st_mode
    except OSError:
        return  # absent (or unreachable: the write reports it)
    if not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
        raise OutputError(f"cannot write {path}: it is {_kind(mode)}, not a regular file (not replaced)", 2)


@contextmanager
def _signals_held():
    """Hold SIGINT/SIGTERM while renaming, so a commit or a rollback is never cut in half;
    a signal that arrived meanwhile is delivered afterwards."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    held = (signal.SIGINT, signal.SIGTERM)
    old = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
        if caught:
            signal.raise_signal(caught[0])


@dataclass
class _Pending:
    target: Path
    temp: Path
    backup: Path | None = None
    done: bool = False


@dataclass
class Transaction:
    """The report files of one run: :meth:`add` writes a temporary, :meth:`commit` renames."""

    out: Path
    pending: list[_Pending] = field(default_factory=list)
    created: list[Path] = field(default_factory=list)  # folders this run made, deepest last
    mode: int = 0o644
    stale: list[tuple[str, Callable[[str], bool]]] = field(default_factory=list)  # (folder, is_stale)

    # -- opening ---------------------------------------------------------------------
    def open(self, stems: list[str]) -> None:
        """Check (or create) the output folder, clean stale temporaries, refuse symlinks."""
        self.mode = 0o666 & ~_umask()
        try:
            if self.out.exists() and not self.out.is_dir():
                raise NotADirectoryError(errno.ENOTDIR, "not a folder")
            self._mkdirs(self.out)
            with _signals_held():
                fd, probe = self._temp(self.out / "probe")
                os.close(fd)
                probe.unlink()
        except OSError as exc:
            why = "it is not a folder" if exc.errno == errno.ENOTDIR and self.out.exists() else reason(exc)
            raise OutputError(f"cannot write to {self.out}: {why}", 2) from None
        self._clean_stale()
        for stem in stems:
            for name in (f"{stem}.md", f"{stem}.html", f"{stem}.pdf", f"{stem}_figures"):
                _refuse_link(self.out / name)
            for name in (f"{stem}.md", f"{stem}.html", f"{stem}.pdf"):
                refuse_special(self.out / name)

    def _mkdirs(self, folder: Path) -> None:
        missing = []
        while not folder.exists() and not _is_link(folder):
            missing.append(folder)
            folder = folder.parent
        for d in reversed(missing):
            d.mkdir()
            self.created.append(d)

    def _clean_stale(self) -> None:
        try:
            subfolders = [d for d in self.out.iterdir() if d.name.endswith("_figures") and not _is_link(d)]
        except OSError:
            return  # unreadable: not ours to tidy
        for folder in [self.out, *(d for d in subfolders if d.is_dir())]:
            try:
                entries = list(os.scandir(folder))
            except OSError:
                continue  # unreadable: not ours to tidy
            for entry in entries:
                match = TEMP_PATTERN.match(entry.name)
                if match and entry.is_file(follow_symlinks=False) and not _alive(int(match["pid"])):
                    try:
                        os.unlink(entry.path)
                    except OSError:
                        pass  # another run cleaned it first

    # -- writing ---------------------------------------------------------------------
    def _temp(self, target: Path) -> tuple[int, Path]:
        """A new temporary file next to ``target`` (open descriptor, path), mode from the umask."""
        prefix = f".{target.name[:64]}.actions-{os.getpid()}-"
        fd, name = tempfile.mkstemp(prefix=prefix, suffix=".tmp", dir=target.parent)
        os.fchmod(fd, self.mode)
        return fd, Path(name)

    def add(self, rel: str, text: str | bytes) -> None:
        """Write ``text`` (or bytes) to a temporary file next to ``out/rel``."""
        target = self.out / rel
        for part in [*reversed(Path(rel).parents[:-1]), Path(rel)]:
            _refuse_link(self.out / part)
        try:
            self._mkdirs(target.parent)
            with _signals_held():  # a signal between creating and recording would orphan the file
                fd, temp = self._temp(target)
                self.pending.append(_Pending(target, temp))
            _write(fd, text)
        except OSError as exc:
            raise OutputError(f"cannot write {target}: {reason(exc)}", 1) from None

    def remove_stale(self, folder: str, is_stale: Callable[[str], bool]) -> None:
        """After a successful commit, remove the regular files of ``out/folder`` whose name
        ``is_stale`` (figures an earlier run wrote that this run did not)."""
        self.stale.append((folder, is_stale))

    def _remove_stale(self) -> None:
        for folder, is_stale in self.stale:
            path = self.out / folder
            if _is_link(path) or not path.is_dir():
                continue
            try:
                entries = list(os.scandir(path))
            except OSError:
                continue  # unreadable: nothing removed
            for entry in entries:
                if entry.is_file(follow_symlinks=False) and is_stale(entry.name):
                    _quietly(os.unlink, entry.path)
        self.stale = []

    def commit(self) -> list[Path]:
        """Rename every temporary onto its target (figures first); all or nothing."""
        order = sorted(self.pending, key=lambda p: p.target.suffix in SHEET_SUFFIXES)
        for p in order:
            _refuse_link(p.target)
            if p.target.is_dir():
                raise OutputError(f"cannot write {p.target}: {_REASONS[errno.EISDIR]}", 1)
            refuse_special(p.target)  # a FIFO or a device put there during the run
        with _signals_held():
            current = None
            try:
                for p in order:
                    current = p.target
                    if p.target.exists():
                        fd, p.backup = self._temp(p.target)
                        os.close(fd)
                        _keep_copy(p.target, p.backup)
                    os.replace(p.temp, p.target)
                    p.done = True
            except BaseException as exc:
                self._rollback()
                if isinstance(exc, OSError):
                    raise OutputError(f"cannot write {current}: {reason(exc)}", 1) from None
                raise
            for p in order:
                if p.backup is not None:
                    p.backup.unlink(missing_ok=True)
            self._remove_stale()
        self.pending, self.created = [], []
        return [p.target for p in order]

    # -- failing ---------------------------------------------------------------------
    def _rollback(self) -> None:
        """Put back every target already renamed and remove what this run made."""
        for p in reversed(self.pending):
            if p.done and p.backup is not None:
                _quietly(os.replace, p.backup, p.target)
            elif p.done:
                _quietly(os.unlink, p.target)
            for leftover in (p.temp, p.backup):
                if leftover is not None and os.path.lexists(leftover):
                    _quietly(os.unlink, leftover)
        for d in reversed(self.created):
            _quietly(os.rmdir, d)  # fails, as it should, if someone else put files there
        self.pending, self.created = [], []

    def abort(self) -> None:
        with _signals_held():
            self._rollback()


def _write(fd: int, text: str | bytes) -> None:
    if isinstance(text, bytes):
        with os.fdopen(fd, "wb") as fh:
            fh.write(text)
        return
    with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(text)


def _keep_copy(target: Path, backup: Path) -> None:
    """Keep the old ``target`` at ``backup`` (a hard link, or a copy where links are not allowed)."""
    backup.unlink()
    try:
        os.link(target, backup)
    except OSError:
        shutil.copy2(target, backup)


def _quietly(undo, *args) -> None:
    """One step of undoing a failed run; a step that fails must not stop the others."""
    try:
        undo(*args)
    except OSError:
        pass


def write_new(path: Path, text: str) -> None:
    """Write ``text`` to the new file ``path``, all or nothing: to a temporary next to it, then
    hard-linked into place (which fails if ``path`` exists: it is never overwritten, even by a
    file created meanwhile). A failed write leaves nothing behind. Raises FileExistsError, or
    OutputError: the folder unusable (exit code 2), the write failed (1)."""
    tx = Transaction(path.parent)
    tx.mode = 0o666 & ~_umask()
    if os.path.lexists(path):
        raise FileExistsError(errno.EEXIST, "exists", str(path))
    try:
        fd, temp = tx._temp(path)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {reason(exc)}", 2) from None
    try:
        try:
            _write(fd, text)
        except OSError as exc:
            raise OutputError(f"cannot write {path}: {reason(exc)}", 1) from None
        with _signals_held():
            try:
                os.link(temp, path)
            except FileExistsError:
                raise
            except OSError:  # no hard links here (some file systems): claim the name, then rename onto it
                try:
                    os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, tx.mode))
                    os.replace(temp, path)
                except FileExistsError:
                    raise
                except OSError as exc:
                    raise OutputError(f"cannot write {path}: {reason(exc)}", 1) from None
    finally:
        _quietly(os.unlink, temp)


def write_stdout(text: str) -> None:
    """Write ``text`` to standard output and flush it; a closed or failing stdout (``> /dev/full``,
    a closed pipe) is an OutputError "cannot write to stdout" (exit code 1, as any write that
    fails during a run)."""
    import sys

    stream = sys.stdout
    if stream is None:
        raise OutputError("cannot write to stdout: it is closed", 1)
    try:
        stream.write(text)
        stream.flush()
    except (OSError, ValueError) as exc:  # ValueError: a closed file object
        why = reason(exc) if isinstance(exc, OSError) else "it is closed"
        try:  # what could not be written must not be flushed again (and fail again) at exit
            sys.stdout = open(os.devnull, "w")
        except OSError:
            sys.stdout = None
        raise OutputError(f"cannot write to stdout: {why}", 1) from None


@contextmanager
def transaction(out: Path, stems: list[str]):
    """A :class:`Transaction` into ``out``; left uncommitted (an error, an interrupt), it is undone."""
    tx = Transaction(out)
    try:
        tx.open(stems)
        yield tx
    finally:
        if tx.pending or tx.created:
            tx.abort()
