# A default that is finite as a double but out of the range of float, or below its smallest
# normal number, is refused with --real float at its declaration; as a double it is printed
# run: $EOMGEN --real float $CASE -o $W
# status: 1
# stderr-first: tests/cli/emit_float_range.t:11:12: error: the constant 2.6881171418161356e+43 in the generated code is out of the range of float (at most 3.40282347e+38)
# then: $EOMGEN $CASE -o $W && grep -q 'P_DEFAULTS { 2.6881171418161356e+43, 3.720075976020836e-44 }' $W/range_lagrange.h
# then: sed 's/exp(100)/1/' $CASE >$W/small.model && ! $EOMGEN --real float $W/small.model -o $W 2>$W/small.err
# then: head -n 1 $W/small.err | grep -qF 'small.model:11:16: error: the constant 3.7200759760208361e-44 in the generated code is below the smallest normal float (1.17549435e-38)'
model range
coordinates q
parameters l=exp(100) k=exp(-100)
body b mass 1
  x = l*k*q
  y = 0
