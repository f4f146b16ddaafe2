"""Read a case file safely and remember the line of every key.

PyYAML's safe composer builds the node tree (no Python tags can be constructed); this module
walks it to plain Python data while recording, for every key path such as
``("cases", 0, "projectile", "mass")``, the line it stands on, so validation messages can
say ``FILE:LINE: cases[0].projectile.mass: ...``.

Everything a hostile or careless file can do is an input problem with a line, never a
crash or a hang: files that are not regular files (a FIFO, ``/dev/zero``), files over
MAX_BYTES, non-UTF-8 bytes, control characters, nesting deeper than MAX_DEPTH, more than
MAX_NODES values (written or through aliases), more than MAX_CASES cases, numbers longer
than MAX_NUMBER_CHARS, invalid dates, keys that are not text, duplicate keys, tags other
than YAML's plain ones, an empty file and a top level that is not a mapping. YAML merge
keys (``<<: *anchor``) are supported: a key written in the mapping overrides the merged one.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path
from typing import Any

import yaml

from actions_cli.errors import InputError, Problem, shown

MAX_BYTES = 1_000_000
"""Largest case file read: 100 cases of the largest example are about 300 kB."""
MAX_NODES = 50_000
"""Most values in one file, written or expanded from aliases: far beyond 100 real cases
(about 20 values each), and small enough that composing the file takes about a second."""
MAX_DEPTH = 32
"""Deepest nesting of lists and mappings (a case file needs about 6 levels)."""
MAX_CASES = 100
"""Most cases in one file: a sheet is a document a checker reads (one case of a soft
projectile is about 170 kB of HTML and 0.4 s to write; 100 cases are a 17 MB page). Larger
sets go in several files, which one command line still runs together. Checked here before
the file is walked, and by the case-file model."""
MAX_NUMBER_CHARS = 32
"""Longest number written as a YAML number (a double carries 17 significant digits)."""

SIZE = f"{MAX_BYTES / 1e6:g} MB"
LIMITS = f"limits: {SIZE}, {MAX_NODES} values, nesting depth {MAX_DEPTH}, {MAX_CASES} cases per file"

KeyPath = tuple  # of str keys and int indices
_COLLECTION_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}
_NUMBER_TAGS = {"tag:yaml.org,2002:int", "tag:yaml.org,2002:float"}
_MERGE_TAG = "tag:yaml.org,2002:merge"
# what PyYAML's reader refuses (it would raise before any line is known), and DEL/C1 controls
_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x84\x86-\x9f\ufffe\uffff]")
_CONTROL_IN_TEXT = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")
_CONTROL_NAMES = {0: "NUL", 7: "BEL", 8: "backspace", 27: "ESC", 127: "DEL"}
# what text fields may not hold besides control characters (a quoted "\u202E" gives them):
# bidirectional controls, which reverse the text after them in a header or a warning; lone
# surrogates, which no report can encode; and noncharacters, which XML (SVG) cannot carry
_BIDI = re.compile("[\u202a-\u202e\u2066-\u2069]")
_SURROGATE = re.compile("[\ud800-\udfff]")
_NONCHARACTER = re.compile(
    "[\ufdd0-\ufdef" + "".join(chr(plane << 16 | 0xFFFE) + chr(plane << 16 | 0xFFFF) for plane in range(17)) + "]"
)


def text_problem(value: str) -> str | None:
    """What makes ``value`` unfit for a text field (None if nothing): a control character, a
    bidirectional control, a lone surrogate or a noncharacter, named with its code point."""
    bad = _CONTROL_IN_TEXT.search(value)
    if bad:
        return f"text contains the control character {_control_name(bad.group())}"
    bad = _BIDI.search(value)
    if bad:
        return (
            f"text contains the bidirectional control U+{ord(bad.group()):04X}, which would reverse the text "
            "after it on the sheet: remove it"
        )
    bad = _SURROGATE.search(value)
    if bad:
        return f"text contains the lone surrogate U+{ord(bad.group()):04X}, which is not a character: remove it"
    bad = _NONCHARACTER.search(value)
    if bad:
        return (
            f"text contains the noncharacter U+{ord(bad.group()):04X}, which the reports (SVG, XML) cannot "
            "carry: remove it"
        )
    return None


def format_path(path: KeyPath) -> str:
    """``("cases", 0, "projectile", "mass")`` → ``cases[0].projectile.mass``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _control_name(char: str) -> str:
    code = ord(char)
    name = _CONTROL_NAMES.get(code)
    return f"U+{code:04X}" + (f" ({name})" if name else "")


