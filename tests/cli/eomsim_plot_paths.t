# The plot's data never land on a file of the user's: --plot NOEXT once overwrote the CSV with
# the PNG, --plot x.d/p wrote x.csv outside x.d, a quote in the name broke the gnuplot script
# run: mkdir $W/x.d && $EOMSIM biped --t-end 0.1 --quiet --plot $W/noext && $EOMSIM biped --t-end 0.1 --quiet --plot $W/x.d/p && $EOMSIM biped --t-end 0.1 --quiet --plot "$W/it's.png"
# then: command -v gnuplot >/dev/null || exit 0; [ "$(head -c 4 $W/noext | tail -c 3)" = PNG ] && [ "$(head -c 4 $W/x.d/p | tail -c 3)" = PNG ] && [ "$(head -c 4 "$W/it's.png" | tail -c 3)" = PNG ]
# then: [ "$(ls -A $W | grep -v '^then.log$' | tr '\n' ' ')" = "it's.png noext stderr stdout x.d " ] && [ "$(ls -A $W/x.d)" = p ]
