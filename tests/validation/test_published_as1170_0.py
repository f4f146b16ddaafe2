"""AS/NZS 1170.0 annual probability of exceedance for earthquake (Appendix F, Table F2)."""

from __future__ import annotations

import pytest

from actions_cli.errors import ProvisionLookupError
from actions_cli.provisions import as1170_0 as a0


@pytest.mark.parametrize(("il", "p"), [(1, 1 / 250), (2, 1 / 500), (3, 1 / 1000)])
def test_annual_probability_50_years(il, p):
    assert a0.earthquake_annual_probability(il) == pytest.approx(p, rel=1e-12)
    assert a0.earthquake_annual_probability(il, 50) == pytest.approx(p, rel=1e-12)


def test_il4_asks_for_annual_probability():
    with pytest.raises(ProvisionLookupError) as err:
        a0.earthquake_annual_probability(4)
    msg = str(err.value)
    assert "annual_probability" in msg
    assert "AS/NZS 1170.0 Appendix F, Table F2" in msg and "Table 3.3" not in msg
    assert "importance level 4" in msg


@pytest.mark.parametrize("life", [25, 100, 5])
def test_other_design_life_asks_for_annual_probability(life):
    with pytest.raises(ProvisionLookupError) as err:
        a0.earthquake_annual_probability(2, life)
    msg = str(err.value)
    assert "annual_probability" in msg and "Table F2" in msg and "50-year" in msg


@pytest.mark.parametrize("il", [0, 5, -1, "2", None, True])
def test_unknown_importance_level(il):
    with pytest.raises(ProvisionLookupError) as err:
        a0.earthquake_annual_probability(il)
    assert "importance level" in str(err.value)
