# --integrator names one of the integrators
# run: $EOMSIM biped --integrator euler
# status: 2
# stderr: --integrator takes cvode or rk4
