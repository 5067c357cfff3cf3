# Each tool's man page (built from its template by make) lists in OPTIONS exactly the options its --help lists: every name --help shows has an item in the page's OPTIONS section, and every item's name is one --help shows; the installed page is the built one, with no placeholder left
# setup: sed -n 's/^#> //p' $CASE >$W/names.sh
# run: sh $W/names.sh help "$EOMSIM" 29 >$W/sim.help && sh $W/names.sh man $B/eomsim.1 >$W/sim.man && sh $W/names.sh help "$EOMGEN" 0 >$W/gen.help && sh $W/names.sh man $B/eomgen.1 >$W/gen.man && diff $W/sim.help $W/sim.man && diff $W/gen.help $W/gen.man && echo same && wc -l <$W/sim.help && wc -l <$W/gen.help
# stdout: same
# then: for o in --gait --sweep --event --input --animate --snapshots --plot-script --gait-budget --gait-evals --json --step-time --man --help; do grep -qx -- "$o" $W/sim.man || { echo "eomsim.1 lacks $o"; exit 1; }; done
# then: for o in --print --check -o -d -dd --registry --man --help; do grep -qx -- "$o" $W/gen.man || { echo "eomgen.1 lacks $o"; exit 1; }; done
# then: test $(wc -l <$W/sim.help) -ge 38 && test $(wc -l <$W/gen.help) -ge 16
# then: ! grep -n '@OPTIONS@\|@VERSION@' $B/eomsim.1 $B/eomgen.1
#
# names.sh help PROGRAM WIDTH: the option names of PROGRAM --help, one a line, sorted.  A
# line of options starts with two blanks and '-'; its names are the words starting with '-' in
# its first WIDTH columns after the blanks (eomsim: its text begins at column 31), or, for
# WIDTH 0, before its first two blanks (eomgen).
# names.sh man PAGE: the names in the heads of the .TP items of PAGE's OPTIONS section.
#> case $1 in
#> help)
#> 	"$2" --help | awk -v w="$3" '/^  -/ {
#> 		h = substr($0, 3); if (w > 0) h = substr(h, 1, w); else sub(/  .*/, "", h)
#> 		n = split(h, a, /[ ,]+/); for (k = 1; k <= n; k++) if (a[k] ~ /^-/) print a[k] }' | sort ;;
#> man)
#> 	awk '/^\.SH/ { on = ($2 == "OPTIONS") } on && head { n = split($0, a, /[ "]+/)
#> 		for (k = 2; k <= n; k++) if (a[k] ~ /^\\-/) { gsub(/\\/, "", a[k]); print a[k] } }
#> 		{ head = on && $0 == ".TP" }' "$2" | sort ;;
#> esac
