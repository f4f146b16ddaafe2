# yaml-language-server: $schema=../../schemas/pier-collision.schema.json
# A 30 t lorry at 90 km/h (EN 1991-1-7 Table C.1 motorway lorry, k = 300 kN/m) striking a
# 1.2 m diameter circular concrete pier, a 7 m cantilever from its foundation, at 1.2 m.
#
# Expectations are independent of the tool: closed forms by hand, the effective mass by
# scipy.integrate.quad of a deflected shape derived by hand, and the 2DOF peaks from one
# scipy.integrate.solve_ivp run (DOP853, rtol 1e-11, separation as an event, contact spring in
# compression only, dashpot c = 2ζ√(KM), ζ = 5 %).
command: pier-collision
project:
  title: Motorway lorry on a cantilever bridge pier
  job: EX-PIER-1
  engineer: actions-cli examples
  revision: A
cases:
  - name: 30 t lorry at 90 km/h on a 1.2 m cantilever pier
    vehicle:
      preset: "en1991-1-7:motorway-lorry"   # 30 000 kg, 90 km/h, k = 300 kN/m
    pier:
      column:
        section: {shape: circular, diameter: 1.2 m}
        height: 7 m
        impact_height: 1.2 m
        elastic_modulus: 32 GPa
        density: 2500 kg/m^3
        support: cantilever
        top_mass: 0 t                        # deck on bearings: not moving with the pier top
      damping: 5 %
    code_loads:
      - aashto-lrfd-3.6.5
      - "en1991-1-7-table-4.1:motorway"
      - as5100.2-2004                        # no height built in: the sheet says so
    expect:
      # A = π·1.2²/4 = 1.1310 m²; I = π·1.2⁴/64 = 0.10179 m⁴; K = 3EI/a³ = 3·32e9·0.10179/1.2³
      pier_stiffness: 5655 MN/m ± 0.1%
      # μ = 2500·1.1310 = 2827 kg/m; ∫ψ² dz/L = 21.39 (quad); M = 21.39·2827·7 = 423.4 t
      pier_mass: 423.4 t ± 0.1%
      pier_period: 0.05437 s ± 0.1%          # 2π√(423 419 / 5.655e9)
      vehicle_period: 1.987 s ± 0.1%         # 2π√(30 000 / 300 000)
      target_velocity: 1.654 m/s ± 0.1%      # 30 000·25 / (30 000 + 423 419)
      generalised_force: 2215 kN ± 0.1%      # M·2πV/Tm (T ≤ Tm: capped)
      en_annex_c_force: 2372 kN ± 0.1%       # 25·√(300e3·30e3)
      en_annex_c_duration: 0.3162 s ± 0.1%   # √(30 000 / 300 000)
      th_reaction_force: 2374.0 kN ± 0.5%    # solve_ivp: 2374.02 kN
      th_contact_force: 2371.6 kN ± 0.5%     # solve_ivp: 2371.65 kN
      design_force: 2374.0 kN ± 0.5%         # max(2215, 2372, 2374)
      "utilisation:aashto-lrfd-3.6.5": 0.8895 ± 0.5%             # 2374.0 / 2668.9
      "covered_speed:aashto-lrfd-3.6.5": 101.18 km/h ± 0.5%      # 90·2668.9/2374.0
      "utilisation:en1991-1-7-table-4.1:motorway": 2.374 ± 0.5%  # 2374.0 / 1000
      "covered_speed:as5100.2-2004": 75.82 km/h ± 0.5%           # 90·2000/2374.0
      base_moment: 2848.8 kN*m ± 0.5%                            # cantilever: 2374.0 · 1.2 m
      "code_load_base_moment:aashto-lrfd-3.6.5": 4067.5 kN*m ± 0.01%   # 2668.93 kN · 1.524 m
      "moment_ratio:aashto-lrfd-3.6.5": 0.7004 ± 0.5%            # 2848.8 / 4067.5

