# FESO gains of section 6.1: h_i are the coefficients of (s + 15)^5.
feso:
  gains: [7.5e1, 2.25e3, 3.38e4, 2.53e5, 7.59e5]
  gamma: 0.866666666666667   # 13/15
  b0: 1.15e6
  substeps: 1                # explicit Euler steps per observer sample
  # The fractional powers' gain grows without bound as the error shrinks;
  # above 200 rad/s (1/5 of the 1 kHz sample rate) the injections turn linear.
  # With w0 = 15 rad/s the linear zone is ~4e-9 rad: eq. (8) as printed.
  max_bandwidth_rad_s: 200
