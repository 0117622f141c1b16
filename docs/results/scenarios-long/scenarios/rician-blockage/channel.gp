# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot channel.gp` in this directory.
# channel.png, .svg and channel-page.pdf: 7.16 in wide (IEEE double column); channel-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,342 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'channel.png'
set encoding utf8
set datafile missing 'NaN'
set border lw 0.5
set grid lc rgb '#d9d9d9' lw 0.3
set tics scale 0.5 font ',8'
set title font ',9'
set xlabel font ',8' offset 0,0.4
set ylabel font ',8' offset 1,0
set key font ',8'
unset key
set bars small
set pointsize 0.735
set multiplot title "Channel power gain h of world rician-blockage against Rayleigh fading (4000 slots × 4 users, seed 1)" font ',9'
set lmargin at screen 0.100558659
set rmargin at screen 0.313780261
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.0001:10]
set yrange [1e-05:1.5]
set xtics ("10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1, "10" 10)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(a) deep fades: P(h ≤ x)'
set xlabel 'channel power gain h'
set ylabel 'P(h ≤ x)'
plot 'channel_distribution.dat' using 1:2 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:4 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.433891993
set rmargin at screen 0.647113594
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.1:100]
set yrange [1e-05:1.5]
set xtics ("0.1" 0.1, "1" 1, "10" 10, "100" 100)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(b) strong gains: P(h > x)'
set xlabel 'channel power gain h'
set ylabel 'P(h > x)'
plot 'channel_distribution.dat' using 1:3 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:5 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.767225326
set rmargin at screen 0.980446927
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
unset logscale
set xrange [0:20]
set yrange [-0.25:1.05]
set xtics 5
set mxtics 5
set ytics 0.25
set mytics default
set title '(c) autocorrelation of h'
set xlabel 'lag (slots)'
set ylabel 'autocorrelation'
plot 'channel_autocorrelation.dat' using 1:2 with linespoints lw 1 pt 7 lc rgb '#1f77b4' notitle, '' using 1:3 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset grid
unset arrow
unset logscale
set xrange [0:1]
set yrange [0:1]
set lmargin at screen 0
set rmargin at screen 1
set bmargin at screen 0.789473684
set tmargin at screen 0.894736842
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#1f77b4' title 'this world (rician-blockage)', keyentry with lines lw 0.6 dt 2 lc rgb '#303030' title 'Rayleigh: Exp(1), independent slots'
unset multiplot
set output
reset
set terminal svg size 687,219 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'channel.svg'
set encoding utf8
set datafile missing 'NaN'
set border lw 0.5
set grid lc rgb '#d9d9d9' lw 0.3
set tics scale 0.5 font ',8'
set title font ',9'
set xlabel font ',8' offset 0,0.4
set ylabel font ',8' offset 1,0
set key font ',8'
unset key
set bars small
set pointsize 0.91
set multiplot title "Channel power gain h of world rician-blockage against Rayleigh fading (4000 slots × 4 users, seed 1)" font ',9'
set lmargin at screen 0.100558659
set rmargin at screen 0.313780261
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.0001:10]
set yrange [1e-05:1.5]
set xtics ("10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1, "10" 10)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(a) deep fades: P(h ≤ x)'
set xlabel 'channel power gain h'
set ylabel 'P(h ≤ x)'
plot 'channel_distribution.dat' using 1:2 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:4 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.433891993
set rmargin at screen 0.647113594
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.1:100]
set yrange [1e-05:1.5]
set xtics ("0.1" 0.1, "1" 1, "10" 10, "100" 100)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(b) strong gains: P(h > x)'
set xlabel 'channel power gain h'
set ylabel 'P(h > x)'
plot 'channel_distribution.dat' using 1:3 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:5 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.767225326
set rmargin at screen 0.980446927
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
unset logscale
set xrange [0:20]
set yrange [-0.25:1.05]
set xtics 5
set mxtics 5
set ytics 0.25
set mytics default
set title '(c) autocorrelation of h'
set xlabel 'lag (slots)'
set ylabel 'autocorrelation'
plot 'channel_autocorrelation.dat' using 1:2 with linespoints lw 1 pt 7 lc rgb '#1f77b4' notitle, '' using 1:3 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset grid
unset arrow
unset logscale
set xrange [0:1]
set yrange [0:1]
set lmargin at screen 0
set rmargin at screen 1
set bmargin at screen 0.789473684
set tmargin at screen 0.894736842
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#1f77b4' title 'this world (rician-blockage)', keyentry with lines lw 0.6 dt 2 lc rgb '#303030' title 'Rayleigh: Exp(1), independent slots'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,2.28in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'channel-page.pdf'
set encoding utf8
set datafile missing 'NaN'
set border lw 0.5
set grid lc rgb '#d9d9d9' lw 0.3
set tics scale 0.5 font ',8'
set title font ',9'
set xlabel font ',8' offset 0,0.4
set ylabel font ',8' offset 1,0
set key font ',8'
unset key
set bars small
set pointsize 0.35
set multiplot title "Channel power gain h of world rician-blockage against Rayleigh fading (4000 slots × 4 users, seed 1)" font ',9'
set lmargin at screen 0.100558659
set rmargin at screen 0.313780261
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.0001:10]
set yrange [1e-05:1.5]
set xtics ("10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1, "10" 10)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(a) deep fades: P(h ≤ x)'
set xlabel 'channel power gain h'
set ylabel 'P(h ≤ x)'
plot 'channel_distribution.dat' using 1:2 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:4 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.433891993
set rmargin at screen 0.647113594
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
set logscale xy
set xrange [0.1:100]
set yrange [1e-05:1.5]
set xtics ("0.1" 0.1, "1" 1, "10" 10, "100" 100)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(b) strong gains: P(h > x)'
set xlabel 'channel power gain h'
set ylabel 'P(h > x)'
plot 'channel_distribution.dat' using 1:3 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:5 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.767225326
set rmargin at screen 0.980446927
set bmargin at screen 0.184210526
set tmargin at screen 0.675438596
unset logscale
set xrange [0:20]
set yrange [-0.25:1.05]
set xtics 5
set mxtics 5
set ytics 0.25
set mytics default
set title '(c) autocorrelation of h'
set xlabel 'lag (slots)'
set ylabel 'autocorrelation'
plot 'channel_autocorrelation.dat' using 1:2 with linespoints lw 1 pt 7 lc rgb '#1f77b4' notitle, '' using 1:3 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset grid
unset arrow
unset logscale
set xrange [0:1]
set yrange [0:1]
set lmargin at screen 0
set rmargin at screen 1
set bmargin at screen 0.789473684
set tmargin at screen 0.894736842
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#1f77b4' title 'this world (rician-blockage)', keyentry with lines lw 0.6 dt 2 lc rgb '#303030' title 'Rayleigh: Exp(1), independent slots'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,5.56in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'channel-column.pdf'
set encoding utf8
set datafile missing 'NaN'
set border lw 0.5
set grid lc rgb '#d9d9d9' lw 0.3
set tics scale 0.5 font ',8'
set title font ',9'
set xlabel font ',8' offset 0,0.4
set ylabel font ',8' offset 1,0
set key font ',8'
unset key
set bars small
set pointsize 0.35
set multiplot title "Channel power gain h of world rician-blockage\nagainst Rayleigh (4000 slots × 4 users)" font ',9'
set lmargin at screen 0.205714286
set rmargin at screen 0.96
set bmargin at screen 0.651079137
set tmargin at screen 0.816546763
set logscale xy
set xrange [0.0001:10]
set yrange [1e-05:1.5]
set xtics ("10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1, "10" 10)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(a) deep fades: P(h ≤ x)'
set xlabel 'channel power gain h'
set ylabel 'P(h ≤ x)'
plot 'channel_distribution.dat' using 1:2 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:4 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.205714286
set rmargin at screen 0.96
set bmargin at screen 0.363309353
set tmargin at screen 0.528776978
set logscale xy
set xrange [0.1:100]
set yrange [1e-05:1.5]
set xtics ("0.1" 0.1, "1" 1, "10" 10, "100" 100)
set mxtics default
set ytics ("10^{-5}" 1e-05, "10^{-4}" 0.0001, "10^{-3}" 0.001, "10^{-2}" 0.01, "0.1" 0.1, "1" 1)
set mytics default
set title '(b) strong gains: P(h > x)'
set xlabel 'channel power gain h'
set ylabel 'P(h > x)'
plot 'channel_distribution.dat' using 1:3 with lines lw 1 lc rgb '#1f77b4' notitle, '' using 1:5 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
set lmargin at screen 0.205714286
set rmargin at screen 0.96
set bmargin at screen 0.0755395683
set tmargin at screen 0.241007194
unset logscale
set xrange [0:20]
set yrange [-0.25:1.05]
set xtics 5
set mxtics 5
set ytics 0.25
set mytics default
set title '(c) autocorrelation of h'
set xlabel 'lag (slots)'
set ylabel 'autocorrelation'
plot 'channel_autocorrelation.dat' using 1:2 with linespoints lw 1 pt 7 lc rgb '#1f77b4' notitle, '' using 1:3 with lines lw 0.6 dt 2 lc rgb '#303030' notitle
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset grid
unset arrow
unset logscale
set xrange [0:1]
set yrange [0:1]
set lmargin at screen 0
set rmargin at screen 1
set bmargin at screen 0.863309353
set tmargin at screen 0.931654676
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#1f77b4' title 'this world (rician-blockage)', keyentry with lines lw 0.6 dt 2 lc rgb '#303030' title 'Rayleigh: Exp(1), independent slots'
unset multiplot
set output
