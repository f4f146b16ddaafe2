"""Ties are not warnings: two models within round-off of each other are equal.

A hard projectile with m ≪ M and ν = 1 gives the Section 4 numbers exactly in the rigid-contact
time history, up to round-off; a fixed-ended member struck at midspan has three equal largest
moments, F·L/8 at both supports and under the load.
"""

from __future__ import annotations

import pytest

from actions_cli.commands import design_value
from actions_cli.commands.design_value import ModelValue
from actions_cli.mechanics import beams
from actions_cli.sheet import CaseSheet

PAPER = ModelValue("simplified", "Section 4 hard model", "F_h", 4079.9904592)
HISTORY = ModelValue("time-history", "rigid-contact limit (2DOF)", "F_{TH}", 4079.9904592 * (1 + 3e-15))


def test_a_round_off_tie_is_governed_by_the_paper_model_without_a_warning():
    chosen, above = design_value.choose([PAPER, HISTORY], "envelope")
    assert chosen is PAPER and above == []
    sheet = CaseSheet("c", "impact")
    design_value.record_choice(sheet, [PAPER, HISTORY], chosen, "envelope", title="Design reaction force")
    design_value.warn_if_paper_model_below(sheet, PAPER, chosen, "why.")
    design_value.warn_if_paper_model_below(sheet, PAPER, HISTORY, "why.")
    assert sheet.warnings == []


def test_a_chosen_model_tied_with_another_is_not_warned_below_it():
    sheet = CaseSheet("c", "impact")
    chosen, above = design_value.choose([PAPER, HISTORY], "simplified")
    assert above == []
    design_value.record_choice(sheet, [PAPER, HISTORY], chosen, "simplified", title="Design reaction force")
    assert sheet.warnings == []


def test_a_real_difference_still_governs_and_warns():
    higher = ModelValue("time-history", "time history (2DOF)", "F_{TH}", PAPER.force * 1.001)
    chosen, _ = design_value.choose([PAPER, higher], "envelope")
    assert chosen is higher
    sheet = CaseSheet("c", "impact")
    design_value.warn_if_paper_model_below(sheet, PAPER, chosen, "why.")
    assert len(sheet.warnings) == 1 and "ratio 0.999" in sheet.warnings[0]


def test_a_fixed_ended_member_struck_at_midspan_reports_every_position_of_its_largest_moment():
    F, L = 100e3, 6.0
    effects = beams.point_load_effects("fixed-fixed", F, L, L / 2)
    assert effects.max_moment == pytest.approx(F * L / 8, rel=1e-12)  # Roark Table 8.1, case 1d
    assert effects.max_moment_positions == pytest.approx((0.0, 3.0, 6.0))
    assert effects.max_moment_at == 0.0
    off = beams.point_load_effects("fixed-fixed", F, L, 2.0)
    assert off.max_moment_positions == (off.max_moment_at,)
