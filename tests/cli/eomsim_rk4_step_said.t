# The RK4 step said is the one taken: --step 0.5 with outputs every 0.01 takes steps of 0.01
# (100 to t = 1), and says so; --step 0.003 takes four steps of 0.0025 per output interval
# run: $EOMSIM biped --integrator rk4 --step 0.5 --method lagrange && $EOMSIM biped --integrator rk4 --step 0.003 --method tmt
# stdout: integrator RK4 (step 0.01: --step 0.5 cut to land on every output time)
# stdout: RK4 statistics (lagrange): 100 steps, 400 rhs evaluations
# stdout: integrator RK4 (step 0.0025: --step 0.003 cut to land on every output time)
# stdout: RK4 statistics (tmt): 400 steps, 1600 rhs evaluations
