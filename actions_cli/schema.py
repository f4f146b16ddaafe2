"""`actions schema`: the JSON Schema (2020-12) of a command's case files, for editors.

Generated from the pydantic validation models (:mod:`actions_cli.cases`), so it cannot drift
from what the tool accepts: every key with its description (the field's docstring), its unit
and range (quantities are strings such as "10 kg": :class:`~actions_cli.cases.base.
QuantitySchema`), its default (a quantity's in its display unit), the enums of fixed
choices, and the result keys an ``expect:`` block may name. Checks the schema cannot express
(either/or rules, dimensions, look-ups) are still made by the tool, with their line.

Works for every command of :data:`actions_cli.commands.MODULES`.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from actions_cli import commands, units
from actions_cli.cases.base import CaseFile, QuantitySchema, _annotation_model, describe

DIALECT = "https://json-schema.org/draft/2020-12/schema"


def models(model: type[BaseModel]) -> Iterator[type[BaseModel]]:
    """``model`` and every model its fields hold (through lists, tuples and Optional)."""
    seen: set[type] = set()
    todo = [model]
    while todo:
        current = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        yield current
        for field in current.model_fields.values():
            sub = _annotation_model(field.annotation)
            if sub is not None:
                todo.append(sub)


def quantity_spec(field) -> QuantitySchema | None:
    """The quantity metadata of a model field, or None if it is not a quantity."""
    return next((m for m in field.metadata if isinstance(m, QuantitySchema)), None)


def default_text(spec: QuantitySchema, value: float) -> str | float:
    """A quantity's default as a user writes it: "0 t" in its display unit; a ratio as a number."""
    kind = units.KINDS[spec.kind]
    if not kind.display:
        return value
    return f"{units.convert(value, kind.si, kind.display):g} {kind.display}"


def _describe_fields(schema: dict[str, Any], model: type[BaseModel]) -> None:
    """Each field's docstring, followed by what a quantity is, and a quantity's default as text."""
    for cls in models(model):
        definition = schema if cls is model else schema.get("$defs", {}).get(cls.__name__)
        if definition is None:
            continue
        for name, field in cls.model_fields.items():
            prop = definition.get("properties", {}).get(field.alias or name)
            if prop is None:
                continue
            spec = quantity_spec(field)
            if spec is not None:
                text = spec.json_schema()["description"]
                prop["description"] = f"{field.description.rstrip('.')}: {text}" if field.description else text
                if isinstance(prop.get("default"), (int, float)):
                    prop["default"] = default_text(spec, prop["default"])


def _expect_schema(definition: commands.Command) -> dict[str, Any]:
    """An ``expect:`` block: result keys of the command (per-item keys by their prefix)."""
    names: list[dict[str, Any]] = [{"enum": sorted(definition.result_keys)}]
    if definition.result_key_prefixes:  # "code_load" names code_load:<id>; "name@" (with its separator) name@<id>
        import re

        forms = [
            re.escape(p) if p and not (p[-1].isalnum() or p[-1] == "_") else re.escape(p) + ":"
            for p in sorted(definition.result_key_prefixes)
        ]
        names.append({"pattern": f"^({'|'.join(forms)}).+$"})
    value = {
        "anyOf": [
            {"type": "string", "examples": ["4.08 kN ± 1%", "1.818 m/s ± 0.01 m/s", "II"]},
            {"type": "number"},
            {"type": "array", "items": {"type": ["string", "number"]}, "minItems": 1},
        ]
    }
    return {
        "type": "object",
        "description": "Expected results, checked by `actions check`: a value with a tolerance "
        "('4.08 kN ± 1%', '1.818 m/s ± 0.01 m/s'; without one, 0.1 %), a number for a dimensionless "
        "result, text for a text result, a list for a list result.",
        "propertyNames": {"anyOf": names},
        "additionalProperties": value,
    }


def case_file_schema(command: str) -> dict[str, Any]:
    """The JSON Schema of the case files of ``command`` (one of commands.MODULES)."""
    definition = commands.load(command)
    model = CaseFile[definition.case_model]  # type: ignore[name-defined]
    describe(model)
    schema = model.model_json_schema(mode="validation")
    _describe_fields(schema, model)
    schema["properties"]["command"] = {
        "description": f"The command the file is for: `actions {command}` (optional when the "
        "command is given on the command line; required by `actions check`).",
        "enum": [command],
    }
    case = schema["$defs"][definition.case_model.__name__]
    case["properties"]["expect"] = _expect_schema(definition)
    title = f"actions {command} case file"
    return {"$schema": DIALECT, "title": title, **{k: v for k, v in schema.items() if k != "title"}}


def dumps(schema: dict[str, Any]) -> str:
    """The schema as the committed files hold it: indented JSON, keys in order, a final newline."""
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def file_name(command: str) -> str:
    """The schema file of a command: ``<command>.schema.json``."""
    return f"{command}.schema.json"


def write(commands_: list[str], out: Path, *, folder: bool) -> list[Path]:
    """Write the schemas of ``commands_``: one ``<command>.schema.json`` each into the folder
    ``out`` (``folder``), or the one schema to the file ``out``; all or none
    (:mod:`actions_cli.report.writer`). Returns the paths written."""
    from actions_cli.report import writer

    names = [file_name(c) for c in commands_] if folder else [out.name]
    target = out if folder else out.parent
    with writer.transaction(target, []) as tx:  # the folder and the targets checked before any schema is made
        for name in names:
            writer.refuse_special(target / name)
        for name, command in zip(names, commands_, strict=True):
            tx.add(name, dumps(case_file_schema(command)))
        return tx.commit()
