# The controllers of section 6.1. Every value here can be overridden.
defaults:
  # The position law's period. The 6.1 reaching law is near dead-beat per
  # sample; it needs a period comparable to the closed speed loop's time
  # constant (~10 ms here). The sweep: docs/paper.md, "Position period sweep".
  position_period_s: 0.02
  speed_limit_rpm: 3000          # rated speed of Table 1
  current_limit_a: 20
  # The speed loop inside the characteristic model's "plant". Proportional
  # only by default: with integral action the FESO's benefit disappears and
  # DSFTSC limit-cycles after the step's slew (docs/paper.md, "Clean comparisons").
  # kp gives a ~100 rad/s crossover on the rigid inertia.
  speed_loop:
    kp_a_per_rad_s: 0.08
    ki_a_per_rad: 0.0
  # DSFTSC gains are not unit-invariant: x in degrees, u in RPM.
  model_units: {position: deg, speed: rpm}
dsftsc:
  c: 0.8
  p: 0.9
  q: 0.45
  mu_over_nu: 0.818181818181818   # 9/11
  lambda0: 0.4
  lambda1: 0.2
  lambda2: 0.005
  kappa1: 0.1
  kappa2: 0.015
characteristic_model:
  gamma1: 0.2
  gamma2: 0.05
  eta: 0.95
  dead_zone: 0.005               # iota of e_m (the "mu = 0.005" of 6.1), degrees
  interval:                      # section 4.2; the paper gives no varpi: 50 /s
    varpi: 50
    o1: 0.0
    o2: 0.0
    o3: 0.0
    sigma0_min: 1.0e-6
  # A speed loop with time constant T and an integrator give, at period dt,
  # rho1 = 1 + a, rho2 = -a, sigma0 = (1 - a) dt * 0.0353 deg/(RPM s) with
  # a = exp(-dt/T); T ~ 10 ms and dt = 20 ms give these (the exact prior,
  # T = 9.4 ms: [1.119, -0.119, 6.2e-4]; control/characteristic_model_prior.h,
  # which servo-experiment --compare uses for other periods).
  initial: [1.15, -0.15, 6.0e-4]
dsc:
  k1: 60
  k2: 100
  k3: 15
  k4: 30
  filter_time_constant_s: 0.002
  # Not in the paper: the position feedback -k1 e1 in a1 (the virtual load
  # speed) is held to the speed limit, so the step slews at the limit instead
  # of winding up against the drive's overspeed limiter. The reference rate
  # is added after: on the sine (89% of the limit) it never binds.
  virtual_speed_limited: true
proportional:
  position_gain_per_s: 20
  velocity_feedforward: 1.0
# The registry's example law (docs/design.md, "Adding a control law"): PD on
# the tracking error at the base rate, w_md = N (kp e + kd de/dt). It has no
# separate feed-forward: kd de/dt = kd (x_d' - x') carries the reference rate.
pd:
  kp_per_s: 40
  kd: 0.5
controllers:
  - {id: dsc, law: dsc}
  - {id: dsftsc, law: dsftsc, feso_compensation: false}
  - {id: dsftsc_feso, law: dsftsc, feso_compensation: true}
  # The industry cascade: P position with velocity feed-forward at the base
  # rate, PI speed.
  - id: pid
    law: proportional
    speed_loop: {kp_a_per_rad_s: 0.08, ki_a_per_rad: 1.6}
  - {id: pd, law: pd}
