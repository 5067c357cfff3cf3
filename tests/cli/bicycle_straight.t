# The shipped bicycle at its defaults runs straight and upright at v = 5 m/s: over 2 s its rear contact moves 10 m along x (the rear wheel turning at v/rR, the front at v/rF, the other rates solved from the constraints at the start), the roll phi and the steer delta stay 0 to 1e-12, and both methods give the same trajectory (to 1e-11: their files are different code, the bicycle being in the structured form)
# run: $EOMSIM bicycle --t-end 2 --csv $W/b.csv
# stdout: Lagrange-TMT difference:
# then: awk '/^Lagrange-TMT difference:/ { v = ($3 == "largest") ? $4 : $3; ok = v + 0 < 1e-11 } END { exit !ok }' $W/stdout
# then: head -1 $W/b.csv | grep -q '^t,x,y,z,psi,phi,theta,delta,thetaR,thetaF,x_dot,y_dot,z_dot,psi_dot,phi_dot,theta_dot,delta_dot,thetaR_dot,thetaF_dot,'
# then: awk -F, 'function abs(x) { return x < 0 ? -x : x } NR > 1 { if (abs($6) > m) m = abs($6); if (abs($8) > m) m = abs($8); if (abs($3) > m) m = abs($3); if (abs($18 - 5 / 0.3) > 1e-9 || abs($19 - 5 / 0.35) > 1e-9 || abs($11 - 5) > 1e-9) bad = 1; t = $1; x = $2 } END { exit bad || m > 1e-12 || t != 2 || abs(x - 10) > 1e-9 }' $W/b.csv
