# Trajectory picture of one simulation: routes (grey), every aircraft's track
# coloured by route, losses of separation marked. The data file has three
# index blocks: routes, tracks (one sub-block per aircraft), LoS positions.
# gnuplot -e "data='X.dat'; out='X.png'; label='Case B, ...'; detail='simulation 0 ...'" trajectory.gp
set terminal pngcairo size 900,800 font "sans,11" noenhanced
set output out
set title label.(exists("detail") ? "\n".detail : "")
set size ratio -1
set xlabel "east (nm)"
set ylabel "north (nm)"
set key outside bottom center horizontal
set grid
# Route colours of their own (Paul Tol's muted set), none of them a policy's
# colour in the bar charts (bars.gp) or the red of a loss of separation.
set linetype 1 lc rgb "#332288"
set linetype 2 lc rgb "#117733"
set linetype 3 lc rgb "#882255"
set linetype 4 lc rgb "#44aa99"
set linetype 5 lc rgb "#999933"
set linetype 6 lc rgb "#aa4499"
set linetype cycle 6
plot data index 0 using 1:2 with lines lw 8 lc rgb "#d8d8d8" title "routes", \
     data index 1 using 1:2:3 with lines lw 1.2 lc variable title "tracks (colour = route)", \
     data index 2 using 1:2 with points pt 2 ps 2.5 lw 2.5 lc rgb "#d62728" title "loss of separation"
