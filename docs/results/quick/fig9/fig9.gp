# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig9.gp` in this directory.
# fig9.png, .svg and fig9-page.pdf: 7.16 in wide (IEEE double column); fig9-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,573 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig9.png'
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
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(a) average latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:223.746794]
set ytics ("100" 100, "150" 150, "200" 200)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(b) latency of delivered FoVs'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:187.5]
set ytics ("100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(c) p95 latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [91.1568223:222375.226]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(d) delivery rate'
set xlabel 'f_{max} (GHz)'
set ylabel 'delivery rate'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig9-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(e) average QoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'QoE per user'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:15.5454419]
set mytics default
set ytics 5
plot 'fig9-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(f) hfQoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'hfQoE'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0.945949511:1.005]
set mytics default
set ytics 0.02
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set lmargin at screen 0.5
set rmargin at screen 0.75
set bmargin at screen 0
set tmargin at screen 0.497382199
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal svg size 687,367 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig9.svg'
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
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(a) average latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:223.746794]
set ytics ("100" 100, "150" 150, "200" 200)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(b) latency of delivered FoVs'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:187.5]
set ytics ("100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(c) p95 latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [91.1568223:222375.226]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(d) delivery rate'
set xlabel 'f_{max} (GHz)'
set ylabel 'delivery rate'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig9-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(e) average QoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'QoE per user'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:15.5454419]
set mytics default
set ytics 5
plot 'fig9-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(f) hfQoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'hfQoE'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0.945949511:1.005]
set mytics default
set ytics 0.02
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set lmargin at screen 0.5
set rmargin at screen 0.75
set bmargin at screen 0
set tmargin at screen 0.497382199
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,3.82in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig9-page.pdf'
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
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(a) average latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:223.746794]
set ytics ("100" 100, "150" 150, "200" 200)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(b) latency of delivered FoVs'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:187.5]
set ytics ("100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(c) p95 latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [91.1568223:222375.226]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.607329843
set tmargin at screen 0.926701571
set title '(d) delivery rate'
set xlabel 'f_{max} (GHz)'
set ylabel 'delivery rate'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig9-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(e) average QoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'QoE per user'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:15.5454419]
set mytics default
set ytics 5
plot 'fig9-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.109947644
set tmargin at screen 0.429319372
set title '(f) hfQoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'hfQoE'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0.945949511:1.005]
set mytics default
set ytics 0.02
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set lmargin at screen 0.5
set rmargin at screen 0.75
set bmargin at screen 0
set tmargin at screen 0.497382199
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,5.6in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig9-column.pdf'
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
set bmargin at screen 0.646428571
set tmargin at screen 0.810714286
set title '(a) average latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:223.746794]
set ytics ("100" 100, "150" 150, "200" 200)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.646428571
set tmargin at screen 0.810714286
set title '(b) latency of delivered FoVs'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [87.2941149:187.5]
set ytics ("100" 100, "150" 150)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.360714286
set tmargin at screen 0.525
set title '(c) p95 latency'
set xlabel 'f_{max} (GHz)'
set ylabel 'latency (ms)'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
set logscale y
set yrange [91.1568223:222375.226]
set ytics ("100" 100, "1000" 1000, "10^{4}" 10000, "10^{5}" 100000)
set mytics default
plot 150 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.360714286
set tmargin at screen 0.525
set title '(d) delivery rate'
set xlabel 'f_{max} (GHz)'
set ylabel 'delivery rate'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:1.005]
set mytics default
set ytics 0.5
plot 'fig9-4.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-4.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-4.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-4.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.075
set tmargin at screen 0.239285714
set title '(e) average QoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'QoE per user'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0:15.5454419]
set mytics default
set ytics 10
plot 'fig9-5.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-5.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-5.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-5.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.075
set tmargin at screen 0.239285714
set title '(f) hfQoE'
set xlabel 'f_{max} (GHz)'
set ylabel 'hfQoE'
set xtics (10, 15, 20)
set format x '%g'
unset mxtics
unset logscale x
set xrange [9:21]
unset logscale y
set yrange [0.945949511:1.005]
set mytics default
set ytics 0.02
plot 0.97 with lines dt 2 lw 0.6 lc rgb '#808080' notitle, 'fig9-6.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig9-6.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig9-6.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig9-6.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set bmargin at screen 0.857142857
set tmargin at screen 1
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines dt 2 lw 0.6 lc rgb '#808080' title 'threshold', keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
