# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig6.gp` in this directory.
# fig6.png, .svg and fig6-page.pdf: 7.16 in wide (IEEE double column); fig6-column.pdf: 3.5 in
# (single column). Text 8 pt, titles 9 pt at that size.
reset
set terminal pngcairo size 1074,347 enhanced font 'DejaVu Sans,8' fontscale 1.5625 linewidth 1.5625
set output 'fig6.png'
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
set multiplot title "FPER-CDDPG, reward per round: 10-round moving average; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.313780261
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(a) β1 (degree of prioritisation)'
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(b) β2 (importance-sampling correction)'
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#56B4E9' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:2 with lines lw 1 lc rgb '#56B4E9' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(c) μ (freshness discount)'
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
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
set rmargin at screen 0.333333333
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_1 = 0.3', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_1 = 0.5', keyentry with lines lw 1 lc rgb '#009E73' title 'β_1 = 0.7', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_1 = 0.9', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_1 = 1'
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
set lmargin at screen 0.333333333
set rmargin at screen 0.666666667
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_2 = 0', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_2 = 0.2', keyentry with lines lw 1 lc rgb '#009E73' title 'β_2 = 0.4', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_2 = 0.6', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_2 = 0.8', keyentry with lines lw 1 lc rgb '#56B4E9' title 'β_2 = 1'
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
set lmargin at screen 0.666666667
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'μ = 0.8', keyentry with lines lw 1 lc rgb '#D55E00' title 'μ = 0.9', keyentry with lines lw 1 lc rgb '#009E73' title 'μ = 0.95', keyentry with lines lw 1 lc rgb '#CC79A7' title 'μ = 0.99', keyentry with lines lw 1 lc rgb '#E69F00' title 'μ = 1'
unset multiplot
set output
reset
set terminal svg size 687,222 dynamic enhanced font 'DejaVu Sans,8' fontscale 1.33333333 linewidth 1.33333333
set output 'fig6.svg'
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
set multiplot title "FPER-CDDPG, reward per round: 10-round moving average; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.313780261
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(a) β1 (degree of prioritisation)'
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(b) β2 (importance-sampling correction)'
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#56B4E9' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:2 with lines lw 1 lc rgb '#56B4E9' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(c) μ (freshness discount)'
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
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
set rmargin at screen 0.333333333
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_1 = 0.3', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_1 = 0.5', keyentry with lines lw 1 lc rgb '#009E73' title 'β_1 = 0.7', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_1 = 0.9', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_1 = 1'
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
set lmargin at screen 0.333333333
set rmargin at screen 0.666666667
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_2 = 0', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_2 = 0.2', keyentry with lines lw 1 lc rgb '#009E73' title 'β_2 = 0.4', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_2 = 0.6', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_2 = 0.8', keyentry with lines lw 1 lc rgb '#56B4E9' title 'β_2 = 1'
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
set lmargin at screen 0.666666667
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'μ = 0.8', keyentry with lines lw 1 lc rgb '#D55E00' title 'μ = 0.9', keyentry with lines lw 1 lc rgb '#009E73' title 'μ = 0.95', keyentry with lines lw 1 lc rgb '#CC79A7' title 'μ = 0.99', keyentry with lines lw 1 lc rgb '#E69F00' title 'μ = 1'
unset multiplot
set output
reset
set terminal pdfcairo size 7.16in,2.31in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig6-page.pdf'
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
set multiplot title "FPER-CDDPG, reward per round: 10-round moving average; shaded: its 95% CI" font ',9'
set lmargin at screen 0.0698324022
set rmargin at screen 0.313780261
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(a) β1 (degree of prioritisation)'
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
set lmargin at screen 0.403165736
set rmargin at screen 0.647113594
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(b) β2 (importance-sampling correction)'
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#56B4E9' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:2 with lines lw 1 lc rgb '#56B4E9' notitle
set lmargin at screen 0.736499069
set rmargin at screen 0.980446927
set bmargin at screen 0.406926407
set tmargin at screen 0.783549784
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 50
set ytics 2.5
set xlabel 'DT-update round'
unset ylabel
set xlabel 'DT-update round'
set title '(c) μ (freshness discount)'
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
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
set rmargin at screen 0.333333333
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_1 = 0.3', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_1 = 0.5', keyentry with lines lw 1 lc rgb '#009E73' title 'β_1 = 0.7', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_1 = 0.9', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_1 = 1'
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
set lmargin at screen 0.333333333
set rmargin at screen 0.666666667
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_2 = 0', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_2 = 0.2', keyentry with lines lw 1 lc rgb '#009E73' title 'β_2 = 0.4', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_2 = 0.6', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_2 = 0.8', keyentry with lines lw 1 lc rgb '#56B4E9' title 'β_2 = 1'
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
set lmargin at screen 0.666666667
set rmargin at screen 1
set bmargin at screen 0
set tmargin at screen 0.225108225
set key inside center center horizontal maxcols 2 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'μ = 0.8', keyentry with lines lw 1 lc rgb '#D55E00' title 'μ = 0.9', keyentry with lines lw 1 lc rgb '#009E73' title 'μ = 0.95', keyentry with lines lw 1 lc rgb '#CC79A7' title 'μ = 0.99', keyentry with lines lw 1 lc rgb '#E69F00' title 'μ = 1'
unset multiplot
set output
reset
set terminal pdfcairo size 3.5in,5.57in enhanced font 'DejaVu Sans,8' fontscale 0.75 linewidth 2
set output 'fig6-column.pdf'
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
set multiplot title "FPER-CDDPG, reward per round:\n10-round moving average; shaded: its 95% CI" font ',9'
set lmargin at screen 0.142857143
set rmargin at screen 0.96
set bmargin at screen 0.76481149
set tmargin at screen 0.885098743
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 25
set ytics 2.5
unset xlabel
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(a) β1 (degree of prioritisation)'
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-alpha.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-alpha.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.96
set bmargin at screen 0.454219031
set tmargin at screen 0.574506284
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 25
set ytics 2.5
unset xlabel
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(b) β2 (importance-sampling correction)'
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#56B4E9' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-beta.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-beta.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle, 'fig6-beta.dat' index 5 using 1:2 with lines lw 1 lc rgb '#56B4E9' notitle
set lmargin at screen 0.142857143
set rmargin at screen 0.96
set bmargin at screen 0.143626571
set tmargin at screen 0.263913824
set xrange [1:240]
set yrange [21.6190734:27.8972624]
set xtics 25
set ytics 2.5
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set xlabel 'DT-update round'
set title '(c) μ (freshness discount)'
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc rgb '#E69F00' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1 lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:2 with lines lw 1 lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:2 with lines lw 1 lc rgb '#009E73' notitle, 'fig6-mu.dat' index 3 using 1:2 with lines lw 1 lc rgb '#CC79A7' notitle, 'fig6-mu.dat' index 4 using 1:2 with lines lw 1 lc rgb '#E69F00' notitle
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
set bmargin at screen 0.621184919
set tmargin at screen 0.68940754
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_1 = 0.3', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_1 = 0.5', keyentry with lines lw 1 lc rgb '#009E73' title 'β_1 = 0.7', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_1 = 0.9', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_1 = 1'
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
set bmargin at screen 0.31059246
set tmargin at screen 0.378815081
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'β_2 = 0', keyentry with lines lw 1 lc rgb '#D55E00' title 'β_2 = 0.2', keyentry with lines lw 1 lc rgb '#009E73' title 'β_2 = 0.4', keyentry with lines lw 1 lc rgb '#CC79A7' title 'β_2 = 0.6', keyentry with lines lw 1 lc rgb '#E69F00' title 'β_2 = 0.8', keyentry with lines lw 1 lc rgb '#56B4E9' title 'β_2 = 1'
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
set bmargin at screen 7.9728763e-17
set tmargin at screen 0.0682226212
set key inside center center horizontal maxcols 3 Left reverse samplen 1.5 spacing 1 width 1 nobox noopaque
plot -1 notitle, keyentry with lines lw 1 lc rgb '#0072B2' title 'μ = 0.8', keyentry with lines lw 1 lc rgb '#D55E00' title 'μ = 0.9', keyentry with lines lw 1 lc rgb '#009E73' title 'μ = 0.95', keyentry with lines lw 1 lc rgb '#CC79A7' title 'μ = 0.99', keyentry with lines lw 1 lc rgb '#E69F00' title 'μ = 1'
unset multiplot
set output
