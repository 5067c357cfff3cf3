# The CSV's header, row count, last time and the TMT file beside it
# run: $EOMSIM biped --t-end 0.25 --every 0.1 --csv $W/b.csv --set gamma=0.1,Qa=0 --q0 0.1,0
# then: [ "$(head -n 1 $W/b.csv)" = "t,alpha,beta,alpha_dot,beta_dot,T,V" ]
# then: [ "$(wc -l <$W/b.csv)" = 5 ] && [ "$(tail -n 1 $W/b.csv | cut -d, -f1)" = 0.25 ]
# then: [ -f $W/b_tmt.csv ] && [ "$(sed -n 2p $W/b.csv | cut -d, -f2)" = 0.10000000000000001 ]
