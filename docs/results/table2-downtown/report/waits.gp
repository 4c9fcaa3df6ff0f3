set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/table2-downtown/report/waits.png'
set multiplot layout 2,3 title 'Distribution of the wait per request' noenhanced
set grid
set yrange [0:1.02]
set key bottom right noenhanced font ',9'
set xlabel 'wait (min)'
set ylabel 'fraction waiting at most'
set title "demand d0" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 0 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 1 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 2 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 3 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 4 using 1:2 with steps lw 2 title "oracle"
set title "demand d0.017" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 5 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 6 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 7 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 8 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 9 using 1:2 with steps lw 2 title "oracle"
set title "demand d0.067" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 10 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 11 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 12 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 13 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 14 using 1:2 with steps lw 2 title "oracle"
set title "demand d0.117" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 15 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 16 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 17 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 18 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 19 using 1:2 with steps lw 2 title "oracle"
set title "demand d0.15" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 20 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 21 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 22 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 23 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 24 using 1:2 with steps lw 2 title "oracle"
set title "demand d0.35" noenhanced
plot 'docs/results/table2-downtown/report/waits.dat' index 25 using 1:2 with steps lw 2 title "greedy", 'docs/results/table2-downtown/report/waits.dat' index 26 using 1:2 with steps lw 2 title "rollout", 'docs/results/table2-downtown/report/waits.dat' index 27 using 1:2 with steps lw 2 title "gnn", 'docs/results/table2-downtown/report/waits.dat' index 28 using 1:2 with steps lw 2 title "online-play", 'docs/results/table2-downtown/report/waits.dat' index 29 using 1:2 with steps lw 2 title "oracle"
unset multiplot
