# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig5.gp` in this directory.
# fig5.png, .svg and fig5-page.pdf: 7.16 in wide (IEEE double column); fig5-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,597 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig5.png'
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
set multiplot title "Mean over the last 100 rounds and 5 seeds, 95% CI; dashed: T_{th}, hfQoE_{th}" font ',9'
unset key
set yrange [-0.6:8.6]
set grid xtics ytics
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(a) latency (ms)'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [129.60387:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-1.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-1.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-1.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-1.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-1.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-1.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-1.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-1.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-1.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(b) delivered (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [129.382253:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-2.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-2.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-2.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-2.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-2.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-2.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-2.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-2.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-2.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.61424581
set rmargin at screen 0.78198324
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(c) p95 (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [135.328988:153]
set mxtics default
set xtics 5
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-3.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-3.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-3.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-3.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-3.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-3.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-3.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-3.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-3.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.812709497
set rmargin at screen 0.980446927
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(d) delivery rate'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.970875:1.005]
set mxtics default
set xtics 0.01
unset arrow
plot 'fig5-4.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-4.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-4.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-4.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-4.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-4.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-4.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-4.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-4.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(e) QoE per user'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [13.1600551:14.5101131]
set mxtics default
set xtics 0.5
unset arrow
plot 'fig5-5.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-5.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-5.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-5.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-5.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-5.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-5.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-5.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-5.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(f) hfQoE'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.950005909:1.005]
set mxtics default
set xtics 0.02
unset arrow
set arrow from first 0.97, graph 0 to first 0.97, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-6.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-6.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-6.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-6.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-6.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-6.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-6.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-6.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-6.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
unset multiplot
set output
reset
set terminal svg size 687,382 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig5.svg'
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
set multiplot title "Mean over the last 100 rounds and 5 seeds, 95% CI; dashed: T_{th}, hfQoE_{th}" font ',9'
unset key
set yrange [-0.6:8.6]
set grid xtics ytics
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(a) latency (ms)'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [129.60387:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-1.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-1.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-1.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-1.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-1.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-1.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-1.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-1.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-1.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(b) delivered (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [129.382253:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-2.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-2.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-2.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-2.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-2.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-2.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-2.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-2.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-2.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.61424581
set rmargin at screen 0.78198324
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(c) p95 (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [135.328988:153]
set mxtics default
set xtics 5
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-3.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-3.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-3.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-3.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-3.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-3.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-3.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-3.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-3.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.812709497
set rmargin at screen 0.980446927
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(d) delivery rate'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.970875:1.005]
set mxtics default
set xtics 0.01
unset arrow
plot 'fig5-4.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-4.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-4.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-4.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-4.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-4.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-4.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-4.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-4.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(e) QoE per user'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [13.1600551:14.5101131]
set mxtics default
set xtics 0.5
unset arrow
plot 'fig5-5.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-5.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-5.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-5.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-5.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-5.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-5.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-5.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-5.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(f) hfQoE'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.950005909:1.005]
set mxtics default
set xtics 0.02
unset arrow
set arrow from first 0.97, graph 0 to first 0.97, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-6.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-6.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-6.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-6.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-6.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-6.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-6.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-6.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-6.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,3.98in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig5-page.pdf'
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
set multiplot title "Mean over the last 100 rounds and 5 seeds, 95% CI; dashed: T_{th}, hfQoE_{th}" font ',9'
unset key
set yrange [-0.6:8.6]
set grid xtics ytics
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(a) latency (ms)'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [129.60387:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-1.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-1.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-1.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-1.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-1.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-1.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-1.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-1.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-1.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(b) delivered (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [129.382253:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-2.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-2.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-2.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-2.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-2.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-2.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-2.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-2.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-2.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.61424581
set rmargin at screen 0.78198324
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(c) p95 (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [135.328988:153]
set mxtics default
set xtics 5
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-3.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-3.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-3.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-3.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-3.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-3.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-3.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-3.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-3.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.812709497
set rmargin at screen 0.980446927
set bmargin at screen 0.545226131
set tmargin at screen 0.874371859
set title '(d) delivery rate'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.970875:1.005]
set mxtics default
set xtics 0.01
unset arrow
plot 'fig5-4.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-4.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-4.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-4.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-4.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-4.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-4.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-4.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-4.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.217318436
set rmargin at screen 0.385055866
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(e) QoE per user'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [13.1600551:14.5101131]
set mxtics default
set xtics 0.5
unset arrow
plot 'fig5-5.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-5.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-5.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-5.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-5.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-5.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-5.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-5.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-5.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.415782123
set rmargin at screen 0.583519553
set bmargin at screen 0.0753768844
set tmargin at screen 0.404522613
set title '(f) hfQoE'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.950005909:1.005]
set mxtics default
set xtics 0.02
unset arrow
set arrow from first 0.97, graph 0 to first 0.97, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-6.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-6.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-6.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-6.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-6.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-6.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-6.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-6.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-6.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,5.99in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig5-column.pdf'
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
set multiplot title "Mean over the last 100 rounds and 5 seeds, 95% CI;\ndashed: T_{th}, hfQoE_{th}" font ',9'
unset key
set yrange [-0.6:8.6]
set grid xtics ytics
set title font ',8'
set lmargin at screen 0.444571429
set rmargin at screen 0.670857143
set bmargin at screen 0.674457429
set tmargin at screen 0.893155259
set title '(a) latency (ms)'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [129.60387:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-1.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-1.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-1.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-1.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-1.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-1.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-1.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-1.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-1.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.733714286
set rmargin at screen 0.96
set bmargin at screen 0.674457429
set tmargin at screen 0.893155259
set title '(b) delivered (ms)'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [129.382253:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-2.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-2.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-2.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-2.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-2.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-2.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-2.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-2.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-2.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.444571429
set rmargin at screen 0.670857143
set bmargin at screen 0.362270451
set tmargin at screen 0.58096828
set title '(c) p95 (ms)'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [135.328988:153]
set mxtics default
set xtics 10
unset arrow
set arrow from first 150, graph 0 to first 150, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-3.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-3.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-3.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-3.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-3.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-3.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-3.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-3.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-3.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.733714286
set rmargin at screen 0.96
set bmargin at screen 0.362270451
set tmargin at screen 0.58096828
set title '(d) delivery rate'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.970875:1.005]
set mxtics default
set xtics 0.02
unset arrow
plot 'fig5-4.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-4.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-4.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-4.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-4.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-4.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-4.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-4.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-4.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.444571429
set rmargin at screen 0.670857143
set bmargin at screen 0.0500834725
set tmargin at screen 0.268781302
set title '(e) QoE per user'
unset xlabel
set ytics ('FPER-CDDPG' 8, 'PER-CDDPG' 7, 'CDDPG' 6, 'offline DDPG' 5, 'Average Allocation' 4, '2K + Average Allocation' 3, 'DT-Opt' 2, 'Causal bound' 1, 'Oracle (myopic)' 0)
unset logscale x
set xrange [13.1600551:14.5101131]
set mxtics default
set xtics 0.5
unset arrow
plot 'fig5-5.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-5.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-5.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-5.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-5.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-5.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-5.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-5.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-5.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
set lmargin at screen 0.733714286
set rmargin at screen 0.96
set bmargin at screen 0.0500834725
set tmargin at screen 0.268781302
set title '(f) hfQoE'
unset xlabel
set ytics 1 format ''
unset logscale x
set xrange [0.950005909:1.005]
set mxtics default
set xtics 0.02
unset arrow
set arrow from first 0.97, graph 0 to first 0.97, graph 1 nohead dt 2 lw 0.6 lc rgb '#808080' back
plot 'fig5-6.dat' index 0 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#D55E00' notitle, 'fig5-6.dat' index 1 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#0072B2' notitle, 'fig5-6.dat' index 2 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#009E73' notitle, 'fig5-6.dat' index 3 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#CC79A7' notitle, 'fig5-6.dat' index 4 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#E69F00' notitle, 'fig5-6.dat' index 5 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#56B4E9' notitle, 'fig5-6.dat' index 6 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#6A3D9A' notitle, 'fig5-6.dat' index 7 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#777777' notitle, 'fig5-6.dat' index 8 using 2:1:3:4 with xerrorbars lw 1 pt 7 lc rgb '#000000' notitle
unset multiplot
set output
