# yaml-language-server: $schema=../../schemas/seismic.schema.json
# A building in Wellington on site class IV, TS 1170.5:2025, annual probability of exceedance
# 1/500, T1 = 1.5 s, with a 10 t vehicle striking it at 5 m/s: the unified view (one action
# diagram for the earthquake and the impact). Site parameters: Standards New Zealand
# TS 1170.5:2025 Table 3.1, as published by GNS Science.
#
# Hand calculation (g = 9.80665 m/s²):
#   Table 3.1, Wellington, 1/500, class IV: PGA = 0.77 g, Sa,s = 1.71 g, Tc = 0.66 s, Td = 2.6 s
#   Amax  = Sa,s = 1.71 g;  T_c1 = Tc = 0.66 s;  T_c2 = Td = 2.6 s
#   Vmax  = Sa,s·g·Tc/2π = 1.71 × 9.80665 × 0.66/2π = 1761.49 mm/s
#   Dmax  : none (beyond Td, RSD grows as T^0.5)
#   T1    = 1.5 s: Tc ≤ T1 < Td → Sa = 1.71 × 0.66/1.5 = 0.7524 g
#   RSV   = 1.5/2π × 0.7524 × 9.80665 = 1761.49 mm/s (= Vmax);  RSD = (1.5/2π)² × 7.37852 = 420.53 mm
#   Elastic seismic force F_e = Wt·Sa/g = 20 000 × 0.7524 = 15 048 kN (no equivalent static method)
#   Impact: M = 20 000 kN/g = 2 039 432 kg; V = 10 000 × 5/(10 000 + 2 039 432) = 0.024397 m/s;
#           hard projectile A = 2π/T·V, F = M·A = 2 039 432 × 2π/1.5 × 0.024397 = 208.4 kN
#   Governing: max(15 048 kN, 208.4 kN) → earthquake
command: seismic
project:
  title: Wellington building — TS 1170.5 site spectrum and an impact
  job: EX-SEISMIC-TS1
cases:
  - name: Wellington, site class IV, 1/500
    code: ts1170.5
    site:
      location: Wellington
      site_class: IV
    annual_probability: 1/500
    structure:
      period: 1.5 s
      seismic_weight: 20000 kN
    impact:
      projectile: {mass: 10 t, velocity: 5 m/s, restitution: 0}
    expect:
      peak_ground_acceleration: 0.77 g0 ± 0.1%
      max_acceleration: 1.71 g0 ± 0.1%
      max_velocity: 1761.49 mm/s ± 0.1%
      corner_period_1: 0.66 s ± 0.1%
      corner_period_2: 2.6 s ± 0.1%
      spectral_acceleration: 0.7524 g0 ± 0.1%
      spectral_velocity: 1761.49 mm/s ± 0.1%
      spectral_displacement: 420.53 mm ± 0.1%
      impact_reaction_force: 208.4 kN ± 0.5%
      governing_action: earthquake