class _Limit(Exception):
    """Composition stopped at a limit (depth or size), with where and why."""

    def __init__(self, mark: yaml.Mark, message: str):
        self.mark, self.message = mark, message


class _Loader(yaml.SafeLoader):
    """The safe loader, composing with a depth and a node count limit (no RecursionError)."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self.depth = 0
        self.nodes = 0

    def compose_node(self, parent, index):
        self.depth += 1
        self.nodes += 1
        if self.depth > MAX_DEPTH:
            raise _Limit(self.peek_event().start_mark, f"lists and mappings are nested more than {MAX_DEPTH} deep")
        if self.nodes > MAX_NODES:
            raise _Limit(self.peek_event().start_mark, f"the file has more than {MAX_NODES} values")
        try:
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


class _Walker:
    def __init__(self, loader: yaml.SafeLoader, file: str):
        self.loader = loader
        self.file = file
        self.lines: dict[KeyPath, int] = {}
        self.count = 0
        self.seen: set[int] = set()
        self.aliased = False

    def problem(self, node: yaml.Node, path: KeyPath, message: str) -> InputError:
        return InputError([Problem(self.file, node.start_mark.line + 1, format_path(path), message)])

    def walk(self, node: yaml.Node, path: KeyPath) -> Any:
        self.count += 1
        if id(node) in self.seen:
            self.aliased = True
        self.seen.add(id(node))
        if self.count > MAX_NODES:
            what = "alias expansion: the document expands to" if self.aliased else "the document has"
            raise self.problem(node, path[:1], f"{what} more than {MAX_NODES} values; refusing to read it ({LIMITS})")
        self.lines.setdefault(path, node.start_mark.line + 1)
        if not isinstance(node, yaml.ScalarNode) and node.tag not in _COLLECTION_TAGS:
            raise self.problem(node, path, f"unsupported YAML tag {shown(node.tag)}")
        if isinstance(node, yaml.MappingNode):
            return self.mapping(node, path)
        if isinstance(node, yaml.SequenceNode):
            return [self.walk(item, path + (i,)) for i, item in enumerate(node.value)]
        return self.scalar(node, path)

    def mapping(self, node: yaml.MappingNode, path: KeyPath) -> dict[str, Any]:
        written = {id(k) for k, _ in node.value if k.tag != _MERGE_TAG}
        try:
            self.loader.flatten_mapping(node)  # merged pairs first, then the written ones
        except yaml.constructor.ConstructorError as exc:
            raise self.problem(node, path, f"cannot merge: {exc.problem}") from None
        out: dict[str, Any] = {}
        from_text: set[str] = set()
        for key_node, value_node in node.value:
            key = self.key(key_node, path)
            if key in from_text and id(key_node) in written:
                raise self.problem(key_node, path + (key,), "this key is given twice")
            if key in out:  # a merged value, overridden by a later merge or the mapping's own key
                for p in [p for p in self.lines if p[: len(path) + 1] == path + (key,)]:
                    del self.lines[p]
            if id(key_node) in written:
                from_text.add(key)
            self.lines[path + (key,)] = key_node.start_mark.line + 1
            out[key] = self.walk(value_node, path + (key,))
        return out

    def key(self, node: yaml.Node, path: KeyPath) -> str:
        if not isinstance(node, yaml.ScalarNode):
            raise self.problem(node, path, "a key must be text, not a list or a mapping")
        key = self.scalar(node, path)
        if not isinstance(key, str):
            hint = " (YAML reads yes/no/on/off as true/false: quote the key)" if isinstance(key, bool) else ""
            raise self.problem(node, path, f"a key must be text, got {shown(key)}{hint}")
        return key

    def scalar(self, node: yaml.ScalarNode, path: KeyPath) -> Any:
        if node.tag in _NUMBER_TAGS and len(node.value) > MAX_NUMBER_CHARS:
            raise self.problem(
                node,
                path,
                f"a number of {len(node.value)} characters: numbers longer than {MAX_NUMBER_CHARS} are not read "
                "(write large or small numbers with an exponent, such as 1.5e30)",
            )
        try:
            value = self.loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise self.problem(node, path, f"unsupported YAML tag {shown(node.tag)} ({exc.problem})") from None
        except (ValueError, OverflowError):
            if node.tag == "tag:yaml.org,2002:timestamp":
                message = f"{shown(node.value)} is not a valid date (write YYYY-MM-DD, or quote it to keep it as text)"
            else:
                message = f"cannot read {shown(node.value)}"
            raise self.problem(node, path, message) from None
        if isinstance(value, str):
            problem = text_problem(value)
            if problem:
                raise self.problem(node, path, problem)
        return value


def read_bytes(path: str | Path) -> bytes:
    """The bytes of a regular file, at most MAX_BYTES (larger files, FIFOs, devices refused)."""
    file = str(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))  # a FIFO must not block
    except OSError as exc:
        raise InputError([Problem(file, None, "", f"cannot read the file ({exc.strerror})")]) from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise InputError([Problem(file, None, "", "is a folder, not a case file")])
        if not stat.S_ISREG(mode):
            raise InputError([Problem(file, None, "", "is not a regular file (a device, FIFO or socket); not read")])
        with os.fdopen(fd, "rb", closefd=False) as fh:
            data = fh.read(MAX_BYTES + 1)
    except OSError as exc:
        raise InputError([Problem(file, None, "", f"cannot read the file ({exc.strerror})")]) from None
    finally:
        os.close(fd)
    if len(data) > MAX_BYTES:
        raise InputError([Problem(file, None, "", f"the file is larger than {SIZE}; refusing to read it ({LIMITS})")])
    return data


def _decode(text: bytes, file: str) -> str:
    try:
        decoded = text.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = text[: exc.start].count(b"\n") + 1
        raise InputError([Problem(file, line, "", f"the file is not UTF-8 text (byte {exc.start})")]) from None
    bad = _CONTROL.search(decoded)
    if bad:
        line = decoded.count("\n", 0, bad.start()) + 1
        column = bad.start() - (decoded.rfind("\n", 0, bad.start()) + 1) + 1
        raise InputError(
            [
                Problem(
                    file,
                    line,
                    "",
                    f"column {column}: control character {_control_name(bad.group())} not allowed in a case file",
                )
            ]
        )
    return decoded


def _check_case_count(node: yaml.MappingNode, file: str) -> None:
    for key, value in node.value:
        if isinstance(key, yaml.ScalarNode) and key.value == "cases" and isinstance(value, yaml.SequenceNode):
            if len(value.value) > MAX_CASES:
                raise InputError(
                    [
                        Problem(
                            file,
                            key.start_mark.line + 1,
                            "cases",
                            f"{len(value.value)} cases: a file holds at most {MAX_CASES} "
                            "(a calculation sheet a checker can read); split them into several files",
                        )
                    ]
                )


def load(
    path: str | Path, text: bytes | None = None, *, top: str = "cases"
) -> tuple[dict[str, Any], dict[KeyPath, int]]:
    """Load a case file: its data (a mapping) and the line of each key path. ``top`` is the
    key the file is expected to hold, for the message on an empty file ("project" for a
    package.yaml)."""
    file = str(path)
    expected = f"a mapping with '{top}:'"
    if text is None:
        text = read_bytes(path)
    elif len(text) > MAX_BYTES:
        raise InputError([Problem(file, None, "", f"the file is larger than {SIZE} ({LIMITS})")])
    decoded = _decode(text, file)
    try:
        loader = _Loader(decoded)
    except yaml.YAMLError as exc:
        raise InputError([Problem(file, None, "", f"malformed YAML: {exc}")]) from None
    try:
        try:
            node = loader.get_single_node()
        except _Limit as exc:
            raise InputError(
                [Problem(file, exc.mark.line + 1, "", f"{exc.message}; refusing to read it ({LIMITS})")]
            ) from None
        except yaml.MarkedYAMLError as exc:
            mark = exc.problem_mark or exc.context_mark
            line = mark.line + 1 if mark else None
            what = exc.problem or str(exc)
            raise InputError([Problem(file, line, "", f"malformed YAML: {what}")]) from None
        except yaml.YAMLError as exc:
            raise InputError([Problem(file, None, "", f"malformed YAML: {exc}")]) from None
        if node is None:
            raise InputError([Problem(file, None, "", f"the file is empty: expected {expected}")])
        if not isinstance(node, yaml.MappingNode):
            raise InputError([Problem(file, node.start_mark.line + 1, "", f"the top level must be {expected}")])
        _check_case_count(node, file)
        walker = _Walker(loader, file)
        data = walker.walk(node, ())
        return data, walker.lines
    finally:
        loader.dispose()
