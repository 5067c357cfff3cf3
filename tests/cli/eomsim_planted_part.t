# A planted symlink where the temporary used to be (out.csv.part) is neither followed nor touched
# run: echo precious >$W/victim && ln -s victim $W/out.csv.part && $EOMSIM biped --t-end 0.1 --csv $W/out.csv --quiet
# then: [ "$(cat $W/victim)" = precious ] && [ -L $W/out.csv.part ] && [ "$(head -n 1 $W/out.csv)" = t,alpha,beta,alpha_dot,beta_dot,T,V ]
# then: [ -z "$(ls -A $W | grep '\.part$' | grep -v '^out.csv.part$')" ]
