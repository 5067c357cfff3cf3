# --plot, --strip and --animate of every shipped model: PNG and GIF files (their magic bytes), the plot's data never left beside them
# needs: gnuplot apt-get install gnuplot-nox
# run: for m in biped cartpole pendulum chain4; do $EOMSIM $m --t-end 0.3 --quiet --plot $W/$m.png --strip $W/${m}_s.png --animate $W/$m.gif || exit 1; done
# no-stderr: frames in animation sequence
# then: for m in biped cartpole pendulum chain4; do [ "$(head -c 4 $W/$m.png | tail -c 3)" = PNG ] && [ "$(head -c 4 $W/${m}_s.png | tail -c 3)" = PNG ] && [ "$(head -c 6 $W/$m.gif)" = GIF89a ] || exit 1; done
# then: [ "$(ls $W | grep -v -e '\.png$' -e '\.gif$' -e '^std' -e '^then.log$')" = "" ]
