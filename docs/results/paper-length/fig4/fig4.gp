# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig4.gp` in this directory.
# fig4.png, .svg and fig4-page.pdf: 7.16 in wide (IEEE double column); fig4-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,486 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig4.png'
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
set multiplot title "Reward per DT-update round: 100-round moving average of the mean of 5 seeds; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'FPER-CDDPG'
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1 dt 1 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'PER-CDDPG'
plot 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 1 using 1:2 with lines lw 1 dt 1 lc rgb '#0072B2' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'CDDPG'
plot 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 2 using 1:2 with lines lw 1 dt 1 lc rgb '#009E73' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'offline DDPG'
plot 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 3 using 1:2 with lines lw 1 dt 1 lc rgb '#CC79A7' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set title 'Average Allocation'
plot 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 4 using 1:2 with lines lw 1 dt 2 lc rgb '#E69F00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'DT-Opt'
plot 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 6 using 1:2 with lines lw 1 dt 4 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'Oracle (myopic)'
plot 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#000000' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:2 with lines lw 1 dt 3 lc rgb '#000000' notitle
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
set lmargin at screen 0.75
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.462962963
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#404040' title 'algorithm of the panel', keyentry with filledcurves fs transparent solid 0.2 lc rgb '#404040' title '95% CI', keyentry with lines lw 0.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with lines lw 0.6 dt 3 lc rgb '#777777' title 'Causal bound'
unset multiplot
set output
reset
set terminal svg size 687,311 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig4.svg'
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
set multiplot title "Reward per DT-update round: 100-round moving average of the mean of 5 seeds; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'FPER-CDDPG'
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1 dt 1 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'PER-CDDPG'
plot 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 1 using 1:2 with lines lw 1 dt 1 lc rgb '#0072B2' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'CDDPG'
plot 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 2 using 1:2 with lines lw 1 dt 1 lc rgb '#009E73' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'offline DDPG'
plot 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 3 using 1:2 with lines lw 1 dt 1 lc rgb '#CC79A7' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set title 'Average Allocation'
plot 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 4 using 1:2 with lines lw 1 dt 2 lc rgb '#E69F00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'DT-Opt'
plot 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 6 using 1:2 with lines lw 1 dt 4 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'Oracle (myopic)'
plot 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#000000' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:2 with lines lw 1 dt 3 lc rgb '#000000' notitle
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
set lmargin at screen 0.75
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.462962963
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#404040' title 'algorithm of the panel', keyentry with filledcurves fs transparent solid 0.2 lc rgb '#404040' title '95% CI', keyentry with lines lw 0.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with lines lw 0.6 dt 3 lc rgb '#777777' title 'Causal bound'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,3.24in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig4-page.pdf'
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
set multiplot title "Reward per DT-update round: 100-round moving average of the mean of 5 seeds; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'FPER-CDDPG'
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1 dt 1 lc rgb '#D55E00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'PER-CDDPG'
plot 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 1 using 1:2 with lines lw 1 dt 1 lc rgb '#0072B2' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'CDDPG'
plot 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 2 using 1:2 with lines lw 1 dt 1 lc rgb '#009E73' notitle
set lmargin at screen 0.819832402
set rmargin at screen 0.980446927
set bmargin at screen 0.592592593
set tmargin at screen 0.845679012
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'offline DDPG'
plot 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 3 using 1:2 with lines lw 1 dt 1 lc rgb '#CC79A7' notitle
set lmargin at screen 0.0698324022
set rmargin at screen 0.230446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set title 'Average Allocation'
plot 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 4 using 1:2 with lines lw 1 dt 2 lc rgb '#E69F00' notitle
set lmargin at screen 0.319832402
set rmargin at screen 0.480446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'DT-Opt'
plot 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 6 using 1:2 with lines lw 1 dt 4 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.569832402
set rmargin at screen 0.730446927
set bmargin at screen 0.12962963
set tmargin at screen 0.382716049
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'Oracle (myopic)'
plot 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#000000' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:2 with lines lw 1 dt 3 lc rgb '#000000' notitle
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
set lmargin at screen 0.75
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.462962963
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#404040' title 'algorithm of the panel', keyentry with filledcurves fs transparent solid 0.2 lc rgb '#404040' title '95% CI', keyentry with lines lw 0.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with lines lw 0.6 dt 3 lc rgb '#777777' title 'Causal bound'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,5.18in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig4-column.pdf'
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
set multiplot title "Reward per round: 100-round moving average\nof the mean of 5 seeds; shaded: its 95% CI" font ',9'
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.776061776
set tmargin at screen 0.876447876
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'FPER-CDDPG'
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1 dt 1 lc rgb '#D55E00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.776061776
set tmargin at screen 0.876447876
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'PER-CDDPG'
plot 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 1 using 1:2 with lines lw 1 dt 1 lc rgb '#0072B2' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.544401544
set tmargin at screen 0.644787645
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'CDDPG'
plot 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 2 using 1:2 with lines lw 1 dt 1 lc rgb '#009E73' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.544401544
set tmargin at screen 0.644787645
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
unset ylabel
set title 'offline DDPG'
plot 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 3 using 1:2 with lines lw 1 dt 1 lc rgb '#CC79A7' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.312741313
set tmargin at screen 0.413127413
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
unset xlabel
set ylabel 'reward (eq. 13)'
set title 'Average Allocation'
plot 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 4 using 1:2 with lines lw 1 dt 2 lc rgb '#E69F00' notitle
set lmargin at screen 0.642857143
set rmargin at screen 0.96
set bmargin at screen 0.312741313
set tmargin at screen 0.413127413
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
unset ylabel
set title 'DT-Opt'
plot 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 6 using 1:2 with lines lw 1 dt 4 lc rgb '#6A3D9A' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.46
set bmargin at screen 0.0810810811
set tmargin at screen 0.181467181
set xrange [1:5000]
set yrange [52.6837814:57.769501]
set xtics 2000
set ytics 2
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set title 'Oracle (myopic)'
plot 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#000000' notitle, 'fig4.dat' index 5 using 1:2 with lines lw 0.6 dt 2 lc rgb '#56B4E9' notitle, 'fig4.dat' index 7 using 1:2 with lines lw 0.6 dt 3 lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:2 with lines lw 1 dt 3 lc rgb '#000000' notitle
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
set tmargin at screen 0.231660232
set key inside center center horizontal maxcols 1 Left reverse samplen 1.5 spacing 1 width -3 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#404040' title 'algorithm of the panel', keyentry with filledcurves fs transparent solid 0.2 lc rgb '#404040' title '95% CI', keyentry with lines lw 0.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', keyentry with lines lw 0.6 dt 3 lc rgb '#777777' title 'Causal bound'
unset multiplot
set output
