"""Which files are case files: the folders searched, the folders skipped, and the package cover.

Used by `actions check`, `actions package` and the calculation commands (a folder named on
the command line), below all of them.
"""

from __future__ import annotations

import os
from pathlib import Path

from actions_cli.errors import InputError, Problem

SKIPPED_FOLDERS = frozenset({"node_modules", "venv", "__pycache__", "site-packages"})
"""Folders never searched for case files (besides hidden ones and virtual environments)."""


def _skipped(folder: Path) -> bool:
    """A hidden folder, a virtual environment (has pyvenv.cfg) or a package folder."""
    # os.path.exists: a folder that cannot be looked into is not skipped but reported by the search
    return folder.name.startswith(".") or folder.name in SKIPPED_FOLDERS or os.path.exists(folder / "pyvenv.cfg")


PACKAGE_FILE = "package.yaml"
"""The cover of a calculation package (`actions package`): not a case file."""


def _is_case_file(name: str, with_package: bool) -> bool:
    yaml_file = Path(name).suffix in (".yaml", ".yml") and not name.startswith(".")
    return yaml_file and (with_package or name != PACKAGE_FILE)


def _case_files(folder: Path, with_package: bool = False) -> tuple[list[Path], list[Problem]]:
    """*.yaml and *.yml files under ``folder``, not entering skipped folders (see _skipped);
    a package.yaml only ``with_package``. Iterative (a tree of any depth), symbolic links to
    folders not followed; a folder that cannot be read and a symbolic link to a file outside
    ``folder`` are problems naming them (the file is not read: a search must not bind or echo
    a file from elsewhere)."""
    found: list[Path] = []
    problems: list[Problem] = []
    root = folder.resolve()
    stack = [folder]
    while stack:
        current = stack.pop()
        try:
            with os.scandir(current) as it:
                entries = sorted(it, key=lambda e: e.name)
        except OSError as exc:
            why = (exc.strerror or str(exc)).lower()
            message = f"cannot read the folder ({why}); its files are not searched"
            problems.append(Problem(str(current), None, "", message))
            continue
        folders = []
        for entry in entries:
            path = Path(current) / entry.name
            try:
                is_dir = entry.is_dir(follow_symlinks=False)
            except OSError:
                is_dir = False
            if is_dir:
                if not _skipped(path):
                    folders.append(path)
            elif _is_case_file(entry.name, with_package):
                if entry.is_symlink() and not _inside(path, root):
                    problems.append(
                        Problem(
                            str(path),
                            None,
                            "",
                            f"is a symbolic link to a file outside {folder}; not read (name the file itself to use it)",
                        )
                    )
                else:
                    found.append(path)
        stack.extend(reversed(folders))  # depth first, in name order, as os.walk gives them
    return found, problems


def _inside(link: Path, root: Path) -> bool:
    """Whether a symbolic link leads to a file under ``root`` (the folder searched, resolved)."""
    try:
        target = link.resolve(strict=True)
    except (OSError, RuntimeError):  # a dangling or looping link: the loader reports it
        return True
    return target.is_relative_to(root)


def discover(paths: list[Path], with_package: bool = False) -> tuple[list[Path], list[Problem]]:
    """Case files under the given paths, sorted, each once; and the problems of the search:
    paths that do not exist, folders that cannot be read, links to files outside a folder.

    A folder named explicitly is searched even if it would be skipped inside another one; a
    file named explicitly is read whatever its name (the loader refuses what is not a file).
    A package.yaml inside a folder is not a case file: it is returned only ``with_package``.
    """
    found: list[Path] = []
    problems = []
    for p in paths:
        if p.is_dir():
            files, trouble = _case_files(p, with_package)
            found.extend(files)
            problems.extend(trouble)
        elif p.exists() or p.is_symlink():
            found.append(p)
        else:
            problems.append(Problem(str(p), None, "", "no such file or folder"))
    unique = list(dict.fromkeys(found))
    if not unique and not problems:
        raise InputError([Problem(", ".join(map(str, paths)), None, "", "no case files (*.yaml, *.yml) found")])
    return unique, problems
