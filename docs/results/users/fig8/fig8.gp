# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig8.gp` in this directory.
# fig8.png, .svg and fig8-page.pdf: 7.16 in wide (IEEE double column); fig8-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,627 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig8.png'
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
set multiplot
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(a) latency: finite T_k'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:2634.68567]
set ytics ("100" 100, "200" 200, "500" 500, "1000" 1000, "2000" 2000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-1.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(b) delivered FoVs only'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:187.5]
set ytics ("70" 70, "100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-2.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(c) p95: all (user, slot)'
set xlabel 'users K'
set ylabel 'p95 (ms), lost at cap'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [55.3987543:1250000]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000, "10^{6}" 1000000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-3.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(d) delivery rate'
set xlabel 'users K'
set ylabel 'delivery rate'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-4.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(e) average QoE'
set xlabel 'users K'
set ylabel 'QoE per user'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:15.5768939]
set mytics default
set ytics 5
plot 'fig8-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-5.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(f) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.837703533:1.005]
set mytics default
set ytics 0.05
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-6.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(g) fairness of deliveries'
set xlabel 'users K'
set ylabel 'Jain''s index'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.333215776:1.005]
set mytics default
set ytics 0.2
plot 'fig8-7.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-7.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-7.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-7.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-7.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(h) starved users'
set xlabel 'users K'
set ylabel 'users per round'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:69.12]
set mytics default
set ytics 20
plot 'fig8-8.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-8.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-8.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-8.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-8.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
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
set bmargin at screen 0.909090909
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt', keyentry with linespoints lw 1 dt 3 pt 7 lc rgb '#000000' title 'Oracle (myopic)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#6A3D9A' title 'DT-Opt (fair)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#D55E00' title 'FPER-CDDPG (fair)'
unset multiplot
set output
reset
set terminal svg size 687,401 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig8.svg'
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
set multiplot
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(a) latency: finite T_k'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:2634.68567]
set ytics ("100" 100, "200" 200, "500" 500, "1000" 1000, "2000" 2000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-1.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(b) delivered FoVs only'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:187.5]
set ytics ("70" 70, "100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-2.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(c) p95: all (user, slot)'
set xlabel 'users K'
set ylabel 'p95 (ms), lost at cap'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [55.3987543:1250000]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000, "10^{6}" 1000000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-3.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(d) delivery rate'
set xlabel 'users K'
set ylabel 'delivery rate'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-4.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(e) average QoE'
set xlabel 'users K'
set ylabel 'QoE per user'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:15.5768939]
set mytics default
set ytics 5
plot 'fig8-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-5.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(f) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.837703533:1.005]
set mytics default
set ytics 0.05
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-6.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(g) fairness of deliveries'
set xlabel 'users K'
set ylabel 'Jain''s index'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.333215776:1.005]
set mytics default
set ytics 0.2
plot 'fig8-7.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-7.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-7.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-7.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-7.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(h) starved users'
set xlabel 'users K'
set ylabel 'users per round'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:69.12]
set mytics default
set ytics 20
plot 'fig8-8.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-8.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-8.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-8.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-8.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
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
set bmargin at screen 0.909090909
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt', keyentry with linespoints lw 1 dt 3 pt 7 lc rgb '#000000' title 'Oracle (myopic)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#6A3D9A' title 'DT-Opt (fair)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#D55E00' title 'FPER-CDDPG (fair)'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,4.18in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig8-page.pdf'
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
set multiplot
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(a) latency: finite T_k'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:2634.68567]
set ytics ("100" 100, "200" 200, "500" 500, "1000" 1000, "2000" 2000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-1.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(b) delivered FoVs only'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:187.5]
set ytics ("70" 70, "100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-2.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(c) p95: all (user, slot)'
set xlabel 'users K'
set ylabel 'p95 (ms), lost at cap'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [55.3987543:1250000]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000, "10^{6}" 1000000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-3.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.555023923
set tmargin at screen 0.846889952
set title '(d) delivery rate'
set xlabel 'users K'
set ylabel 'delivery rate'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-4.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(e) average QoE'
set xlabel 'users K'
set ylabel 'QoE per user'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:15.5768939]
set mytics default
set ytics 5
plot 'fig8-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-5.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(f) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.837703533:1.005]
set mytics default
set ytics 0.05
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-6.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(g) fairness of deliveries'
set xlabel 'users K'
set ylabel 'Jain''s index'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.333215776:1.005]
set mytics default
set ytics 0.2
plot 'fig8-7.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-7.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-7.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-7.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-7.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.100478469
set tmargin at screen 0.392344498
set title '(h) starved users'
set xlabel 'users K'
set ylabel 'users per round'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:69.12]
set mytics default
set ytics 20
plot 'fig8-8.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-8.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-8.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-8.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-8.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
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
set bmargin at screen 0.909090909
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt', keyentry with linespoints lw 1 dt 3 pt 7 lc rgb '#000000' title 'Oracle (myopic)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#6A3D9A' title 'DT-Opt (fair)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#D55E00' title 'FPER-CDDPG (fair)'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,7.62in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig8-column.pdf'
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
set multiplot
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.68503937
set tmargin at screen 0.805774278
set title '(a) latency: finite T_k'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:2634.68567]
set ytics ("100" 100, "200" 200, "500" 500, "1000" 1000, "2000" 2000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-1.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-1.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.68503937
set tmargin at screen 0.805774278
set title '(b) delivered FoVs only'
set xlabel 'users K'
set ylabel 'latency (ms)'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [53.4843138:187.5]
set ytics ("70" 70, "100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-2.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-2.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.475065617
set tmargin at screen 0.595800525
set title '(c) p95: all (user, slot)'
set xlabel 'users K'
set ylabel 'p95 (ms), lost at cap'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
set logscale y
set yrange [55.3987543:1250000]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000, "10^{6}" 1000000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-3.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-3.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.475065617
set tmargin at screen 0.595800525
set title '(d) delivery rate'
set xlabel 'users K'
set ylabel 'delivery rate'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig8-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-4.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-4.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.265091864
set tmargin at screen 0.385826772
set title '(e) average QoE'
set xlabel 'users K'
set ylabel 'QoE per user'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:15.5768939]
set mytics default
set ytics 10
plot 'fig8-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-5.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-5.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.265091864
set tmargin at screen 0.385826772
set title '(f) hfQoE'
set xlabel 'users K'
set ylabel 'hfQoE'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.837703533:1.005]
set mytics default
set ytics 0.1
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig8-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-6.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-6.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.0551181102
set tmargin at screen 0.175853018
set title '(g) fairness of deliveries'
set xlabel 'users K'
set ylabel 'Jain''s index'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0.333215776:1.005]
set mytics default
set ytics 0.25
plot 'fig8-7.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-7.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-7.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-7.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-7.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-7.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.0551181102
set tmargin at screen 0.175853018
set title '(h) starved users'
set xlabel 'users K'
set ylabel 'users per round'
set xtics (2, 4, 8, 16, 32, 64)
set format x '%g'
unset mxtics
set logscale x 2
set xrange [1.53846154:83.2]
unset logscale y
set yrange [0:69.12]
set mytics default
set ytics 25
plot 'fig8-8.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig8-8.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig8-8.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig8-8.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 4 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 7 lc rgb '#000000' notitle, 'fig8-8.dat' index 5 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#6A3D9A' notitle, 'fig8-8.dat' index 6 using 1:2:3:4 with yerrorlines lw 1 dt 3 pt 6 lc rgb '#D55E00' notitle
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
set bmargin at screen 0.839895013
set tmargin at screen 1
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt', keyentry with linespoints lw 1 dt 3 pt 7 lc rgb '#000000' title 'Oracle (myopic)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#6A3D9A' title 'DT-Opt (fair)', keyentry with linespoints lw 1 dt 3 pt 6 lc rgb '#D55E00' title 'FPER-CDDPG (fair)'
unset multiplot
set output
