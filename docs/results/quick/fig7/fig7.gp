# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig7.gp` in this directory.
set terminal pngcairo size 1560,440 enhanced font 'DejaVu Sans,11'
set output 'fig7.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,3
unset logscale y
set yrange [-13.2406625:62.7489444]
set key top left box opaque
set title '(a) reward (eq. 13)'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [52.183422:57.841942]
unset key
set title '(b) reward (eq. 13)'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [-3.53885252:61.8510693]
unset key
set title '(c) reward (eq. 13)'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
set terminal svg size 1560,440 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig7.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,3
unset logscale y
set yrange [-13.2406625:62.7489444]
set key top left box opaque
set title '(a) reward (eq. 13)'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [52.183422:57.841942]
unset key
set title '(b) reward (eq. 13)'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [-3.53885252:61.8510693]
unset key
set title '(c) reward (eq. 13)'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
