# --linearize --sweep --plot draws the real and imaginary parts of the eigenvalues against the parameter (a PNG from gnuplot), with the CSV beside it; --csv and --plot without --sweep are still refused with --linearize
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM pendulum --linearize --method lagrange --sweep L=0.5:2:0.25 --plot $W/eig.png --csv $W/eig.csv; echo "status $?"; $EOMSIM pendulum --linearize --plot $W/no.png; echo "status $?"
# stdout: status 0
# stdout: status 2
# stdout: sweep of L from 0.5 to 2: 7 values, 2 eigenvalues each
# stderr: eomsim: error: --linearize writes no --csv, --plot or --strip (with --sweep: --csv and --plot)
# then: [ "$(head -c 8 $W/eig.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] && [ ! -e $W/no.png ]
# then: [ "$(wc -l <$W/eig.csv)" = 8 ] && [ "$(head -n 1 $W/eig.csv)" = "L,re1,im1,re2,im2" ]
