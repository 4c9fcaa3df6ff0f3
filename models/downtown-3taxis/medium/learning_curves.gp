set terminal pngcairo size 1000,400 font ',10'
set output 'models/downtown-3taxis/medium/learning_curves.png'
set datafile separator ','
set multiplot layout 1,2
set title 'validation loss'
set xlabel 'epoch'
set key top right
plot 'models/downtown-3taxis/medium/learning_curves.csv' using (strcol(1) eq 'pickup' ? $2 : 1/0):4 every ::1 with lines lw 2 title 'pickup', '' using (strcol(1) eq 'move' ? $2 : 1/0):4 every ::1 with lines lw 2 title 'move'
set title 'validation accuracy'
set yrange [0:1]
set key bottom right
plot 'models/downtown-3taxis/medium/learning_curves.csv' using (strcol(1) eq 'pickup' ? $2 : 1/0):6 every ::1 with lines lw 2 title 'pickup', '' using (strcol(1) eq 'move' ? $2 : 1/0):6 every ::1 with lines lw 2 title 'move'
unset multiplot
