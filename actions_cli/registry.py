"""The list of calculation commands: one line each.

Everything that names the commands is generated from :data:`ENTRIES`: the CLI's
subcommands and their help, ``actions schema`` and ``actions new``, the ``command:`` key of a
case file (:data:`actions_cli.cases.base.COMMANDS`), :data:`actions_cli.commands.MODULES` and
the scope of each sheet. Adding a command is its package under ``actions_cli/commands/`` with
its declaration (a :class:`actions_cli.commands.Command` named ``COMMAND`` in the module named
here) plus one line below.

This module imports nothing, so that ``actions --help`` does not load the commands.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Entry:
    """A command as the CLI lists it before importing it."""

    name: str  # the subcommand and the case file's ``command:``
    module: str  # the module whose ``COMMAND`` declares it
    help: str  # one line, the CLI's help


ENTRIES: tuple[Entry, ...] = (
    Entry(
        "impact",
        "actions_cli.commands.impact.command",
        "Projectile or falling-object impact on a target (paper Sections 4–5).",
    ),
    Entry(
        "seismic",
        "actions_cli.commands.seismic.command",
        "Earthquake actions to AS 1170.4-2007: spectra, A–V–D model, equivalent static analysis.",
    ),
    Entry(
        "pier-collision",
        "actions_cli.commands.pier_collision.command",
        "Vehicle collision with a bridge pier, from first principles, against code loads.",
    ),
    Entry(
        "spectrum",
        "actions_cli.commands.spectrum.command",
        "Response spectra of ground records and pulses in four formats, with the tri-linear A–V–D fit "
        "(paper Section 3).",
    ),
)

NAMES: tuple[str, ...] = tuple(e.name for e in ENTRIES)
"""The command names, in the order the CLI lists them."""
