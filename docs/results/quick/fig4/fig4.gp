# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig4.gp` in this directory.
set terminal pngcairo size 1150,600 enhanced font 'DejaVu Sans,11'
set output 'fig4.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set title 'Reward per DT-update round (mean of 3 seeds, 95% CI shaded)'
set xlabel 'DT-update round (100 slots each)'
set ylabel 'reward (eq. 13)'
set key outside right center vertical
set xrange [1:200]
set yrange [36.5823477:59.52649]
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#56B4E9' notitle, 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 7 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#000000' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig4.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'PER-CDDPG', 'fig4.dat' index 2 using 1:2 with lines lw 1.6 dt 1 lc rgb '#009E73' title 'CDDPG', 'fig4.dat' index 3 using 1:2 with lines lw 1.6 dt 1 lc rgb '#CC79A7' title 'offline DDPG', 'fig4.dat' index 4 using 1:2 with lines lw 1.6 dt 2 lc rgb '#E69F00' title 'Average Allocation', 'fig4.dat' index 5 using 1:2 with lines lw 1.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig4.dat' index 6 using 1:2 with lines lw 1.6 dt 4 lc rgb '#6A3D9A' title 'DT-Opt', 'fig4.dat' index 7 using 1:2 with lines lw 1.6 dt 3 lc rgb '#777777' title 'Causal bound', 'fig4.dat' index 8 using 1:2 with lines lw 1.6 dt 3 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
set terminal svg size 1150,600 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig4.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set title 'Reward per DT-update round (mean of 3 seeds, 95% CI shaded)'
set xlabel 'DT-update round (100 slots each)'
set ylabel 'reward (eq. 13)'
set key outside right center vertical
set xrange [1:200]
set yrange [36.5823477:59.52649]
plot 'fig4.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig4.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig4.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#009E73' notitle, 'fig4.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#CC79A7' notitle, 'fig4.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#E69F00' notitle, 'fig4.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#56B4E9' notitle, 'fig4.dat' index 6 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#6A3D9A' notitle, 'fig4.dat' index 7 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#777777' notitle, 'fig4.dat' index 8 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#000000' notitle, 'fig4.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'FPER-CDDPG', 'fig4.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'PER-CDDPG', 'fig4.dat' index 2 using 1:2 with lines lw 1.6 dt 1 lc rgb '#009E73' title 'CDDPG', 'fig4.dat' index 3 using 1:2 with lines lw 1.6 dt 1 lc rgb '#CC79A7' title 'offline DDPG', 'fig4.dat' index 4 using 1:2 with lines lw 1.6 dt 2 lc rgb '#E69F00' title 'Average Allocation', 'fig4.dat' index 5 using 1:2 with lines lw 1.6 dt 2 lc rgb '#56B4E9' title '2K + Average Allocation', 'fig4.dat' index 6 using 1:2 with lines lw 1.6 dt 4 lc rgb '#6A3D9A' title 'DT-Opt', 'fig4.dat' index 7 using 1:2 with lines lw 1.6 dt 3 lc rgb '#777777' title 'Causal bound', 'fig4.dat' index 8 using 1:2 with lines lw 1.6 dt 3 lc rgb '#000000' title 'Oracle (myopic)'
unset multiplot
set output
