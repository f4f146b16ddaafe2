"""AS 4100:2020 Steel structures — the properties of steels: the elastic modulus and density a
member target of steel takes unless its material states others. The values are those of
AS 4100-1998 Cl 2.2.4, which the 2020 edition keeps (E = 200 GPa, ρ = 7850 kg/m³); the 2020
clause number is not cited, as it was not confirmed.
"""

from __future__ import annotations
from actions_cli.citations import AS4100, Ref


ELASTIC_MODULUS = 200e9
"""E = 200 × 10³ MPa (AS 4100-1998 Cl 2.2.4, kept in AS 4100:2020), in Pa."""
DENSITY = 7850.0
"""ρ = 7850 kg/m³ (AS 4100-1998 Cl 2.2.4, kept in AS 4100:2020)."""
REFERENCE = Ref(AS4100, "properties of steels (the values of AS 4100-1998 Cl 2.2.4)")
