"""actions-cli: seismic, impact and pier-collision actions from the unified A–V–D model.

The Python API (:mod:`actions_cli.api`): ``from actions_cli import impact`` (or ``seismic``,
``pier_collision``, ``spectrum``), then ``impact.solve({...})`` or ``impact.sheet({...})``.
The commands are loaded on first use, so that ``import actions_cli`` stays cheap.
"""

__version__ = "0.1.0"

_API = ("impact", "seismic", "pier_collision", "spectrum", "Sheet", "Command", "InputError", "CalculationError")


def __getattr__(name: str):
    if name in _API:
        from actions_cli import api

        return getattr(api, name)
    raise AttributeError(f"module 'actions_cli' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_API])
