set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/bologna-joined/report/waits.png'
set multiplot layout 2,2 title 'Distribution of the wait per request' noenhanced
set grid
set yrange [0:1.02]
set key bottom right noenhanced font ',9'
set xlabel 'wait (min)'
set ylabel 'fraction waiting at most'
set title "demand low" noenhanced
plot 'docs/results/bologna-joined/report/waits.dat' index 0 using 1:2 with steps lw 2 title "greedy", 'docs/results/bologna-joined/report/waits.dat' index 1 using 1:2 with steps lw 2 title "rollout", 'docs/results/bologna-joined/report/waits.dat' index 2 using 1:2 with steps lw 2 title "auction", 'docs/results/bologna-joined/report/waits.dat' index 3 using 1:2 with steps lw 2 title "sumo:greedyClosest"
set title "demand medium" noenhanced
plot 'docs/results/bologna-joined/report/waits.dat' index 4 using 1:2 with steps lw 2 title "greedy", 'docs/results/bologna-joined/report/waits.dat' index 5 using 1:2 with steps lw 2 title "rollout", 'docs/results/bologna-joined/report/waits.dat' index 6 using 1:2 with steps lw 2 title "auction", 'docs/results/bologna-joined/report/waits.dat' index 7 using 1:2 with steps lw 2 title "sumo:greedyClosest"
set title "demand high" noenhanced
plot 'docs/results/bologna-joined/report/waits.dat' index 8 using 1:2 with steps lw 2 title "greedy", 'docs/results/bologna-joined/report/waits.dat' index 9 using 1:2 with steps lw 2 title "rollout", 'docs/results/bologna-joined/report/waits.dat' index 10 using 1:2 with steps lw 2 title "auction", 'docs/results/bologna-joined/report/waits.dat' index 11 using 1:2 with steps lw 2 title "sumo:greedyClosest"
unset multiplot
