set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/table2-downtown/report/decisions.png'
set xtics ("greedy" 1, "rollout" 2, "gnn" 3, "online-play" 4, "oracle" 5) noenhanced
set title 'Mean decision time per episode' noenhanced
set logscale y
set ylabel 'ms per decision'
set grid ytics
unset key
set style fill solid 0.4
set boxwidth 0.5
set xrange [0.4:5.600000]
plot for [p=1:5] 'docs/results/table2-downtown/report/decisions.dat' index (p-1) using (p):1 with boxplot lc p
