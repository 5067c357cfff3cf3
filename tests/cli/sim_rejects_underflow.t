# a number too small for a double is refused rather than taken as 0 (1e-400 rounds to 0); a written 0 and the smallest subnormal stay accepted
# run: $EOMSIM biped --t-end 0.01 --set g=1e-400
# status: 2
# stderr: eomsim: error: --set: '1e-400' is below the smallest double (it would be taken as 0)
# then: $EOMSIM biped --t-end 0.01 --set g=0.000e-3 >/dev/null && $EOMSIM biped --t-end 0.01 --set g=5e-324 >/dev/null
