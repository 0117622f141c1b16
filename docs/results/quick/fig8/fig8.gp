# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig8.gp` in this directory.
set terminal pngcairo size 1040,880 enhanced font 'DejaVu Sans,11'
set output 'fig8.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 2,2
unset logscale y
set yrange [30.6708349:567.725605]
set key top left box opaque
set title '(a) average latency (ms)'
set xlabel 'users K'
set ylabel 'average latency (ms)'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 150 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:1.005]
unset key
set title '(b) successful delivery rate'
set xlabel 'users K'
set ylabel 'successful delivery rate'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:15.5308666]
unset key
set title '(c) average QoE per user'
set xlabel 'users K'
set ylabel 'average QoE per user'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0.87300642:1.005]
unset key
set title '(d) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 0.97 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
set terminal svg size 1040,880 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig8.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 2,2
unset logscale y
set yrange [30.6708349:567.725605]
set key top left box opaque
set title '(a) average latency (ms)'
set xlabel 'users K'
set ylabel 'average latency (ms)'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 150 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:1.005]
unset key
set title '(b) successful delivery rate'
set xlabel 'users K'
set ylabel 'successful delivery rate'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:15.5308666]
unset key
set title '(c) average QoE per user'
set xlabel 'users K'
set ylabel 'average QoE per user'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0.87300642:1.005]
unset key
set title '(d) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set logscale x 2
set xtics 2
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 0.97 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
