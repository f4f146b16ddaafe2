# yaml-language-server: $schema=../../schemas/impact.schema.json
# A 20 kg soft projectile (contact stiffness 500 kN/m, elastic rebound ν = 1) strikes the
# midspan of a 6 m simply supported steel beam at 10 m/s: I = 86.4 × 10⁶ mm⁴, A = 5210 mm²,
# E = 200 GPa, ρ = 7850 kg/m³, ζ = 2 % in every mode. The member is analysed with its modes
# (analysis: multi-mode); the single-mode equivalent static sheet is run as well.
#
# Independent check: a scipy solve_ivp (DOP853, rtol 1e-8) time integration of the full
# Hermite finite-element model (every degree of freedom, modal damping ζ in all its modes),
# written in tests/test_multimode.py (full_fe_reference), 12 and 24 elements:
#   peak contact force                        29.640 kN      (both meshes)
#   largest support reactions                 29.028 / 29.024 kN each
#   largest moment, at midspan (x = 3 m)      59.585 / 59.581 kN·m
#   largest displacement under the load       12.115 mm
# Single-mode values for comparison: the equivalent static reactions F/2 = 54.38/2 = 27.19 kN
# (7 % low: the design takes the multi-mode reactions) and moment FL/4 = 81.57 kN·m (37 % high:
# the design keeps it, being the larger).
command: impact
project:
  title: Beam struck by a soft projectile — multi-mode
  job: EX-IMPACT-9
  revision: A
cases:
  - name: 20 kg soft projectile at midspan of a 6 m beam, multi-mode
    projectile:
      mass: 20 kg
      velocity: 10 m/s
      restitution: 1
      stiffness: 500 kN/m
    target:
      member:
        support: simply-supported
        length: 6 m
        impact_at: 3 m
        section:
          shape: properties
          second_moment: 86.4e6 mm^4
          area: 5210 mm^2
        material: steel
        effective_mass: modal
        analysis: multi-mode
      damping: 2 %
    expect:
      modal_contact_force: 29.64 kN ± 0.5%
      modal_support_reactions: [29.03 kN ± 1%, 29.03 kN ± 1%]
      modal_max_moment: 59.58 kN*m ± 0.5%
      modal_max_moment_at: 3 m ± 0.01%
      modal_displacement: 12.115 mm ± 0.5%
      support_reactions: [29.03 kN ± 1%, 29.03 kN ± 1%]
      max_moment: 81.57 kN*m ± 0.1%
