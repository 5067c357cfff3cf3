# Planar pictures are drawn as before 3-D models came: the strip scripts of the biped (a walker on its slope, offset by the origin) and of the four-bar (its ground pivot) are byte for byte those of the program before (below, its output kept with the temporaries' random names as X)
# needs: gnuplot apt-get install gnuplot-nox
# setup: sed -n '/^#!biped/,/^#!fourbar/p' $CASE | sed '1d;$d' >$W/biped.want
# setup: sed -n '/^#!fourbar/,$p' $CASE | sed '1d' >$W/fourbar.want
# run: $EOMSIM biped --t-end 0.3 --quiet --snapshots 3 --method lagrange --strip $W/s.png --plot-script $W/b.gp && $EOMSIM fourbar --t-end 0.3 --quiet --snapshots 3 --method lagrange --strip $W/s.png --plot-script $W/f.gp
# then: sed -E 's/\.[A-Za-z0-9]{6}\.part/.X.part/g; s|'$W'/||g' $W/b.gp | cmp - $W/biped.want
# then: sed -E 's/\.[A-Za-z0-9]{6}\.part/.X.part/g; s|'$W'/||g' $W/f.gp | cmp - $W/fourbar.want
#!biped
# ---- the strip: s.png
set terminal pngcairo size 430,420 font ',10'
set output '.s.png.X.part'
set termoption noenhanced
unset key
unset border
unset xtics
unset ytics
set lmargin at screen 0.04651
set rmargin at screen 0.95349
set bmargin at screen 0.09524
set tmargin at screen 0.85714
set xrange [-0.235647814:1.17823907]
set yrange [-0.0813543076:1.07875801]
set title "biped (lagrange): 3 snapshots evenly over t = 0 .. 0.3 s\ndots: centres of mass, diamonds: points; lines: between them at fixed distances (a square: the origin as a joint); grey: the ground"
set label 1 't = 0 s' at first 0, screen 0.05238 center
set label 2 't = 0.15 s' at first 0.471295627, screen 0.05238 center
set label 3 't = 0.3 s' at first 0.942591255, screen 0.05238 center
plot '-' with lines lw 3 lc rgb '#a0a0a0' notitle, '-' with lines lw 3 lc rgb '#2b4f81' notitle, '-' with points pt 7 ps 1.4 lc rgb '#c0392b' notitle, '-' with points pt 5 ps 1.1 lc rgb 'black' notitle, '-' with points pt 13 ps 1.2 lc rgb '#1b7a1b' notitle
-0.212083032 0.0087171428
0.212083032 -0.0125088517

0.259212595 0.0087171428
0.68337866 -0.0125088517

0.730508223 0.0087171428
1.15467429 -0.0125088517

e
-0.0378854862 0
-0.0128959016 0.49937513

-0.0128959016 0.49937513
0.0120936831 0.99875026

-0.0378854862 0
-0.0128959016 0.49937513

0.0120936831 0.99875026
-0.0128959016 0.49937513

0.433410141 0
0.461403481 0.499215758

0.461403481 0.499215758
0.48939682 0.998431516

0.438685326 -0.000281828607
0.464041073 0.499074844

0.48939682 0.998431516
0.464041073 0.499074844

0.904705769 0
0.942591255 0.498562624

0.942591255 0.498562624
0.980476741 0.997125248

0.925213323 -0.00134656186
0.952845032 0.497889343

0.980476741 0.997125248
0.952845032 0.497889343

e
-0.0128959016 0.49937513
0.0120936831 0.99875026
-0.0128959016 0.49937513
0.461403481 0.499215758
0.48939682 0.998431516
0.464041073 0.499074844
0.942591255 0.498562624
0.980476741 0.997125248
0.952845032 0.497889343
e
-0.0378854862 0
0.433410141 0
0.904705769 0
e
-0.0378854862 0
0.438685326 -0.000281828607
0.925213323 -0.00134656186
e
#!fourbar
# ---- the strip: s.png
set terminal pngcairo size 1214,420 font ',10'
set output '.s.png.X.part'
set termoption noenhanced
unset key
unset border
unset xtics
unset ytics
set lmargin at screen 0.01647
set rmargin at screen 0.98353
set bmargin at screen 0.09524
set tmargin at screen 0.85714
set xrange [-0.592313777:2.96156888]
set yrange [-0.087635685:0.881697638]
set title "fourbar (lagrange): 3 snapshots evenly over t = 0 .. 0.3 s\ndots: centres of mass, diamonds: points; lines: between them at fixed distances (squares: the origin and the ground's pivots as joints); grey: y = 0"
set label 1 't = 0 s' at first 0, screen 0.05238 center
set label 2 't = 0.15 s' at first 1.18462755, screen 0.05238 center
set label 3 't = 0.3 s' at first 2.36925511, screen 0.05238 center
plot '-' with lines lw 3 lc rgb '#a0a0a0' notitle, '-' with lines lw 3 lc rgb '#2b4f81' notitle, '-' with points pt 7 ps 1.4 lc rgb '#c0392b' notitle, '-' with points pt 5 ps 1.1 lc rgb 'black' notitle, '-' with points pt 13 ps 1.2 lc rgb '#1b7a1b' notitle
-0.533082399 0
0.533082399 0

0.651545155 0
1.71770995 0

1.83617271 0
2.90233751 0

e
-0.510615325 0
-0.429569979 0.126220648

-0.348524633 0.252441295
-0.429569979 0.126220648

-0.348524633 0.252441295
0.0698592686 0.526220241

0.48824317 0.799999186
0.0698592686 0.526220241

0.48824317 0.799999186
0.488813923 0.399999593

0.489384675 0
0.488813923 0.399999593

0.674012229 0
0.779963705 0.106180435

0.885915181 0.212360869
0.779963705 0.106180435

0.885915181 0.212360869
1.29057903 0.506039553

1.69524288 0.799718238
1.29057903 0.506039553

1.69524288 0.799718238
1.68462755 0.399859119

1.67401223 0
1.68462755 0.399859119

1.85863978 0
2.0086104 -0.0029686165

2.15858103 -0.005937233
2.0086104 -0.0029686165

2.15858103 -0.005937233
2.45877777 0.393915131

2.75897452 0.793767495
2.45877777 0.393915131

2.75897452 0.793767495
2.80880715 0.396883747

2.85863978 0
2.80880715 0.396883747

e
-0.429569979 0.126220648
0.0698592686 0.526220241
0.488813923 0.399999593
0.779963705 0.106180435
1.29057903 0.506039553
1.68462755 0.399859119
2.0086104 -0.0029686165
2.45877777 0.393915131
2.80880715 0.396883747
e
-0.510615325 0
0.489384675 0
0.674012229 0
1.67401223 0
1.85863978 0
2.85863978 0
e
-0.348524633 0.252441295
0.48824317 0.799999186
0.885915181 0.212360869
1.69524288 0.799718238
2.15858103 -0.005937233
2.75897452 0.793767495
e
