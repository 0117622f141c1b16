# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig6.gp` in this directory.
set terminal pngcairo size 1500,520 enhanced font 'DejaVu Sans,11'
set output 'fig6.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,3
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set key bottom right
set title '(a) FPER-CDDPG, β1 (degree of prioritisation)'
set xrange [1:100]
set yrange [34.4606155:58.7549165]
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'β_1 = 0.5', 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'β_1 = 0.9'
set title '(b) FPER-CDDPG, β2 (importance-sampling correction)'
set xrange [1:100]
set yrange [34.4775007:58.5269663]
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'β_2 = 0.4', 'fig6-beta.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'β_2 = 0.8'
set title '(c) FPER-CDDPG, μ (freshness discount)'
set xrange [1:100]
set yrange [34.4776355:58.525146]
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'μ = 0.9', 'fig6-mu.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'μ = 0.95', 'fig6-mu.dat' index 2 using 1:2 with lines lw 1.6 dt 1 lc rgb '#009E73' title 'μ = 0.99'
unset multiplot
set output
set terminal svg size 1500,520 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig6.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,3
set xlabel 'DT-update round'
set ylabel 'reward (eq. 13)'
set key bottom right
set title '(a) FPER-CDDPG, β1 (degree of prioritisation)'
set xrange [1:100]
set yrange [34.4606155:58.7549165]
plot 'fig6-alpha.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-alpha.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-alpha.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'β_1 = 0.5', 'fig6-alpha.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'β_1 = 0.9'
set title '(b) FPER-CDDPG, β2 (importance-sampling correction)'
set xrange [1:100]
set yrange [34.4775007:58.5269663]
plot 'fig6-beta.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-beta.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-beta.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'β_2 = 0.4', 'fig6-beta.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'β_2 = 0.8'
set title '(c) FPER-CDDPG, μ (freshness discount)'
set xrange [1:100]
set yrange [34.4776355:58.525146]
plot 'fig6-mu.dat' index 0 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#0072B2' notitle, 'fig6-mu.dat' index 1 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#D55E00' notitle, 'fig6-mu.dat' index 2 using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '#009E73' notitle, 'fig6-mu.dat' index 0 using 1:2 with lines lw 1.6 dt 1 lc rgb '#0072B2' title 'μ = 0.9', 'fig6-mu.dat' index 1 using 1:2 with lines lw 1.6 dt 1 lc rgb '#D55E00' title 'μ = 0.95', 'fig6-mu.dat' index 2 using 1:2 with lines lw 1.6 dt 1 lc rgb '#009E73' title 'μ = 0.99'
unset multiplot
set output
