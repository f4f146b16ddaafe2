# yaml-language-server: $schema=../../schemas/seismic.schema.json
# Christchurch, TS 1170.5:2025: a flexible structure (T1 = 3.0 s, beyond Td) on site class II at
# an annual probability of exceedance of 1/2500, and a site whose parameters are given (a site
# study) on class III. Site parameters: Standards New Zealand TS 1170.5:2025 Table 3.1, as
# published by GNS Science.
#
# Hand calculation (g = 9.80665 m/s²):
# Case 1: Table 3.1, Christchurch, 1/2500, class II: PGA 0.72 g, Sa,s 1.59 g, Tc 0.39 s, Td 2.1 s
#   Vmax  = 1.59 × 9.80665 × 0.39/2π = 967.84 mm/s
#   T1    = 3.0 s ≥ Td → Sa = Sa,s·Tc/T·(Td/T)^0.5 = 1.59 × 0.39/3.0 × (2.1/3.0)^0.5
#         = 0.2067 × 0.836660 = 0.172938 g
#   RSV   = 3.0/2π × 0.172938 × 9.80665 = 809.75 mm/s;  RSD = (3.0/2π)² × 1.69594 = 386.63 mm
# Case 2: given PGA 0.34 g, Sa,s 0.74 g, Tc 0.48 s, Td 3.0 s; T1 = 0.05 s on the rise:
#   Sa    = PGA + (Sa,s − PGA)·T/0.1 = 0.34 + 0.40 × 0.5 = 0.54 g
#   Vmax  = 0.74 × 9.80665 × 0.48/2π = 554.38 mm/s
command: seismic
project:
  title: Christchurch — TS 1170.5 site spectra
  job: EX-SEISMIC-TS2
cases:
  - name: Christchurch, site class II, 1/2500, T1 = 3 s
    code: ts1170.5
    site:
      location: Christchurch
      site_class: II
    annual_probability: 1/2500
    structure:
      period: 3.0 s
    expect:
      peak_ground_acceleration: 0.72 g0 ± 0.1%
      max_acceleration: 1.59 g0 ± 0.1%
      max_velocity: 967.84 mm/s ± 0.1%
      corner_period_1: 0.39 s ± 0.1%
      corner_period_2: 2.1 s ± 0.1%
      spectral_acceleration: 0.172938 g0 ± 0.1%
      spectral_velocity: 809.75 mm/s ± 0.1%
      spectral_displacement: 386.63 mm ± 0.1%
  - name: Given site parameters, class III, T1 = 0.05 s
    code: ts1170.5
    site: {pga: 0.34 g0, sas: 0.74 g0, tc: 0.48 s, td: 3.0 s, site_class: III}
    structure:
      period: 0.05 s
    expect:
      peak_ground_acceleration: 0.34 g0 ± 0.1%
      max_velocity: 554.38 mm/s ± 0.1%
      spectral_acceleration: 0.54 g0 ± 0.1%
