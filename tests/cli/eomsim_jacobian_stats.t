# CVODE takes the model's Jacobian by default and says so; --jacobian fd counts the right-hand
# sides of its difference quotients
# run: $EOMSIM chain4 --lmm bdf --method lagrange && $EOMSIM chain4 --lmm bdf --method lagrange --jacobian fd
# stdout: Jacobian evaluations (analytic Jacobian)
# stdout: Jacobian evaluations (
# no-stderr: error
# then: $EOMSIM chain4 --lmm bdf --method lagrange --jacobian fd | grep -q 'rhs for them'
