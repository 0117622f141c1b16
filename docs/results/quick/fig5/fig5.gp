# Drawn by `dtec reproduce` / `dtec merge`; rerun with `gnuplot fig5.gp` in this directory.
set terminal pngcairo size 1300,600 enhanced font 'DejaVu Sans,11'
set output 'fig5.png'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,2
set style data histograms
set style histogram errorbars gap 1.5 lw 1.2
set style fill solid 0.55 border -1
set boxwidth 0.8
set xtics rotate by -25 left nomirror
set ytics nomirror
set y2tics
set key top left
set grid y
set bmargin 7
set title '(a) latency and delivery rate, last 100 rounds'
set ylabel 'average latency (ms)'
set y2label 'successful delivery rate'
set yrange [0:187.800284]
set y2range [0.95:1.005]
plot 'fig5.dat' using 2:3:xtic(1) lc rgb '#0072B2' title 'latency', '' using 0:4:5 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'delivery rate'
set title '(b) QoE and horizon-fairness QoE'
set ylabel 'average QoE per user'
set y2label 'hfQoE'
set yrange [0:18.5329366]
set y2range [0.95:1.005]
plot 'fig5.dat' using 6:7:xtic(1) lc rgb '#009E73' title 'QoE', '' using 0:8:9 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'hfQoE'
unset multiplot
set output
set terminal svg size 1300,600 dynamic enhanced font 'DejaVu Sans,11'
set output 'fig5.svg'
set encoding utf8
set grid lc rgb '#d9d9d9' lw 1
set border lw 1.2
set key box opaque samplen 2.5 spacing 1.1
set datafile missing 'NaN'
set multiplot layout 1,2
set style data histograms
set style histogram errorbars gap 1.5 lw 1.2
set style fill solid 0.55 border -1
set boxwidth 0.8
set xtics rotate by -25 left nomirror
set ytics nomirror
set y2tics
set key top left
set grid y
set bmargin 7
set title '(a) latency and delivery rate, last 100 rounds'
set ylabel 'average latency (ms)'
set y2label 'successful delivery rate'
set yrange [0:187.800284]
set y2range [0.95:1.005]
plot 'fig5.dat' using 2:3:xtic(1) lc rgb '#0072B2' title 'latency', '' using 0:4:5 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'delivery rate'
set title '(b) QoE and horizon-fairness QoE'
set ylabel 'average QoE per user'
set y2label 'hfQoE'
set yrange [0:18.5329366]
set y2range [0.95:1.005]
plot 'fig5.dat' using 6:7:xtic(1) lc rgb '#009E73' title 'QoE', '' using 0:8:9 axes x1y2 with yerrorbars pt 7 ps 1.3 lc rgb '#D00000' title 'hfQoE'
unset multiplot
set output
