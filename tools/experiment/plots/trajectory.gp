# Trajectory picture of one simulation: routes (grey), every aircraft's track
# coloured by route, losses of separation marked. The data file has three
# index blocks: routes, tracks (one sub-block per aircraft), LoS positions.
# gnuplot -e "data='X.dat'; out='X.png'; label='...'" trajectory.gp
set terminal pngcairo size 900,800 font "sans,11" noenhanced
set output out
set title label
set size ratio -1
set xlabel "east (nm)"
set ylabel "north (nm)"
set key outside bottom center horizontal
set grid
plot data index 0 using 1:2 with lines lw 8 lc rgb "#d8d8d8" title "routes", \
     data index 1 using 1:2:3 with lines lw 1.2 lc variable title "tracks (colour = route)", \
     data index 2 using 1:2 with points pt 2 ps 2.5 lw 2.5 lc rgb "#d62728" title "loss of separation"
