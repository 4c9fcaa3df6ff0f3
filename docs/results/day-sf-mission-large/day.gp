set terminal pngcairo size 1100,500
set output 'chart.png'
set xlabel "hour of day (switches marked at the bottom in the colour of their run)"
set ylabel 'mean wait per request (min, log scale)'
set logscale y
set key outside right
set grid
set xtics ("04" 0, "06" 2, "08" 4, "10" 6, "12" 8, "14" 10, "16" 12, "18" 14, "20" 16, "22" 18, "00" 20, "02" 22, "04" 24)
set arrow from 4.251, graph 0.060 to 4.251, graph 0.110 nohead lc 4 lw 2
set arrow from 4.680, graph 0.060 to 4.680, graph 0.110 nohead lc 4 lw 2
set arrow from 5.018, graph 0.060 to 5.018, graph 0.110 nohead lc 4 lw 2
set arrow from 5.302, graph 0.060 to 5.302, graph 0.110 nohead lc 4 lw 2
set arrow from 5.587, graph 0.060 to 5.587, graph 0.110 nohead lc 4 lw 2
set arrow from 6.022, graph 0.060 to 6.022, graph 0.110 nohead lc 4 lw 2
set arrow from 8.784, graph 0.060 to 8.784, graph 0.110 nohead lc 4 lw 2
set arrow from 9.069, graph 0.060 to 9.069, graph 0.110 nohead lc 4 lw 2
set arrow from 12.218, graph 0.060 to 12.218, graph 0.110 nohead lc 4 lw 2
set arrow from 12.791, graph 0.060 to 12.791, graph 0.110 nohead lc 4 lw 2
set arrow from 13.076, graph 0.060 to 13.076, graph 0.110 nohead lc 4 lw 2
set arrow from 15.809, graph 0.060 to 15.809, graph 0.110 nohead lc 4 lw 2
set arrow from 16.093, graph 0.060 to 16.093, graph 0.110 nohead lc 4 lw 2
set arrow from 16.378, graph 0.060 to 16.378, graph 0.110 nohead lc 4 lw 2
set arrow from 16.842, graph 0.060 to 16.842, graph 0.110 nohead lc 4 lw 2
set arrow from 17.151, graph 0.060 to 17.151, graph 0.110 nohead lc 4 lw 2
set arrow from 23.060, graph 0.060 to 23.060, graph 0.110 nohead lc 4 lw 2
set arrow from 23.384, graph 0.060 to 23.384, graph 0.110 nohead lc 4 lw 2
set arrow from 4.200, graph 0.080 to 4.200, graph 0.130 nohead lc 5 lw 2
set arrow from 4.484, graph 0.080 to 4.484, graph 0.130 nohead lc 5 lw 2
set arrow from 5.384, graph 0.080 to 5.384, graph 0.130 nohead lc 5 lw 2
set arrow from 5.767, graph 0.080 to 5.767, graph 0.130 nohead lc 5 lw 2
set arrow from 12.133, graph 0.080 to 12.133, graph 0.130 nohead lc 5 lw 2
set arrow from 12.418, graph 0.080 to 12.418, graph 0.130 nohead lc 5 lw 2
set arrow from 12.702, graph 0.080 to 12.702, graph 0.130 nohead lc 5 lw 2
set arrow from 12.987, graph 0.080 to 12.987, graph 0.130 nohead lc 5 lw 2
set arrow from 13.351, graph 0.080 to 13.351, graph 0.130 nohead lc 5 lw 2
set arrow from 16.400, graph 0.080 to 16.400, graph 0.130 nohead lc 5 lw 2
set arrow from 16.684, graph 0.080 to 16.684, graph 0.130 nohead lc 5 lw 2
set arrow from 17.084, graph 0.080 to 17.084, graph 0.130 nohead lc 5 lw 2
set arrow from 22.800, graph 0.080 to 22.800, graph 0.130 nohead lc 5 lw 2
set arrow from 23.118, graph 0.080 to 23.118, graph 0.130 nohead lc 5 lw 2
plot 'day.dat' using ($1+0.5):2 with linespoints lc 1 title 'greedy', 'day.dat' using ($1+0.5):3 with linespoints lc 2 title 'sumo:greedyClosest', 'day.dat' using ($1+0.5):4 with linespoints lc 3 title 'gnn-h07', 'day.dat' using ($1+0.5):5 with linespoints lc 4 title 'gnn-switching', 'day.dat' using ($1+0.5):6 with linespoints lc 5 title 'gnn-proactive'
