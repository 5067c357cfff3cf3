#!/bin/sh
# masses_model.sh N: a model of N independent point masses, each on a vertical spring of its
# own under gravity; its mass matrix is diagonal and every Jacobian but the springs' is zero.
n=$1
echo "model masses$n"
printf "coordinates"
i=1; while [ "$i" -le "$n" ]; do printf " y%d" "$i"; i=$((i + 1)); done
echo
printf "parameters g=9.81"
i=1; while [ "$i" -le "$n" ]; do printf " m%d=1 k%d=10" "$i" "$i"; i=$((i + 1)); done
echo
i=1
while [ "$i" -le "$n" ]; do
	echo "body b$i mass m$i"
	echo "  x = $i"
	echo "  y = y$i"
	echo "force y$i -k$i*y$i"
	i=$((i + 1))
done
echo "gravity 0, -g"
