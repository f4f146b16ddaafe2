# yaml-language-server: $schema=../../schemas/pier-collision.schema.json
# A 30 t lorry at 90 km/h (EN 1991-1-7 Table C.1 motorway lorry, k = 300 kN/m) striking a
# 1.5 m diameter circular concrete pier, a 7 m cantilever from its foundation, 1.2 m above the
# base; concrete grade 40 MPa (E = 32.8 GPa, AS 3600:2018 Table 3.1.2; ρ = 2400 kg/m³,
# Cl 3.1.3). Both idealisations of the pier's effective mass are run: the impact is low on the
# cantilever, so the two differ greatly and the sheet warns that higher modes matter.
#
# Hand calculation:
#   A  = π·1.5²/4 = 1.7671 m²;  I = π·1.5⁴/64 = 0.24850 m⁴;  μ = 2400 · 1.7671 = 4241 kg/m
#   K  = 3EI/a³ = 3 · 32.8e9 · 0.24850 / 1.2³                     = 14 151 MN/m
#   M_R = (∫ψ²dz/L) μL = 21.39 · 4241 · 7 (ψ: the cantilever's static shape under a load at 1.2 m,
#        normalised there; 21.39 by quadrature, as in motorway-lorry-cantilever-pier.yaml) = 635.0 t
#   mode 1: βL = 1.8751, ω₁ = (1.8751/7)² √(EI/μ) = 0.071755 · 1386.3 = 99.47 rad/s, T₁ = 0.06317 s;
#        φ = cosh βx − cos βx − σ(sinh βx − sin βx), σ = 0.73410, ∫φ² dx = L, φ(1.2) = 0.09518
#        M₁ = μL / φ(1.2)²  = 29 688 / 0.0090589                    = 3277 t
#   EN 1991-1-7 Annex C: F = v√(km) = 25 · √(300e3 · 30e3)          = 2372 kN
#   the 2DOF reaction (sheet: 2380 kN) governs, with the modal idealisation;
#   base shear R1 = F; base moment M1 = F a = 2380 · 1.2             = 2856 kN·m
command: pier-collision
project:
  title: Motorway lorry on a 1.5 m cantilever pier
  job: EX-PIER-5
  revision: A
cases:
  - name: 30 t lorry at 90 km/h on a 1.5 m cantilever pier
    vehicle:
      preset: "en1991-1-7:motorway-lorry"
    pier:
      member:
        support: cantilever
        length: 7 m
        impact_at: 1.2 m
        section: {shape: circular, diameter: 1.5 m}
        material: {name: concrete, grade: 40 MPa}
        effective_mass: both
      damping: 5 %
    code_loads:
      - aashto-lrfd-3.6.5
      - "en1991-1-7-table-4.1:motorway"
      - "en1991-1-7-table-4.1:motorway:fdy"
    expect:
      section_area: 1.7671 m^2 ± 0.01%
      section_second_moment: 0.24850 m^4 ± 0.01%
      mass_per_length: 4241.2 kg/m ± 0.01%
      target_stiffness: 14151 MN/m ± 0.01%
      target_mass_rayleigh: 635.0 t ± 0.1%
      target_mass_modal: 3277 t ± 0.1%
      pier_period: 0.06317 s ± 0.05%
      en_annex_c_force: 2371.7 kN ± 0.01%
      design_force: 2380 kN ± 0.5%
      max_moment: 2856 kN*m ± 0.5%
      max_moment_at: 0 m ± 0.001 m
