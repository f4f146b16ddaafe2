"""AS 3600:2018 Concrete structures — the density and elastic modulus a member target of
concrete takes: Cl 3.1.3 (density of normal-weight concrete, 2400 kg/m³) and Table 3.1.2
(mean modulus of elasticity E_cj for the standard strength grades f'c, computed by the
standard with ρ = 2400 kg/m³).

Values checked against secondary public sources (the standard itself was not available).
Another strength than a tabulated grade is not interpolated: the user states E.
"""

from __future__ import annotations

from actions_cli.citations import AS3600, Ref
from actions_cli.errors import ProvisionLookupError
from actions_cli.formula import formula
from actions_cli.provisions import as4100

DENSITY = 2400.0
"""Density of normal-weight plain concrete (AS 3600:2018 Cl 3.1.3), kg/m³."""
DENSITY_REFERENCE = Ref(AS3600, "Cl 3.1.3")

TABLE_3_1_2 = {
    20e6: 24.0e9,
    25e6: 26.7e9,
    32e6: 30.1e9,
    40e6: 32.8e9,
    50e6: 34.8e9,
    65e6: 37.4e9,
    80e6: 39.6e9,
    100e6: 42.2e9,
}
"""AS 3600:2018 Table 3.1.2: characteristic compressive strength f'c (Pa) → E_cj (Pa). Medium."""
TABLE_REFERENCE = Ref(AS3600, "Table 3.1.2")


def elastic_modulus(grade: float) -> float:
    """E_cj (Pa) of the strength grade f'c (Pa), AS 3600:2018 Table 3.1.2."""
    for fc, E in TABLE_3_1_2.items():
        if abs(grade - fc) <= 1e-6 * fc:
            return E
    grades = ", ".join(f"{fc / 1e6:g}" for fc in TABLE_3_1_2)
    raise ProvisionLookupError(
        f"AS 3600:2018 Table 3.1.2 has no grade f'c = {grade / 1e6:g} MPa (grades: {grades} MPa): "
        "give 'elastic_modulus' instead"
    )


STEEL_DENSITY = as4100.DENSITY
"""Density of the reinforcing steel displacing concrete, kg/m³ (AS 4100:2020; the value of AS 4100-1998 Cl 2.2.4)."""


@formula(
    ref="Density of reinforced concrete: the bars displace their own volume of concrete",
    latex=r"\rho = \rho_c + m_s\left(1 - \frac{\rho_c}{\rho_s}\right)",
    subst=r"<rho_c> + <m_s> \left(1 - \frac{<rho_c>}{<rho_s>}\right)",
    units={"rho_c": "kg/m^3", "m_s": "kg/m^3", "rho_s": "kg/m^3"},
    result_unit="kg/m^3",
)
def reinforced_density(rho_c, m_s, rho_s):
    """Density of concrete ρ_c holding m_s kg of steel (density ρ_s) per m³ of member."""
    return rho_c + m_s * (1.0 - rho_c / rho_s)
