#!/bin/sh
# chain_model.sh N [same]: a model of N rods hanging in a chain, with absolute angles and a
# length and a mass of its own for each rod, or with "same" one length l and one mass m for all;
# the bodies' x, y are sums of sin and cos of earlier links.
n=$1
same=${2:-}
if [ "$same" = same ]; then echo "model ichain$n"; else echo "model chain$n"; fi
printf "coordinates"
i=1; while [ "$i" -le "$n" ]; do printf " th%d" "$i"; i=$((i + 1)); done
echo
if [ "$same" = same ]; then
	echo "parameters g=9.81 l=1 m=1"
else
	printf "parameters g=9.81"
	i=1; while [ "$i" -le "$n" ]; do printf " l%d=1 m%d=1" "$i" "$i"; i=$((i + 1)); done
	echo
fi
i=1; px=0; py=0
while [ "$i" -le "$n" ]; do
	if [ "$same" = same ]; then l=l; m=m; else l=l$i; m=m$i; fi
	echo "body b$i mass $m inertia $m*$l^2/12"
	echo "  x = $px + $l/2*sin(th$i)"
	echo "  y = $py - $l/2*cos(th$i)"
	echo "  phi = th$i"
	px="$px + $l*sin(th$i)"
	py="$py - $l*cos(th$i)"
	i=$((i + 1))
done
echo "gravity 0, -g"
