"""The `actions impact` case: a projectile striking a target (README, "Case files", `impact`)."""

from __future__ import annotations

from itertools import pairwise
from typing import Any, ClassVar, Literal

from pydantic import ConfigDict, Field, model_validator

from actions_cli.cases.base import DAMPING_USUAL, CaseBase, OneOf, Strict, quantity
from actions_cli.cases.member import Member

Mass = quantity("mass", gt=0)
OptMass = quantity("mass", gt=0, optional=True)
Ratio01 = quantity("ratio", ge=0, le=1)
OptVelocity = quantity("velocity", gt=0, optional=True)
OptLength = quantity("length", gt=0, optional=True)
OptStiffness = quantity("stiffness", gt=0, optional=True)
OptPeriod = quantity("period", gt=0, optional=True)
Damping = quantity("ratio", ge=0, lt=1, usual=DAMPING_USUAL)
Displacement = quantity("displacement", ge=0)
DESIGN_MODELS = ("envelope", "simplified", "time-history")
DesignModel = Literal[DESIGN_MODELS]
"""Which model's values are the design values: the envelope of the models run (default), the
paper's simplified model, or the two-degree-of-freedom time history."""
Force = quantity("force", ge=0)


class Projectile(Strict):
    """The impacting object: mass, speed (or drop height), restitution, optional softness."""

    mass: Mass
    """Projectile mass m."""
    velocity: OptVelocity = None
    """Impact velocity V0 (or give drop_height)."""
    drop_height: OptLength = None
    """Drop height h: V0 = √(2 g h) (or give velocity)."""
    restitution: Ratio01
    """Coefficient of restitution ν, 0 (plastic) to 1 (elastic rebound)."""
    stiffness: OptStiffness = None
    """Contact stiffness k of a soft projectile (or give period; neither: a hard projectile, paper Section 4)."""
    period: OptPeriod = None
    """Period Tm = 2π√(m/k) of a soft projectile (or give stiffness)."""
    direction: Literal["horizontal", "downward"] | None = None
    """Direction of the projectile's motion: horizontal, or downward (its weight m·g then acts in every phase
    of the time history); default downward when drop_height is given, else horizontal."""

    RULES = (OneOf(("velocity", "drop_height"), required=True), OneOf(("stiffness", "period")))

    @property
    def is_soft(self) -> bool:
        return self.stiffness is not None or self.period is not None

    @property
    def is_downward(self) -> bool:
        """The projectile moves downward: given so, or by default when it falls from a drop height."""
        if self.direction is not None:
            return self.direction == "downward"
        return self.drop_height is not None


class Target(Strict):
    """The struck structure as a lumped mass on a spring, optionally with a backbone curve, or
    a ``member`` (a beam, canopy or column) from which its mass and stiffness follow."""

    mass: OptMass = None
    """Effective mass M of the target at the point struck (or give member)."""
    period: OptPeriod = None
    """Natural period T of the target (or give stiffness)."""
    stiffness: OptStiffness = None
    """Stiffness K of the target (or give period)."""
    damping: Damping = 0.05
    """Damping ratio ζ of the target's support (used by the time history); default 5 %."""
    capacity: list[tuple[Displacement, Force]] | None = Field(default=None, min_length=2)
    """Optional force–displacement backbone [[Δ, F], ...] from [0 mm, 0 kN], increasing (period or
    stiffness may then be left out)."""
    member: Member | None = None
    """The struck member (beam, canopy, column) from which M and K follow (instead of mass and stiffness)."""
    lever_arm: OptLength = None
    """A lumped target: height of the impact above its base, for the base shear and moment F·h (optional)."""

    RULES = (
        OneOf(("mass", "member"), required=True),
        OneOf(("period", "stiffness"), required=True, unless=("capacity", "member")),
    )

    @model_validator(mode="after")
    def _member_alone(self):
        if self.member is not None:
            extra = [n for n in ("period", "stiffness", "capacity", "lever_arm") if getattr(self, n) is not None]
            if extra:
                names = ", ".join(repr(n) for n in extra)
                raise ValueError(f"a 'member' gives the target's mass, stiffness and geometry: drop {names}")
        return self

    @model_validator(mode="after")
    def _stiffness_and_curve(self):
        if self.capacity is not None:
            d = [p[0] for p in self.capacity]
            f = [p[1] for p in self.capacity]
            if d[0] != 0 or f[0] != 0:
                raise ValueError("capacity must start at [0 mm, 0 kN]")
            if any(b <= a for a, b in pairwise(d)):
                raise ValueError("capacity displacements must increase from point to point")
            if any(b < a for a, b in pairwise(f)):
                raise ValueError("capacity forces must not decrease (a softening branch is not supported)")
            if f[1] <= 0:
                raise ValueError("capacity's first segment must carry force (its second point has zero force)")
        return self


