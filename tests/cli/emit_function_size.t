# (1+q)(1+q^2)...(1+q^512) would be 20 MB of C in one statement, which no split into pieces
# makes smaller and no compiler finishes: refused by the named limit on a statement of a
# generated function, before anything is written
# run: mkdir -p $W/out && $EOMGEN $CASE -o $W/out
# status: 1
# stderr-first: eomgen: error: a statement of the generated function big_lagrange_mass exceeds the limit of 1048576 bytes of C (CSE_MAX_BYTES)
# then: [ -z "$(ls -A $W/out)" ]
model big
coordinates q
body b mass 1
  x = (1+q^1)*(1+q^2)*(1+q^4)*(1+q^8)*(1+q^16)*(1+q^32)*(1+q^64)*(1+q^128)*(1+q^256)*(1+q^512)
  y = q
