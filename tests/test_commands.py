"""The command declarations (actions_cli.commands.Command) and the one list of commands
(actions_cli.registry): everything that names the commands follows from them."""

from __future__ import annotations

from pathlib import Path

import pytest

from actions_cli import commands, registry
from actions_cli.citations import PAPER, documents_of, registered
from actions_cli.cases.base import COMMANDS
from actions_cli.cli import app

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.parametrize("entry", registry.ENTRIES, ids=[e.name for e in registry.ENTRIES])
def test_each_entry_declares_its_command(entry):
    command = commands.load(entry.name)
    assert isinstance(command, commands.Command)
    assert command.name == entry.name == command.scope.command
    assert set(command.summary_keys) <= set(command.results)
    assert set(command.scope.design_actions) <= set(command.results)
    assert command.scope.governing_key is None or command.scope.governing_key in command.results
    assert command.references and command.references[0] is PAPER
    assert all(d in registered() for d in command.references)


def test_the_registries_are_generated_from_the_list():
    names = [e.name for e in registry.ENTRIES]
    assert list(COMMANDS) == names == list(commands.MODULES)
    registered = [c.name for c in app.registered_commands]
    assert registered[: len(names)] == names
    assert [c.help for c in app.registered_commands[: len(names)]] == [e.help for e in registry.ENTRIES]


@pytest.mark.slow
def test_every_document_an_example_cites_is_declared_by_its_command():
    from conftest import computed

    from actions_cli.discovery import discover
    from actions_cli.report.document import citations

    files, _ = discover([EXAMPLES])
    for path in files:
        loaded, sheets = computed(path)
        declared = set(loaded.definition.references)
        for sheet in sheets:
            cited = documents_of(citations(sheet))
            assert cited <= declared, f"{path.name}: {sorted(d.key for d in cited - declared)} not in its REFS"
