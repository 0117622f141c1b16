# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig7.gp` in this directory.
# fig7.png, .svg and fig7-page.pdf: 7.16 in wide (IEEE double column); fig7-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,321 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig7.png'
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
set rmargin at screen 0.313780261
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(a) deadline T_{th}'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
set xtics (120, 150, 180)
set format x '%g'
unset mxtics
unset logscale x
set xrange [114:186]
unset logscale y
set yrange [-13.225249:62.8079659]
set mytics default
set ytics 20
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(b) fairness hfQoE_{th}'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
set xtics (0.95, 0.97, 0.99)
set format x '%g'
unset mxtics
unset logscale x
set xrange [0.946:0.994]
unset logscale y
set yrange [51.70839:57.1630524]
set mytics default
set ytics 2
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(c) compression ratio ω'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
set xtics (200, 300, 400)
set format x '%g'
unset mxtics
unset logscale x
set xrange [180:420]
unset logscale y
set yrange [7.74360865:60.8022459]
set mytics default
set ytics 20
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set bmargin at screen 0.887850467
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal svg size 687,205 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig7.svg'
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
set rmargin at screen 0.313780261
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(a) deadline T_{th}'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
set xtics (120, 150, 180)
set format x '%g'
unset mxtics
unset logscale x
set xrange [114:186]
unset logscale y
set yrange [-13.225249:62.8079659]
set mytics default
set ytics 20
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(b) fairness hfQoE_{th}'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
set xtics (0.95, 0.97, 0.99)
set format x '%g'
unset mxtics
unset logscale x
set xrange [0.946:0.994]
unset logscale y
set yrange [51.70839:57.1630524]
set mytics default
set ytics 2
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(c) compression ratio ω'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
set xtics (200, 300, 400)
set format x '%g'
unset mxtics
unset logscale x
set xrange [180:420]
unset logscale y
set yrange [7.74360865:60.8022459]
set mytics default
set ytics 20
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set bmargin at screen 0.887850467
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,2.14in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig7-page.pdf'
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
set rmargin at screen 0.313780261
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(a) deadline T_{th}'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
set xtics (120, 150, 180)
set format x '%g'
unset mxtics
unset logscale x
set xrange [114:186]
unset logscale y
set yrange [-13.225249:62.8079659]
set mytics default
set ytics 20
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(b) fairness hfQoE_{th}'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
set xtics (0.95, 0.97, 0.99)
set format x '%g'
unset mxtics
unset logscale x
set xrange [0.946:0.994]
unset logscale y
set yrange [51.70839:57.1630524]
set mytics default
set ytics 2
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.196261682
set tmargin at screen 0.76635514
set title '(c) compression ratio ω'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
set xtics (200, 300, 400)
set format x '%g'
unset mxtics
unset logscale x
set xrange [180:420]
unset logscale y
set yrange [7.74360865:60.8022459]
set mytics default
set ytics 20
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set bmargin at screen 0.887850467
set tmargin at screen 1
set key inside center center horizontal maxcols 4 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,3.22in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig7-column.pdf'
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
set bmargin at screen 0.627329193
set tmargin at screen 0.913043478
set title '(a) deadline T_{th}'
set xlabel 'T_{th} (ms)'
set ylabel 'reward (eq. 13)'
set xtics (120, 150, 180)
set format x '%g'
unset mxtics
unset logscale x
set xrange [114:186]
unset logscale y
set yrange [-13.225249:62.8079659]
set mytics default
set ytics 50
plot 'fig7-1.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-1.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-1.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-1.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.627329193
set tmargin at screen 0.913043478
set title '(b) fairness hfQoE_{th}'
set xlabel 'hfQoE_{th}'
set ylabel 'reward (eq. 13)'
set xtics (0.95, 0.97, 0.99)
set format x '%g'
unset mxtics
unset logscale x
set xrange [0.946:0.994]
unset logscale y
set yrange [51.70839:57.1630524]
set mytics default
set ytics 2
plot 'fig7-2.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-2.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-2.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-2.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.130434783
set tmargin at screen 0.416149068
set title '(c) compression ratio ω'
set xlabel 'ω (compression ratio)'
set ylabel 'reward (eq. 13)'
set xtics (200, 300, 400)
set format x '%g'
unset mxtics
unset logscale x
set xrange [180:420]
unset logscale y
set yrange [7.74360865:60.8022459]
set mytics default
set ytics 20
plot 'fig7-3.dat' index 0 using 1:2:3:4 with yerrorlines lw 1 dt 1 pt 7 lc rgb '#D55E00' notitle, 'fig7-3.dat' index 1 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#E69F00' notitle, 'fig7-3.dat' index 2 using 1:2:3:4 with yerrorlines lw 1 dt 2 pt 7 lc rgb '#56B4E9' notitle, 'fig7-3.dat' index 3 using 1:2:3:4 with yerrorlines lw 1 dt 4 pt 7 lc rgb '#6A3D9A' notitle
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
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.49689441
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with linespoints lw 1 dt 1 pt 7 lc rgb '#D55E00' title 'FPER-CDDPG', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#E69F00' title 'Average Allocation', keyentry with linespoints lw 1 dt 2 pt 7 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with linespoints lw 1 dt 4 pt 7 lc rgb '#6A3D9A' title 'DT-Opt'
unset multiplot
set output
