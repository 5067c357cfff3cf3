# A constrained model's CSV has a lambda_NAME column per constraint, an inconsistent start is projected with a warning, the banner names the projection.
# run: $EOMSIM biped_foot --q0 0.1,0,0.05,-0.1 --t-end 0.1 --method lagrange --csv $W/b.csv
# stderr-first: eomsim: warning: the initial state was projected onto the constraints: q moved by 0.1, qd by 0 (Euclidean norms)
# stdout: integrator CVODE (BDF projected onto the constraints
# then: head -n 1 $W/b.csv | grep -qx 't,xf,yf,alpha,beta,xf_dot,yf_dot,alpha_dot,beta_dot,T,V,lambda_foot_x,lambda_foot_y'
# then: awk -F, 'function a(v) { return v < 0 ? -v : v } NR > 1 && (NF != 13 || a($2) > 1e-12 || a($3) > 1e-12) { exit 1 }' $W/b.csv
