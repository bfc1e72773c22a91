# FESO gains of section 6.1: h_i are the coefficients of (s + 15)^5.
feso:
  gains: [7.5e1, 2.25e3, 3.38e4, 2.53e5, 7.59e5]
  gamma: 0.866666666666667   # 13/15
  b0: 1.15e6
  substeps: 10
