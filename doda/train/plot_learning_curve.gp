# Learning curve of a training run: gnuplot -e "dir='runs/train'" plot_learning_curve.gp
set datafile separator ","
set terminal pngcairo size 1200,800 font "sans,10" noenhanced
set output dir."/learning_curve.png"
set multiplot layout 2,1 title "D2MAV-A PPO training (".dir.")"
set key bottom right
set ylabel "score (aircraft exiting without LoS, of 30)"
set yrange [0:30.5]
set grid
plot dir."/learning_curve.csv" every ::1 using 1:3 with points pt 7 ps 0.3 lc rgb "#9fb7d9" title "episode", \
     "" every ::1 using 1:6 with lines lw 2 lc rgb "#1f4e9c" title "rolling mean"
unset yrange
set xlabel "episode"
set ylabel "loss terms"
set y2label "entropy"
set ytics nomirror
set y2tics
plot dir."/learning_curve.csv" every ::1 using 1:8 with lines lc rgb "#c0392b" title "policy loss", \
     "" every ::1 using 1:($9*100) with lines lc rgb "#27ae60" title "value loss x100", \
     "" every ::1 using 1:10 axes x1y2 with lines lc rgb "#7f8c8d" title "entropy"
unset multiplot
