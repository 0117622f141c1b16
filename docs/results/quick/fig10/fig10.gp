# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig10.gp` in this directory.
set terminal pngcairo size 1040,880 enhanced font 'DejaVu Sans,11'
set output 'fig10.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 2,2
unset logscale y
set yrange [119.89336:164.156006]
set key top left box opaque
set title '(a) average latency (ms)'
set xlabel 'B_{max} (MHz)'
set ylabel 'average latency (ms)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 150 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig10-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:1.005]
unset key
set title '(b) successful delivery rate'
set xlabel 'B_{max} (MHz)'
set ylabel 'successful delivery rate'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig10-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:15.4880458]
unset key
set title '(c) average QoE per user'
set xlabel 'B_{max} (MHz)'
set ylabel 'average QoE per user'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig10-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0.937388774:1.005]
unset key
set title '(d) hfQoE'
set xlabel 'B_{max} (MHz)'
set ylabel 'hfQoE'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 0.97 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig10-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
set terminal svg size 1040,880 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig10.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 2,2
unset logscale y
set yrange [119.89336:164.156006]
set key top left box opaque
set title '(a) average latency (ms)'
set xlabel 'B_{max} (MHz)'
set ylabel 'average latency (ms)'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 150 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig10-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:1.005]
unset key
set title '(b) successful delivery rate'
set xlabel 'B_{max} (MHz)'
set ylabel 'successful delivery rate'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig10-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0:15.4880458]
unset key
set title '(c) average QoE per user'
set xlabel 'B_{max} (MHz)'
set ylabel 'average QoE per user'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 'fig10-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset logscale y
set yrange [0.937388774:1.005]
unset key
set title '(d) hfQoE'
set xlabel 'B_{max} (MHz)'
set ylabel 'hfQoE'
unset logscale x
set xtics autofreq
set offsets graph 0.04, graph 0.04, graph 0.08, graph 0.08
plot 0.97 with lines dt 2 lw 1.2 lc rgb '#808080' title 'threshold (T_{th}, hfQoE_{th})', 'fig10-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1.6 dt 1 pt 7 ps 0.9 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig10-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#E69F00' title 'Average Allocation', 'fig10-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1.6 dt 2 pt 7 ps 0.9 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig10-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1.6 dt 3 pt 7 ps 0.9 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
