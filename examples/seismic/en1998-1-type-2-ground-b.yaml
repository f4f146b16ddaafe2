# yaml-language-server: $schema=../../schemas/seismic.schema.json
# A stiff structure on ground type B in a low-seismicity region: EN 1998-1:2004 Type 2 spectrum
# (surface-wave magnitude not above 5.5), agR = 0.10 g, γI = 1.0, 2 % damping (a welded steel
# structure), T1 = 0.2 s on the plateau. No behaviour factor: the elastic spectrum only.
#
# Hand calculation (g = 9.80665 m/s²):
#   ag    = 1.0 × 0.10 g = 0.10 g                                        (Cl 3.2.1(3))
#   Table 3.3, type B: S = 1.35, TB = 0.05 s, TC = 0.25 s, TD = 1.2 s (recommended values)
#   η     = √(10/(5 + 2)) = 1.195229 ≥ 0.55                              (Eq. 3.6)
#   PGA   = ag·S = 0.135 g
#   Amax  = 2.5 × 0.135 × 1.195229 = 0.403390 g                          (Eq. 3.3)
#   Vmax  = 0.403390 × 9.80665 × 0.25/2π = 157.40 mm/s
#   Dmax  = 0.157400 × 1.2/2π = 30.061 mm
#   T1    = 0.2 s: TB < T1 ≤ TC → Se = Amax = 0.403390 g
#   RSV   = 0.2/2π × 0.403390 × 9.80665 = 125.92 mm/s
#   RSD   = (0.2/2π)² × 3.95591 = 4.0082 mm
command: seismic
project:
  title: Stiff steel structure — EN 1998-1 Type 2, ground type B
  job: EX-SEISMIC-EN2
cases:
  - name: EN 1998-1 Type 2, ground type B, 2 % damping
    code: en1998-1
    site:
      ground_type: B
      reference_pga: 0.10 g0
      spectrum_type: 2
    damping: 2 %
    structure:
      period: 0.2 s
    expect:
      peak_ground_acceleration: 0.135 g0 ± 0.1%
      max_acceleration: 0.403390 g0 ± 0.1%
      max_velocity: 157.40 mm/s ± 0.1%
      max_displacement: 30.061 mm ± 0.1%
      corner_period_1: 0.25 s ± 0.1%
      corner_period_2: 1.2 s ± 0.1%
      spectral_acceleration: 0.403390 g0 ± 0.1%
      spectral_velocity: 125.92 mm/s ± 0.1%
      spectral_displacement: 4.0082 mm ± 0.1%
