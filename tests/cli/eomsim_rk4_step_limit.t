# RK4's step count has a named limit: 1e24 steps (once a long that overflowed: 10 steps, theta 3e41)
# run: $EOMSIM biped --integrator rk4 --t-end 1e21 --every 1e20
# status: 2
# stderr-first: eomsim: error: --step 0.001 to --t-end 1e+21 takes 1e+24 RK4 steps, more than the limit of 1000000000 (RT_RK4_MAX_STEPS)
