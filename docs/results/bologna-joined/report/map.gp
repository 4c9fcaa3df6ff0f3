set terminal pngcairo size 900,520 font 'sans,11'
set output 'docs/results/bologna-joined/report/map.png'
set title 'Mean wait by pickup junction (min)' noenhanced
set size ratio -1
unset xtics
unset ytics
set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')
set cblabel 'mean wait (min)'
unset key
plot 'docs/results/bologna-joined/report/streets.dat' with lines lc rgb '#bbbbbb' lw 1, 'docs/results/bologna-joined/report/junctions.dat' using 1:2:(0.6 + 2.4 * sqrt($4 / 620.0)):3 with points pt 7 ps variable lc palette
