# yaml-language-server: $schema=../../schemas/pier-collision.schema.json
# A loaded forklift truck striking a 310UC118 warehouse column (fixed base, top held by the
# floor: a propped member) 0.75 m above the floor, about the column's minor axis.
#
# Section from its dimensions (d = 315, bf = 307, tf = 18.7, tw = 11.9, r1 = 16.5 mm, the
# OneSteel "Hot Rolled and Structural Steel Products" listing of the 310UC118); the area the
# sheet derives, 15 019 mm², agrees with the published gross area Ag = 15 000 mm² within 0.2 %.
#
# Truck: FL3 of EN 1991-1-1:2002 Table 6.5 — net weight 44 kN plus hoisting load 25 kN,
# W = 69 kN, m = 69 000 / 9.80665 = 7036 kg — at 10 km/h. Its equivalent crushing stiffness,
# 1 MN/m, is an ASSUMED value for this example (no code gives one): state your truck's.
# EN 1991-1-7:2006+A1:2014 Cl 4.4 (impact from forklift trucks) gives an equivalent static
# force F = 5W at 0.75 m above floor level; it is compared here as a user-stated load (check
# the clause and its National Annex in your copy of the standard; it is not built in).
#
# Hand calculation (E = 200 GPa, ρ = 7850 kg/m³, AS 4100-1998 Cl 2.2.4):
#   A  = 2·307·18.7 + 277.6·11.9 + 4·(1 − π/4)·16.5²                  = 15 019 mm²
#   Iy = (2·18.7·307³ + 277.6·11.9³)/12 + 4[I_r + A_r(5.95 + 3.686)²]  = 90.24 × 10⁶ mm⁴
#        (A_r = 58.43 mm², ȳ_r = 0.2234·16.5 = 3.686 mm, I_r = 0.0182·16.5⁴ − A_r ȳ_r² = 601.3 mm⁴)
#   μ  = 7850 · 0.015019                                               = 117.9 kg/m
#   K  = 12EI L³ / (a³ b² (4L − a)), L = 4, a = 0.75, b = 3.25 m
#      = 12 · 200e9 · 90.24e-6 · 64 / (0.4219 · 10.5625 · 15.25)       = 204.0 MN/m
#   Tm = 2π√(7036 / 1e6)                                               = 0.5270 s
#   EN Annex C: F = v√(km) = 2.778 · √(1e6 · 7036)                     = 233.0 kN
#   5W = 5 · 69 kN                                                     = 345 kN
#   base: the design force F at a = 0.75 m of a propped column (Roark Table 8.1, case 1c):
#   M1 = F a b (2L − a) / (2L²) = F · 0.75 · 3.25 · 7.25 / 32          = 0.5522 F
command: pier-collision
project:
  title: Warehouse column — forklift impact
cases:
  - name: FL3 forklift at 10 km/h on a 310UC118 column
    vehicle:
      mass: 7036 kg
      speed: 10 km/h
      stiffness: 1 MN/m                      # assumed (see above)
    pier:
      member:
        support: propped
        length: 4 m
        impact_at: 0.75 m
        section:
          shape: i-section
          depth: 315 mm
          flange_width: 307 mm
          flange_thickness: 18.7 mm
          web_thickness: 11.9 mm
          root_radius: 16.5 mm
          axis: minor
        material: steel
        effective_mass: both
      damping: 2 %
    code_loads:
      - name: EN 1991-1-7 Cl 4.4 forklift, F = 5W (W = 69 kN)
        force: 345 kN
        height: 0.75 m
        reference: EN 1991-1-7:2006+A1:2014 Cl 4.4 (user-stated)
    chart: {masses: [2.5 t, 5 t, 7.036 t, 10 t]}
    expect:
      section_area: 15019 mm^2 ± 0.01%
      section_second_moment: 90.24e6 mm^4 ± 0.05%
      mass_per_length: 117.90 kg/m ± 0.01%
      target_stiffness: 204.0 MN/m ± 0.05%
      vehicle_period: 0.5270 s ± 0.01%
      en_annex_c_force: 233.0 kN ± 0.01%
      # the column is stiff, so the 2DOF reaction is close to Annex C's rigid-structure force:
      # 233.0/345 = 0.675 (the sheet's 2DOF reaction, 235.6 kN, gives 0.683)
      "utilisation:en-1991-1-7-cl-4.4-forklift-f-5w-w-69-kn": 0.679 ± 1%
      max_moment: 129.4 kN*m ± 1%            # M1 = 0.5522 F: 128.7 (F = 233.0) to 130.1 (F = 235.6)
      base_moment: 129.4 kN*m ± 1%           # the largest moment is at the fixed base
      # the forklift load at its own 0.75 m on the same propped column: 0.5522 · 345 = 190.5 kN·m
      "code_load_base_moment:en-1991-1-7-cl-4.4-forklift-f-5w-w-69-kn": 190.5 kN*m ± 0.05%

