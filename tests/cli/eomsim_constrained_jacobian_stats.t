# A constrained model's CVODE statistics say its Jacobian is by difference quotients and why (the Jacobian of the constrained accelerations needs the constraints' second derivatives, which the generated code does not have), never "analytic Jacobian"
# run: $EOMSIM fourbar --t-end 0.2
# stdout: CVODE statistics (lagrange): 
# stdout: rhs for them: difference quotients, the generated code has no second derivatives of the constraints)
# then: [ "$(grep -c 'Jacobian evaluations ([0-9]* rhs for them: difference quotients, the generated code has no second derivatives of the constraints)' $W/stdout)" = 2 ] && ! grep -q 'analytic Jacobian' $W/stdout
