# The shipped biped's heel strike is a foot landing ahead of the stance foot: where the legs pass each other (the scuff, the toe at the stance foot) no strike of step length below 1e-6 and no two strikes within 0.05 s; on the gait of `make run` every strike is a step of about 0.4846 m
# setup: printf '%s\n' 'NR > 1 && $(NF-2) == "heelstrike" { n++; if (n % 2) { x = $(NF-1); y = $NF; t = $1; next } d = sqrt(($(NF-1) - x)^2 + ($NF - y)^2); if (d < min) exit 1; if (s++ && t - last < 0.05) exit 1; last = t } END { exit s < want }' >$W/steps.awk
# run: $EOMSIM biped --q0 0.1,-0.2 --qd0 0.3,-0.5 --t-end 0.6 --quiet --csv $W/scuff.csv
# then: awk -F, -v min=1e-6 -v want=0 -f $W/steps.awk $W/scuff.csv
# then: $EOMSIM biped --set gamma=0.03 --q0 -0.24472544996564197,-0.24472544996564208 --qd0 0.9519935669806826,-0.67951025302218027 --steps 4 --quiet --csv $W/gait.csv && awk -F, -v min=0.48 -v want=4 -f $W/steps.awk $W/gait.csv
