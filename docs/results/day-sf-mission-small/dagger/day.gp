set terminal pngcairo size 1100,500
set output 'chart.png'
set xlabel "hour of day (switches marked at the bottom in the colour of their run)"
set ylabel 'mean wait per request (min, log scale)'
set logscale y
set key outside right
set grid
set xtics ("04" 0, "06" 2, "08" 4, "10" 6, "12" 8, "14" 10, "16" 12, "18" 14, "20" 16, "22" 18, "00" 20, "02" 22, "04" 24)
set arrow from 0.518, graph 0.040 to 0.518, graph 0.090 nohead lc 3 lw 2
set arrow from 0.802, graph 0.040 to 0.802, graph 0.090 nohead lc 3 lw 2
set arrow from 2.800, graph 0.040 to 2.800, graph 0.090 nohead lc 3 lw 2
set arrow from 3.609, graph 0.040 to 3.609, graph 0.090 nohead lc 3 lw 2
set arrow from 6.633, graph 0.040 to 6.633, graph 0.090 nohead lc 3 lw 2
set arrow from 6.918, graph 0.040 to 6.918, graph 0.090 nohead lc 3 lw 2
set arrow from 8.251, graph 0.040 to 8.251, graph 0.090 nohead lc 3 lw 2
set arrow from 8.536, graph 0.040 to 8.536, graph 0.090 nohead lc 3 lw 2
set arrow from 9.633, graph 0.040 to 9.633, graph 0.090 nohead lc 3 lw 2
set arrow from 9.982, graph 0.040 to 9.982, graph 0.090 nohead lc 3 lw 2
set arrow from 10.918, graph 0.040 to 10.918, graph 0.090 nohead lc 3 lw 2
set arrow from 11.202, graph 0.040 to 11.202, graph 0.090 nohead lc 3 lw 2
set arrow from 12.867, graph 0.040 to 12.867, graph 0.090 nohead lc 3 lw 2
set arrow from 13.167, graph 0.040 to 13.167, graph 0.090 nohead lc 3 lw 2
set arrow from 14.384, graph 0.040 to 14.384, graph 0.090 nohead lc 3 lw 2
set arrow from 14.984, graph 0.040 to 14.984, graph 0.090 nohead lc 3 lw 2
set arrow from 15.269, graph 0.040 to 15.269, graph 0.090 nohead lc 3 lw 2
set arrow from 15.649, graph 0.040 to 15.649, graph 0.090 nohead lc 3 lw 2
set arrow from 15.967, graph 0.040 to 15.967, graph 0.090 nohead lc 3 lw 2
set arrow from 16.251, graph 0.040 to 16.251, graph 0.090 nohead lc 3 lw 2
set arrow from 16.576, graph 0.040 to 16.576, graph 0.090 nohead lc 3 lw 2
set arrow from 17.200, graph 0.040 to 17.200, graph 0.090 nohead lc 3 lw 2
set arrow from 23.142, graph 0.040 to 23.142, graph 0.090 nohead lc 3 lw 2
set arrow from 23.427, graph 0.040 to 23.427, graph 0.090 nohead lc 3 lw 2
set arrow from 0.518, graph 0.080 to 0.518, graph 0.130 nohead lc 5 lw 2
set arrow from 0.802, graph 0.080 to 0.802, graph 0.130 nohead lc 5 lw 2
set arrow from 2.800, graph 0.080 to 2.800, graph 0.130 nohead lc 5 lw 2
set arrow from 3.609, graph 0.080 to 3.609, graph 0.130 nohead lc 5 lw 2
set arrow from 6.633, graph 0.080 to 6.633, graph 0.130 nohead lc 5 lw 2
set arrow from 6.918, graph 0.080 to 6.918, graph 0.130 nohead lc 5 lw 2
set arrow from 8.251, graph 0.080 to 8.251, graph 0.130 nohead lc 5 lw 2
set arrow from 8.536, graph 0.080 to 8.536, graph 0.130 nohead lc 5 lw 2
set arrow from 9.633, graph 0.080 to 9.633, graph 0.130 nohead lc 5 lw 2
set arrow from 9.982, graph 0.080 to 9.982, graph 0.130 nohead lc 5 lw 2
set arrow from 10.918, graph 0.080 to 10.918, graph 0.130 nohead lc 5 lw 2
set arrow from 11.202, graph 0.080 to 11.202, graph 0.130 nohead lc 5 lw 2
set arrow from 12.867, graph 0.080 to 12.867, graph 0.130 nohead lc 5 lw 2
set arrow from 13.167, graph 0.080 to 13.167, graph 0.130 nohead lc 5 lw 2
set arrow from 14.384, graph 0.080 to 14.384, graph 0.130 nohead lc 5 lw 2
set arrow from 14.984, graph 0.080 to 14.984, graph 0.130 nohead lc 5 lw 2
set arrow from 15.269, graph 0.080 to 15.269, graph 0.130 nohead lc 5 lw 2
set arrow from 15.649, graph 0.080 to 15.649, graph 0.130 nohead lc 5 lw 2
set arrow from 15.967, graph 0.080 to 15.967, graph 0.130 nohead lc 5 lw 2
set arrow from 16.251, graph 0.080 to 16.251, graph 0.130 nohead lc 5 lw 2
set arrow from 16.576, graph 0.080 to 16.576, graph 0.130 nohead lc 5 lw 2
set arrow from 17.200, graph 0.080 to 17.200, graph 0.130 nohead lc 5 lw 2
set arrow from 23.142, graph 0.080 to 23.142, graph 0.130 nohead lc 5 lw 2
set arrow from 23.427, graph 0.080 to 23.427, graph 0.130 nohead lc 5 lw 2
set arrow from 0.518, graph 0.100 to 0.518, graph 0.150 nohead lc 6 lw 2
set arrow from 0.802, graph 0.100 to 0.802, graph 0.150 nohead lc 6 lw 2
set arrow from 2.800, graph 0.100 to 2.800, graph 0.150 nohead lc 6 lw 2
set arrow from 3.609, graph 0.100 to 3.609, graph 0.150 nohead lc 6 lw 2
set arrow from 6.633, graph 0.100 to 6.633, graph 0.150 nohead lc 6 lw 2
set arrow from 6.918, graph 0.100 to 6.918, graph 0.150 nohead lc 6 lw 2
set arrow from 8.251, graph 0.100 to 8.251, graph 0.150 nohead lc 6 lw 2
set arrow from 8.536, graph 0.100 to 8.536, graph 0.150 nohead lc 6 lw 2
set arrow from 9.633, graph 0.100 to 9.633, graph 0.150 nohead lc 6 lw 2
set arrow from 9.982, graph 0.100 to 9.982, graph 0.150 nohead lc 6 lw 2
set arrow from 10.918, graph 0.100 to 10.918, graph 0.150 nohead lc 6 lw 2
set arrow from 11.202, graph 0.100 to 11.202, graph 0.150 nohead lc 6 lw 2
set arrow from 12.867, graph 0.100 to 12.867, graph 0.150 nohead lc 6 lw 2
set arrow from 13.167, graph 0.100 to 13.167, graph 0.150 nohead lc 6 lw 2
set arrow from 14.384, graph 0.100 to 14.384, graph 0.150 nohead lc 6 lw 2
set arrow from 14.984, graph 0.100 to 14.984, graph 0.150 nohead lc 6 lw 2
set arrow from 15.269, graph 0.100 to 15.269, graph 0.150 nohead lc 6 lw 2
set arrow from 15.649, graph 0.100 to 15.649, graph 0.150 nohead lc 6 lw 2
set arrow from 15.967, graph 0.100 to 15.967, graph 0.150 nohead lc 6 lw 2
set arrow from 16.251, graph 0.100 to 16.251, graph 0.150 nohead lc 6 lw 2
set arrow from 16.576, graph 0.100 to 16.576, graph 0.150 nohead lc 6 lw 2
set arrow from 17.200, graph 0.100 to 17.200, graph 0.150 nohead lc 6 lw 2
set arrow from 23.142, graph 0.100 to 23.142, graph 0.150 nohead lc 6 lw 2
set arrow from 23.427, graph 0.100 to 23.427, graph 0.150 nohead lc 6 lw 2
plot 'day.dat' using ($1+0.5):2 with linespoints lc 1 title 'greedy', 'day.dat' using ($1+0.5):3 with linespoints lc 2 title 'sumo:greedyClosest', 'day.dat' using ($1+0.5):4 with linespoints lc 3 title 'gnn-switching-random', 'day.dat' using ($1+0.5):5 with linespoints lc 4 title 'gnn-h11-dagger2', 'day.dat' using ($1+0.5):6 with linespoints lc 5 title 'gnn-switching-dagger2', 'day.dat' using ($1+0.5):7 with linespoints lc 6 title 'online-play-switching-dagger2'
