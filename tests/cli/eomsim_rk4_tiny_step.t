# A step of 1e-20 over 3 s is refused by the step limit (once one step per output, drift 0.087)
# run: $EOMSIM biped --integrator rk4 --step 1e-20 --t-end 3 --every 1
# status: 2
# stderr: takes 3e+20 RK4 steps, more than the limit of 1000000000 (RT_RK4_MAX_STEPS)
