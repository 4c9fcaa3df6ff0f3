set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/max-wait/bologna-w10-penalty0/chart.png'
set title "bologna-joined: normalised total wait (world sumo)" noenhanced
set ylabel 'normalised total wait (0 = best, 1 = worst)'
set xlabel 'demand level (min / max mean total wait)'
set yrange [0:1.15]
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set key outside right top noenhanced
set grid ytics
set xtics noenhanced
plot for [i=2:2] 'docs/results/max-wait/bologna-w10-penalty0/chart.dat' using i:xtic(1) title columnheader(i)
