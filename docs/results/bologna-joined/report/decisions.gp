set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/bologna-joined/report/decisions.png'
set xtics ("greedy" 1, "rollout" 2, "auction" 3, "sumo:greedyClosest" 4) noenhanced
set title 'Mean decision time per episode' noenhanced
set logscale y
set ylabel 'ms per decision'
set grid ytics
unset key
set style fill solid 0.4
set boxwidth 0.5
set xrange [0.4:4.600000]
plot for [p=1:4] 'docs/results/bologna-joined/report/decisions.dat' index (p-1) using (p):1 with boxplot lc p
