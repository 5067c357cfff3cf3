#!/bin/sh
# chain_model.sh N: a model of N rods hanging in a chain, with absolute angles and a length and
# a mass of its own for each rod; the bodies' x, y are sums of sin and cos of earlier links.
n=$1
echo "model chain$n"
printf "coordinates"
i=1; while [ "$i" -le "$n" ]; do printf " th%d" "$i"; i=$((i + 1)); done
echo
printf "parameters g=9.81"
i=1; while [ "$i" -le "$n" ]; do printf " l%d=1 m%d=1" "$i" "$i"; i=$((i + 1)); done
echo
i=1; px=0; py=0
while [ "$i" -le "$n" ]; do
	echo "body b$i mass m$i inertia m$i*l$i^2/12"
	echo "  x = $px + l$i/2*sin(th$i)"
	echo "  y = $py - l$i/2*cos(th$i)"
	echo "  phi = th$i"
	px="$px + l$i*sin(th$i)"
	py="$py - l$i*cos(th$i)"
	i=$((i + 1))
done
echo "gravity 0, -g"
