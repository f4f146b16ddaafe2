# yaml-language-server: $schema=../../schemas/pier-collision.schema.json
# A pier's base moment against code loads applied at their own heights. The EN 1991-1-7 Table C.1
# motorway lorry (30 t at 90 km/h = 25 m/s, k = 300 kN/m, ν = 0) strikes a pier of 400 t
# effective mass and 4000 MN/m, 1.2 m above its base; no damping (ζ = 0), so that the 2DOF
# reaction K·x is the whole support force. The lumped pier is taken as a cantilever from its
# base: base shear F_d, base moment F_d·a.
#
# Hand calculation:
#   T     = 2π√(400 000 / 4e9)                              = 0.06283 s
#   Tm    = 2π√(30 000 / 300 000)                           = 1.9869 s
#   V     = 30 000 · 25 / (30 000 + 400 000)                = 1.7442 m/s     (Eq. 4a, ν = 0)
#   F_gen = M·2πV/Tm = 400 000 · 1.7442 · 2π / 1.9869       = 2206.2 kN      (T ≤ Tm: capped)
#   F_EN  = 25 · √(300 000 · 30 000)                        = 2371.7 kN      (Annex C, Eq. (C.1))
#   F_R   = 2DOF peak K·x: one scipy.integrate.solve_ivp run (DOP853, rtol 1e-12) of the
#           loading phase (contact spring k, pier spring K, from v = 25 m/s) up to the largest
#           compression (t = 0.4968 s); the peak comes before it, at t = 0.4872 s: 2447.95 kN
#   F_d   = max(2206.2, 2371.7, 2447.95)                    = 2447.95 kN     (2DOF governs)
#   base shear  V_base = F_d                                = 2447.95 kN
#   base moment M_base = F_d · 1.2 m                        = 2937.5 kN·m
# Code loads, each at its own height (above the pier's base):
#   AASHTO 600 kip = 2668.93 kN at 5 ft = 1.524 m: M = 2668.93 · 1.524      = 4067.5 kN·m
#     force ratio 2447.95 / 2668.93 = 0.9172; moment ratio 2937.5 / 4067.5 = 0.7222
#     covered speed by force 90 · 2668.93 / 2447.95 = 98.12 km/h; by moment 90 / 0.7222
#     = 124.6 km/h: the force governs
#   EN Table 4.1 motorway Fdx = 1000 kN, lorries between 0.5 and 1.5 m: the top of the range
#     gives the largest base moment, 1000 · 1.5 = 1500 kN·m; moment ratio 2937.54 / 1500 = 1.9584
#     (force ratio 2.448); by moment it covers 90 / 1.958 = 45.96 km/h, by force 36.77 km/h
#   AS 5100.2-2004 2000 kN, its height stated here as 1.2 m (none is built in):
#     M = 2400 kN·m; moment ratio = force ratio = 2447.95 / 2000 = 1.224
command: pier-collision
project:
  title: Base moment of a pier against code loads at their own heights
  job: EX-PIER-7
  engineer: actions-cli examples
  revision: A
cases:
  - name: Motorway lorry on a 400 t, 4000 MN/m pier struck 1.2 m above its base
    vehicle: {preset: "en1991-1-7:motorway-lorry"}
    pier: {mass: 400 t, stiffness: 4000 MN/m, damping: 0 %, impact_height: 1.2 m}
    code_loads:
      - aashto-lrfd-3.6.5
      - "en1991-1-7-table-4.1:motorway"
      - {id: as5100.2-2004, height: 1.2 m}
    expect:
      pier_period: 0.06283 s ± 0.01%
      vehicle_period: 1.9869 s ± 0.01%
      target_velocity: 1.7442 m/s ± 0.01%
      generalised_force: 2206.2 kN ± 0.01%
      en_annex_c_force: 2371.7 kN ± 0.01%
      th_reaction_force: 2447.95 kN ± 0.01%
      design_force: 2447.95 kN ± 0.01%
      base_shear: 2447.95 kN ± 0.01%
      base_moment: 2937.5 kN*m ± 0.01%
      "code_load_base_moment:aashto-lrfd-3.6.5": 4067.5 kN*m ± 0.01%
      "utilisation:aashto-lrfd-3.6.5": 0.9172 ± 0.01%
      "moment_ratio:aashto-lrfd-3.6.5": 0.7222 ± 0.01%
      "covered_speed:aashto-lrfd-3.6.5": 98.12 km/h ± 0.01%
      "code_load_base_moment:en1991-1-7-table-4.1:motorway": 1500 kN*m ± 0.01%
      "moment_ratio:en1991-1-7-table-4.1:motorway": 1.9584 ± 0.01%
      "code_load_base_moment:as5100.2-2004": 2400 kN*m ± 0.01%
      "moment_ratio:as5100.2-2004": 1.224 ± 0.01%
