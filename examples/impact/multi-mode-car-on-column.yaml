# yaml-language-server: $schema=../../schemas/impact.schema.json
# A 1500 kg car strikes a car-park column at 4 m/s (14.4 km/h), 1.05 m above the floor. The
# column is a 4.2 m 310UC118 (OneSteel "Hot Rolled and Structural Steel Products", 3rd ed.,
# 2003, Table 16: Ix = 277 × 10⁶ mm⁴, Ag = 15000 mm²), fixed at its base and held laterally at
# the floor above (propped). The car's front is a contact spring of 1.5 MN/m with
# restitution 0.2; ζ = 2 % in every mode of the column.
#
# Independent check: a scipy solve_ivp (DOP853, rtol 1e-8) time integration of the full
# Hermite finite-element model with the bilinear hysteretic contact, tests/test_multimode.py
# (full_fe_reference), 12 and 24 elements, over 0.5 s:
#   peak contact force                        189.19 kN
#   largest reactions: base, floor above      174.90 kN, 17.73 kN
#   largest moment, at the base (x = 0)       132.46 kN·m
#   largest displacement at the impact point  0.7091 mm
command: impact
project:
  title: Car-park column — vehicle impact, multi-mode
  job: EX-IMPACT-11
  revision: A
cases:
  - name: 1500 kg car at 4 m/s on a 310UC118 column, multi-mode
    projectile:
      mass: 1500 kg
      velocity: 4 m/s
      restitution: 0.2
      stiffness: 1.5 MN/m
    target:
      member:
        support: propped
        length: 4.2 m
        impact_at: 1.05 m
        section:
          shape: properties
          second_moment: 277e6 mm^4
          area: 15000 mm^2
        material: steel
        analysis: multi-mode
      damping: 2 %
    expect:
      modal_contact_force: 189.19 kN ± 0.5%
      modal_support_reactions: [174.90 kN ± 1%, 17.73 kN ± 1%]
      modal_max_moment: 132.46 kN*m ± 0.5%
      modal_max_moment_at: 0 m ± 0.01 m
      modal_displacement: 0.7091 mm ± 0.5%
