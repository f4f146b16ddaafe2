# yaml-language-server: $schema=../../schemas/seismic.schema.json
# Three-storey concrete frame on ground type C, EN 1998-1:2004 Type 1 spectrum, agR = 0.25 g,
# importance class III (γI = 1.2), 5 % damping, behaviour factor q = 3.9; lateral force method.
# The NDPs (S, TB, TC, TD, β) are the recommended values: a National Annex may replace them.
#
# Hand calculation (g = 9.80665 m/s²):
#   ag    = γI·agR = 1.2 × 0.25 g = 0.30 g                              (Cl 3.2.1(3))
#   Table 3.2, type C: S = 1.15, TB = 0.20 s, TC = 0.6 s, TD = 2.0 s (recommended values)
#   η     = √(10/(5 + 5)) = 1.0                                          (Eq. 3.6)
#   PGA   = Se(0) = ag·S = 0.30 × 1.15 = 0.345 g
#   Amax  = 2.5·ag·S·η = 2.5 × 0.345 = 0.8625 g                          (Eq. 3.3)
#   Vmax  = Amax·TC/2π = 0.8625 × 9.80665 × 0.6/2π = 0.80770 m/s
#   Dmax  = Vmax·TD/2π = 0.80770 × 2.0/2π = 257.10 mm
#   T1    = 0.9 s (given): TC < T1 ≤ TD → Se = 0.8625 × 0.6/0.9 = 0.5750 g   (Eq. 3.4)
#   RSV   = T/2π·Se = 0.9/2π × 0.575 × 9.80665 = 0.80770 m/s (= Vmax: velocity branch)
#   RSD   = (T/2π)²·Se = 0.0205175 × 5.63882 = 115.69 mm
#   Sd    = ag·S·(2.5/q)·TC/T = 0.345 × 2.5/3.9 × 0.6/0.9 = 0.147436 g ≥ β·ag = 0.06 g  (Eq. 3.15)
#   λ     = 0.85 (T1 = 0.9 ≤ 2·TC = 1.2 s, three storeys)                (Cl 4.3.3.2.2(1))
#   Fb/W  = Sd·λ/g = 0.147436 × 0.85 = 0.125321
#   Fb    = 0.125321 × (4000 + 4000 + 3000) kN = 1378.53 kN              (Eq. 4.5)
#   Fi    = Fb·zi·Wi/Σ zj·Wj, Σ = 3.5×4000 + 7×4000 + 10.5×3000 = 73 500 kN·m  (Eq. 4.11)
#         = 262.58, 525.15, 590.80 kN
command: seismic
project:
  title: Three-storey frame — EN 1998-1 Type 1, ground type C
  job: EX-SEISMIC-EN1
cases:
  - name: EN 1998-1 Type 1, ground type C, q = 3.9
    code: en1998-1
    site:
      ground_type: C
      reference_pga: 0.25 g0
      spectrum_type: 1
    importance_factor: 1.2
    structure:
      period: 0.9 s
      behaviour_factor: 3.9
      levels:
        - {height: 3.5 m, weight: 4000 kN}
        - {height: 7.0 m, weight: 4000 kN}
        - {height: 10.5 m, weight: 3000 kN}
    expect:
      peak_ground_acceleration: 0.345 g0 ± 0.1%
      max_acceleration: 0.8625 g0 ± 0.1%
      max_velocity: 807.70 mm/s ± 0.1%
      max_displacement: 257.10 mm ± 0.1%
      corner_period_1: 0.6 s ± 0.1%
      corner_period_2: 2.0 s ± 0.1%
      spectral_acceleration: 0.5750 g0 ± 0.1%
      spectral_velocity: 807.70 mm/s ± 0.1%
      spectral_displacement: 115.69 mm ± 0.1%
      design_coefficient: 0.125321 ± 0.1%
      base_shear: 1378.53 kN ± 0.1%
      level_forces: [262.58 kN ± 0.1%, 525.15 kN ± 0.1%, 590.80 kN ± 0.1%]
