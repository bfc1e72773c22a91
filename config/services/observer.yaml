# servo-observer: the FESO of eq. (8) on the rig's samples. Its gains come
# from the experiment's observer file.
# A RigState missing this long (real-time mode) resets the observer on the
# next sample instead of integrating across the gap.
gap_reset_periods: 5
