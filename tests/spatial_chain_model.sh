#!/bin/sh
# spatial_chain_model.sh N: a model of N uniform rods hanging in a spatial chain on universal
# joints (about x, then about the rotated y), each rod with a length and a mass of its own; each
# rod's orientation is its parent's times the joint's, its centre the parent's lower end plus
# half of its own rod.
n=$1
echo "model schain$n"
printf "coordinates"
i=1; while [ "$i" -le "$n" ]; do printf " a%d b%d" "$i" "$i"; i=$((i + 1)); done
echo
printf "parameters g=9.81"
i=1; while [ "$i" -le "$n" ]; do printf " l%d=1 m%d=1" "$i" "$i"; i=$((i + 1)); done
echo
i=1
while [ "$i" -le "$n" ]; do
	echo "body r$i mass m$i inertia m$i*l$i^2/12, m$i*l$i^2/12, m$i*l$i^2/200"
	if [ "$i" = 1 ]; then
		echo "  R = rotx(a1) * roty(b1)"
		echo "  pos = R * (0, 0, -l1/2)"
	else
		j=$((i - 1))
		echo "  R = r$j.R * rotx(a$i) * roty(b$i)"
		echo "  pos = r$j.pos + r$j.R * (0, 0, -l$j/2) + R * (0, 0, -l$i/2)"
	fi
	i=$((i + 1))
done
echo "gravity 0, 0, -g"