class TimeHistoryOptions(Strict):
    """Options of the two-degree-of-freedom time history (rigid or hysteretic contact)."""

    duration: quantity("duration", gt=0, optional=True) = None  # type: ignore[valid-type]
    """Length of the time history (default: until the motion after the last impact has peaked both ways)."""


class PeriodRange(Strict):
    """A range of target periods: ``{from: 0.02 s, to: 2 s, count: 40, spacing: log}``."""

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    start: quantity("period", gt=0) = Field(alias="from")  # type: ignore[valid-type]
    """First target period of the range."""
    stop: quantity("period", gt=0) = Field(alias="to")  # type: ignore[valid-type]
    """Last target period of the range."""
    count: int = Field(default=40, ge=2, le=2000)
    """Number of periods in the range (2 to 2000); default 40."""
    spacing: Literal["linear", "log"] = "log"
    """Spacing of the periods: log (default) or linear."""

    @model_validator(mode="after")
    def _ordered(self):
        if not self.stop > self.start:
            raise ValueError("'to' must be greater than 'from'")
        return self


class Sweep(Strict):
    """A design-chart sweep of the 2DOF model (paper Figures 12, 14 and 15)."""

    target_period: PeriodRange
    """The target periods swept: {from, to, count, spacing}."""
    projectile_period: list[quantity("period", gt=0)] | None = Field(  # type: ignore[valid-type]
        default=None, min_length=1, max_length=12
    )
    """Projectile periods Tm, one curve each (or projectile_stiffness; neither: the case's projectile)."""
    projectile_stiffness: list[quantity("stiffness", gt=0)] | None = Field(  # type: ignore[valid-type]
        default=None, min_length=1, max_length=12
    )
    """Projectile stiffnesses k, one curve each (or projectile_period)."""

    RULES = (OneOf(("projectile_period", "projectile_stiffness")),)


class ImpactCase(CaseBase):
    """One impact load case."""

    STARTER: ClassVar[dict[str, Any]] = {
        "projectile": {"mass": "10 kg", "velocity": "10 m/s", "restitution": 1.0},
        "target": {"mass": "100 kg", "period": "0.28 s", "damping": "5 %"},
    }

    projectile: Projectile
    """The impacting object."""
    target: Target
    """The struck structure: a lumped mass on a spring."""
    time_history: TimeHistoryOptions = Field(default_factory=TimeHistoryOptions)
    """Options of the two-degree-of-freedom time history."""
    sweep: Sweep | None = None
    """Optional design-chart sweep (paper Figures 12, 14, 15) with a CSV of its points."""
    design_model: DesignModel = "envelope"
    """Which model gives the design values: envelope (default), simplified or time-history."""

    @model_validator(mode="after")
    def _sweep_needs_softness(self):
        s = self.sweep
        if (
            s is not None
            and s.projectile_period is None
            and s.projectile_stiffness is None
            and not self.projectile.is_soft
        ):
            raise ValueError(
                "a sweep needs projectile periods or stiffnesses: give "
                "'sweep.projectile_period' or a soft projectile (stiffness or period)"
            )
        return self

    @model_validator(mode="after")
    def _multi_mode_needs_softness(self):
        member = self.target.member
        if member is not None and member.analysis == "multi-mode" and not self.projectile.is_soft:
            raise ValueError(
                "target.member.analysis: a multi-mode analysis needs a soft projectile: with rigid contact a "
                "projectile on a continuous member has no finite answer (the contact force is an impulse and "
                "the member's response does not converge as modes are added); give the projectile's contact "
                "'stiffness' or 'period', or use 'analysis: single-mode'"
            )
        return self
