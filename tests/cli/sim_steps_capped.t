# --steps N without --t-end ends the run when N steps of at most --step-time (10 s) could be
# over, but at most after 1e6 output times: with --every 1e-6 that is t = 1 (1e6 * 1e-6), which
# a warning says before the run and the summary after it (not "--t-end 1", never given); with
# --t-end, or steps that fit (one step of 10 s in 1e6 * 1e-5 s), no warning; --steps that is
# not a whole number from 1 to 1e9 is an error naming the option and the text.
# run: $EOMSIM rimless --steps 1e9 --every 1e-6 --method lagrange
# stderr-first: eomsim: warning: --steps 1000000000 without --t-end: the run ends at t = 1 (1000000 output times of --every 1e-06), before the 1e+10 s that 1000000000 steps of at most 10 s could take; --t-end sets the end
# stdout: steps (lagrange): 1 of the 1000000000 asked (t = 1 reached: the end without --t-end)
# then: $EOMSIM rimless --steps 1e9 --every 1e-6 --method lagrange --quiet 2>$W/q && [ ! -s $W/q ]
# then: $EOMSIM rimless --steps 1 --every 1e-5 --method lagrange 2>$W/w >/dev/null; [ ! -s $W/w ]
# then: $EOMSIM rimless --steps 2 --t-end 1 --every 1e-6 --method lagrange 2>$W/t >$W/o && [ ! -s $W/t ] && grep -q "1 of the 2 asked (--t-end 1 reached)" $W/o
# then: for s in 2.5 -3 0 1e10 abc ''; do $EOMSIM rimless --steps "$s" 2>>$W/e; [ $? = 2 ] || exit 1; done; [ "$(sed -n 1p $W/e)" = "eomsim: error: --steps takes a whole number from 1 to 1e9, not '2.5'" ] && [ "$(sed -n 2p $W/e)" = "eomsim: error: --steps takes a whole number from 1 to 1e9, not '-3'" ] && [ "$(sed -n 5p $W/e)" = "eomsim: error: --steps: 'abc' is not a finite number (no digits)" ] && [ $(wc -l <$W/e) = 6 ]
