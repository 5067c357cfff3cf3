# eomsim --steps on the biped with tests/walk_biped.h's heel strike (eomsim built here with tests/walk_model.c's registry): two CSV rows at every event (the guard zero before to 1e-9, the relabelling after, the origin moved by 2 l sin(alpha) down the slope), the summary's steps, RK4's event times against CVODE's, the time limit, a fall, and the CSV of a model without events unchanged.
# setup: $CC $CFLAGS -O1 -Iruntime -Iruntime/eomsim -Igen -Igenerated runtime/*.c runtime/eomsim/*.c gen/outset.c generated/biped_lagrange.c generated/biped_tmt.c generated/biped_model.c tests/walk_model.c $B/libeomgen.a $RT_LIBS -lm -ldl -pthread -o $W/eomsim
# setup: sed -n '/^#!awk/,$p' $CASE >$W/rows.awk
# run: $W/eomsim walker --qd0 1.06,-0.63 --steps 4 --csv $W/w.csv --method lagrange
# stdout: steps (lagrange): 4, mean step period
# stdout: heelstrike (step 4)
# then: head -n 1 $W/w.csv | grep -qx 't,alpha,beta,alpha_dot,beta_dot,T,V,event,origin_x,origin_y'
# then: awk -F, -v steps=4 -f $W/rows.awk $W/w.csv
# then: $W/eomsim walker --qd0 1.06,-0.63 --steps 4 --csv $W/r.csv --method lagrange --integrator rk4 >/dev/null && awk -F, -v steps=4 -f $W/rows.awk $W/r.csv && paste -d, $W/w.csv $W/r.csv | awk -F, 'NR > 1 && $8 != "" { d = $1 - $11; if (d < 0) d = -d; if (d > m) m = d; n++ } END { printf "RK4 - CVODE event times: %g over %d rows\n", m, n >"/dev/stderr"; exit !(n == 8 && m < 1e-8) }'
# then: $W/eomsim walker --qd0 1.06,-0.63 --steps 10 --t-end 2 | grep -q 'steps (lagrange): 2 of the 10 asked (--t-end 2 reached)'
# then: $W/eomsim walker --qd0 1.06,-0.63 --step-time 0.5 --method tmt >/dev/null 2>$W/limit; test $? = 1 && head -n 1 $W/limit | grep -q '^eomsim: error: the walker fell: no event within 0.5 s of t = 0 (the step time limit, --step-time) (tmt) at t = 0.5,'
# then: $W/eomsim walker --qd0 -3,0 --steps 3 --csv $W/f.csv >/dev/null 2>$W/fall; test $? = 1 && head -n 1 $W/fall | grep -q "^eomsim: error: the walker fell: body [a-z]*'s centre of mass reached the ground (lagrange) at t = " && grep -q 'is incomplete' $W/fall
# then: $W/eomsim biped --t-end 0.2 --csv $W/b.csv >/dev/null && head -n 1 $W/b.csv | grep -qx 't,alpha,beta,alpha_dot,beta_dot,T,V' && ! grep -q ',,' $W/b.csv
#!awk
# rows.awk: the event rows of a walker's CSV (l = 1, gamma = 0.05): pairs at one t, the guard
# zero before, the relabelling and the step after; the last row the last event's.
NR == 1 { next }
$8 == "" { if (pending) { print "row " NR ": an ordinary row inside an event's pair" >"/dev/stderr"; bad = 1 } last = "plain"; next }
!pending {
	pending = 1; t = $1; a = $2; b = $3; ox = $9; oy = $10
	g = cos(a) - cos(b); if (g < 0) g = -g
	if (g > 1e-9 || a <= 0) { print "row " NR ": guard " g ", alpha " a >"/dev/stderr"; bad = 1 }
	next
}
{
	pending = 0; n++; last = "event"
	if ($1 != t) { print "row " NR ": after at " $1 ", before at " t >"/dev/stderr"; bad = 1 }
	d = $2 + b; e = $3 + a; if (d < 0) d = -d; if (e < 0) e = -e
	if (d > 1e-15 || e > 1e-15) { print "row " NR ": not relabelled" >"/dev/stderr"; bad = 1 }
	s = 2 * sin(a); dx = $9 - ox - s * cos(0.05); dy = $10 - oy + s * sin(0.05)
	if (dx < 0) dx = -dx; if (dy < 0) dy = -dy
	if (dx > 1e-9 || dy > 1e-9) { print "row " NR ": the step is off by " dx ", " dy >"/dev/stderr"; bad = 1 }
}
END {
	if (n != steps || last != "event") { print n " events, the last row " last >"/dev/stderr"; bad = 1 }
	exit bad
}
