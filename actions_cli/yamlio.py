"""Read a case file safely and remember the line of every key.

PyYAML's safe composer builds the node tree (no Python tags can be constructed); this module
walks it to plain Python data while recording, for every key path such as
``("cases", 0, "projectile", "mass")``, the line it stands on, so validation messages can
say ``FILE:LINE: cases[0].projectile.mass: ...``. Duplicate keys, alias bombs, non-UTF-8
bytes, empty files and a top level that is not a mapping are reported as input problems.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from actions_cli.errors import InputError, Problem

MAX_NODES = 100_000  # far beyond any real case file; stops "billion laughs" alias expansion
MAX_BYTES = 5_000_000

KeyPath = tuple  # of str keys and int indices
_COLLECTION_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


def format_path(path: KeyPath) -> str:
    """``("cases", 0, "projectile", "mass")`` → ``cases[0].projectile.mass``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


class _Walker:
    def __init__(self, loader: yaml.SafeLoader, file: str):
        self.loader = loader
        self.file = file
        self.lines: dict[KeyPath, int] = {}
        self.count = 0

    def problem(self, node: yaml.Node, path: KeyPath, message: str) -> InputError:
        return InputError([Problem(self.file, node.start_mark.line + 1, format_path(path), message)])

    def walk(self, node: yaml.Node, path: KeyPath) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise self.problem(
                node,
                path[:1],
                f"the document expands to more than {MAX_NODES} values (an alias expansion?); refusing to read it",
            )
        self.lines.setdefault(path, node.start_mark.line + 1)
        if not isinstance(node, yaml.ScalarNode) and node.tag not in _COLLECTION_TAGS:
            raise self.problem(node, path, f"unsupported YAML tag {node.tag!r}")
        if isinstance(node, yaml.MappingNode):
            self.loader.flatten_mapping(node)
            out: dict[Any, Any] = {}
            for key_node, value_node in node.value:
                key = self.scalar(key_node, path)
                if not isinstance(key, (str, int)) or isinstance(key, bool):
                    raise self.problem(key_node, path, f"a key must be text, got {key!r}")
                if key in out:
                    raise self.problem(key_node, path + (key,), "this key is given twice")
                self.lines[path + (key,)] = key_node.start_mark.line + 1
                out[key] = self.walk(value_node, path + (key,))
            return out
        if isinstance(node, yaml.SequenceNode):
            return [self.walk(item, path + (i,)) for i, item in enumerate(node.value)]
        return self.scalar(node, path)

    def scalar(self, node: yaml.Node, path: KeyPath) -> Any:
        if not isinstance(node, yaml.ScalarNode):
            raise self.problem(node, path, "a key must be a plain value")
        try:
            return self.loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise self.problem(node, path, f"unsupported YAML tag {node.tag!r} ({exc.problem})") from None


def load(path: str | Path, text: bytes | None = None) -> tuple[dict[str, Any], dict[KeyPath, int]]:
    """Load a case file: its data (a mapping) and the line of each key path."""
    file = str(path)
    if text is None:
        try:
            text = Path(path).read_bytes()
        except OSError as exc:
            raise InputError([Problem(file, None, "", f"cannot read the file ({exc.strerror})")]) from None
    if len(text) > MAX_BYTES:
        raise InputError([Problem(file, None, "", f"the file is larger than {MAX_BYTES} bytes")])
    try:
        decoded = text.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = text[: exc.start].count(b"\n") + 1
        raise InputError([Problem(file, line, "", f"the file is not UTF-8 text (byte {exc.start})")]) from None
    loader = yaml.SafeLoader(decoded)
    try:
        try:
            node = loader.get_single_node()
        except yaml.MarkedYAMLError as exc:
            mark = exc.problem_mark or exc.context_mark
            line = mark.line + 1 if mark else None
            what = exc.problem or str(exc)
            raise InputError([Problem(file, line, "", f"malformed YAML: {what}")]) from None
        except yaml.YAMLError as exc:
            raise InputError([Problem(file, None, "", f"malformed YAML: {exc}")]) from None
        if node is None:
            raise InputError([Problem(file, None, "", "the file is empty: expected a mapping with 'cases:'")])
        if not isinstance(node, yaml.MappingNode):
            raise InputError(
                [Problem(file, node.start_mark.line + 1, "", "the top level must be a mapping with 'cases:'")]
            )
        walker = _Walker(loader, file)
        data = walker.walk(node, ())
        return data, walker.lines
    finally:
        loader.dispose()
