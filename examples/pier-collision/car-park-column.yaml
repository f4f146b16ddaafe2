# yaml-language-server: $schema=../../schemas/pier-collision.schema.json
# A car in a car park (EN 1991-1-7 Table C.1 parking-garage car: 1500 kg at 10 km/h, with the
# Annex C stiffness k = 300 kN/m) striking a slender 300 mm circular concrete column, 3.2 m
# high, fixed at the base and held by the slab at the top (propped), at 0.5 m (EN Cl 4.3.1: cars).
#
# Expectations independent of the tool: closed forms by hand; stiffness and effective mass
# from a hand-derived propped-cantilever shape (cantilever minus prop force) integrated with
# scipy.integrate.quad; 2DOF peaks from one scipy.integrate.solve_ivp run (DOP853, rtol 1e-11,
# separation as an event, ζ = 5 %).
command: pier-collision
project:
  title: Car-park column — car impact
  job: EX-PIER-2
  engineer: actions-cli examples
  revision: A
cases:
  - name: 1.5 t car at 10 km/h on a 300 mm propped column
    vehicle:
      preset: "en1991-1-7:parking-car"
    pier:
      column:
        section: {shape: circular, diameter: 300 mm}
        height: 3.2 m
        impact_height: 0.5 m
        elastic_modulus: 30 GPa
        density: 2500 kg/m^3
        support: propped
    code_loads:
      - "en1991-1-7-table-4.1:courtyard-cars"     # 50 kN at 0.5 m
      # A barrier load, listed only for comparison (it is not a provision for columns):
      - name: AS/NZS 1170.1 car-park barrier
        force: 30 kN
        reference: AS/NZS 1170.1 Cl 3.8 (vehicles up to 2500 kg)
    expect:
      # I = π·0.3⁴/64 = 3.976e-4 m⁴; δ(a) = a³b²(4L − a)/(12EIL³) → K = 418.5 MN/m
      pier_stiffness: 418.5 MN/m ± 0.1%
      # μ = 176.7 kg/m; ∫ψ² dz/L = 2.2456 (quad) → M = 2.2456·176.7·3.2 = 1.270 t
      pier_mass: 1.270 t ± 0.1%
      vehicle_period: 0.4443 s ± 0.1%          # 2π√(1500 / 300 000)
      target_velocity: 1.504 m/s ± 0.1%        # 1500·2.778/(1500 + 1269.8)
      generalised_force: 27.01 kN ± 0.1%
      en_annex_c_force: 58.93 kN ± 0.1%        # (10/3.6)·√(300e3·1500)
      en_annex_c_duration: 0.07071 s ± 0.1%
      th_reaction_force: 58.94 kN ± 0.5%       # solve_ivp: 58.936 kN
      design_force: 58.94 kN ± 0.5%
      "utilisation:en1991-1-7-table-4.1:courtyard-cars": 1.179 ± 0.5%   # 58.94/50
      "covered_speed:en1991-1-7-table-4.1:courtyard-cars": 8.484 km/h ± 0.5%   # 10·50/58.94
      "utilisation:as-nzs-1170.1-car-park-barrier": 1.965 ± 0.5%        # 58.94/30
      # base of the propped column (a = 0.5 m from the fixed base, L = 3.2 m, b = 2.7 m): the top
      # reaction by compatibility R2 = F a²(3L − a)/(2L³) = 0.03471 F, so V_base = F − R2 and
      # M_base = F a − R2 L = F·0.5·2.7·5.9/(2·3.2²) = 0.38892 F
      base_shear: 56.89 kN ± 0.5%                                       # 0.96529 · 58.94
      base_moment: 22.92 kN*m ± 0.5%                                    # 0.38892 · 58.94
      # the Table 4.1 car load at its own 0.5 m on the same column: 0.38892 · 50 kN
      "code_load_base_moment:en1991-1-7-table-4.1:courtyard-cars": 19.446 kN*m ± 0.01%
      "moment_ratio:en1991-1-7-table-4.1:courtyard-cars": 1.179 ± 0.5%  # same height: the force ratio
